#include "core/study/study_runner.h"

#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "core/study/study_trial.h"

namespace nudge {

StudyRunStats RunStudyTrials(const Scene& scene, const StudySpec& spec, const std::vector<StudyTrialKey>& todo,
                             int jobs, const StudyBackend& backend, const StopSignal& stop,
                             const std::function<void(const StudyTrialRecord&)>& on_finished) {
  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  StudyRunStats stats;
  const std::size_t play_count = spec.grid.plays.size();

  // One scene and one checker per play level that has work.
  std::vector<std::optional<Scene>> scenes(play_count);
  std::vector<std::unique_ptr<CollisionChecker>> checkers(play_count);
  for (const StudyTrialKey& k : todo) {
    if (scenes[k.play_index]) continue;
    scenes[k.play_index] = PlayLevelScene(scene, spec.grid.plays[k.play_index]);
    checkers[k.play_index] = backend.make_checker(*scenes[k.play_index]);
  }
  stats.setup_s = std::chrono::duration<double>(Clock::now() - began).count();

  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // on_finished, stats, error
  std::exception_ptr error;
  auto stopped = [&] { return failed.load() || stop.Interrupted(); };

  auto worker = [&] {
    std::vector<std::unique_ptr<CollisionChecker>> own(play_count);
    std::vector<std::unique_ptr<PenetrationDepthAnalyser>> analysers(play_count);
    while (!stopped()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) break;
      const StudyTrialKey& key = todo[i];
      const std::size_t p = key.play_index;
      try {
        if (!own[p]) {
          std::lock_guard<std::mutex> lock(mutex);  // one Clone() of a checker at a time
          own[p] = checkers[p]->Clone();
        }
        const Scene& play_scene = *scenes[p];
        const double play = spec.grid.plays[p];
        const std::string& variant = spec.grid.variants[key.variant_index];
        const std::uint64_t seed = TrialSeed(spec.grid.seed, play, variant, key.run);
        const PlannerOptions options = TrialOptions(spec.planner, play_scene, variant, seed);
        std::function<PenetrationDepthAnalyser*()> get_analyser;
        if (backend.make_analyser)
          get_analyser = [&]() -> PenetrationDepthAnalyser* {
            if (!analysers[p]) analysers[p] = backend.make_analyser(play_scene, *own[p]);
            return analysers[p].get();
          };
        const StudyTrialRecord record =
            RunStudyTrial(play_scene, options, {play, variant, key.run}, *own[p], get_analyser, stop);
        std::lock_guard<std::mutex> lock(mutex);
        if (record.status == PlanStatus::kInterrupted) {
          ++stats.interrupted;
          continue;
        }
        on_finished(record);
        ++stats.finished;
        stats.trials_s += record.total_s;
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed.store(true);
      }
    }
  };

  const int threads = std::max(1, jobs);
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  stats.wall_s = std::chrono::duration<double>(Clock::now() - began).count();
  return stats;
}

}  // namespace nudge
