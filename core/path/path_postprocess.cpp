#include "core/path/path_postprocess.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <utility>

#include "core/util/rng.h"
#include "core/util/number_format.h"

namespace nudge {
namespace {

std::string Names(const ContactSet& contacts, const Scene& scene) {
  std::string out;
  auto add = [&](std::size_t part) {
    if (!out.empty()) out += ", ";
    out += part < scene.parts.size() ? scene.parts[part].name : "part #" + std::to_string(part);
  };
  for (std::size_t p : contacts.passive) add(p);
  for (std::size_t p : contacts.active) add(p);
  return out;
}

void AddInto(MinimiserStats& total, const MinimiserStats& more) {
  total.passes += more.passes;
  total.evaluations += more.evaluations;
  total.motion_checks += more.motion_checks;
  total.poses_checked += more.poses_checked;
  total.offsets_zeroed += more.offsets_zeroed;
  total.offsets_shrunk += more.offsets_shrunk;
}

}  // namespace

PlanStatus FinalStatus(PlanStatus search_status, const PostProcessResult* post) {
  if (search_status != PlanStatus::kSolved) return search_status;
  return post == nullptr ? PlanStatus::kUnverified : post->status;
}

std::string DescribeDefect(const PathDefect& defect, const Scene& scene) {
  switch (defect.kind) {
    case PathDefect::Kind::kOutsideSpace:
      return "configuration " + std::to_string(defect.index) +
             " lies outside the bounds or an offset exceeds its play";
    case PathDefect::Kind::kStartInCollision:
      return "the first configuration touches " + Names(defect.contacts, scene);
    case PathDefect::Kind::kSegmentInCollision:
      return "segment " + std::to_string(defect.index) + " (configurations " +
             std::to_string(defect.index) + " to " + std::to_string(defect.index + 1) +
             ") touches " + Names(defect.contacts, scene) + " at t = " +
             FormatSignificant(defect.fraction, 3);
  }
  return "unknown defect";
}

PostProcessResult PostProcessPath(CollisionChecker& checker, const ConfigSpace& space,
                                  const Scene& scene, const Path& raw, double resolution,
                                  std::uint64_t seed, const PostProcessOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PostProcessResult out;
  out.path = raw;
  out.raw_waypoints = raw.size();
  out.resolution = resolution;
  out.verification_factor = std::max(1, options.verification_factor);
  out.verification_resolution = resolution / out.verification_factor;
  const StopSignal& stop = options.stop;
  WorkBudget budget(stop, options.max_motion_checks);
  auto finish = [&](PlanStatus status) {
    out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.ended_early = budget.EndedEarly();
    out.status = status;
    return std::move(out);
  };
  auto interrupted = [&]() {
    out.failure = "interrupted during post-processing";
    return finish(PlanStatus::kInterrupted);
  };
  // A verification the checker's stop cut short: why it stopped names the status.
  auto stopped_in_verification = [&]() {
    if (stop.Interrupted() || checker.Stop().Interrupted()) return interrupted();
    out.failure = "the time limit ran out during post-processing";
    return finish(PlanStatus::kTimeout);
  };

  if (raw.empty()) {
    out.failure = "the path is empty";
    return finish(PlanStatus::kUnverified);
  }
  const auto verify_began = std::chrono::steady_clock::now();
  out.raw_verification = VerifyPath(checker, space, raw, resolution);
  out.raw_valid = out.raw_verification.valid;
  if (stop.Interrupted()) return interrupted();
  if (out.raw_verification.cut_short) return stopped_in_verification();
  // The reserve for step 3: about `factor` times the poses step 0 checked.
  budget.SetReserve(out.verification_factor *
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - verify_began).count());

  if (out.raw_valid && scene.removal) {
    out.region_trim = TrimAtGoalRegion(checker, space, RemovalRegion::FromScene(scene), out.path, resolution);
    budget.Charge(out.region_trim.motion_checks);
  }
  if (out.raw_valid && options.shortcut && !budget.Exhausted()) {
    Rng rng(DeriveSeed(seed, kPostProcessStream));
    out.shortcut = ShortcutPath(checker, space, out.path, resolution, rng, options.shortcut_options, budget);
    budget.Charge(out.shortcut.motion_checks);
    if (stop.Interrupted()) return interrupted();
  }
  Path ceiling = out.path;
  if (out.raw_valid && options.minimise && !budget.Exhausted()) {
    out.minimiser = MinimiseDisplacements(checker, space, out.path, resolution,
                                          options.minimiser_options, budget);
    budget.Charge(out.minimiser.motion_checks);
    if (stop.Interrupted()) return interrupted();
    // Not skipped on an exhausted budget: ZeroDisplacements then marks itself cut short
    // when a part is still moved, so the report does not read "nothing left to zero".
    if (options.zero_displacements) {
      const auto zeroing_began = std::chrono::steady_clock::now();
      ZeroingOptions zeroing = options.zeroing_options;
      if (!(zeroing.fine_resolution > 0.0)) zeroing.fine_resolution = out.verification_resolution;
      out.zeroing = ZeroDisplacements(checker, space, out.path, ceiling, resolution, zeroing, options.analyser,
                                      budget);
      budget.Charge(out.zeroing.motion_checks);
      if (stop.Interrupted()) return interrupted();
      if (out.zeroing.parts_zeroed > 0 && !budget.Exhausted()) {
        const MinimiserStats again = MinimiseDisplacements(checker, space, out.path, resolution,
                                                           options.minimiser_options, budget);
        budget.Charge(again.motion_checks);
        AddInto(out.minimiser, again);
        if (stop.Interrupted()) return interrupted();
      }
      out.zeroing_time_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - zeroing_began).count();
    }
  }

  out.first_fine_verification = VerifyPath(checker, space, out.path, out.verification_resolution);
  if (out.first_fine_verification.valid) {
    out.repair.repaired = true;
    out.repair.final_verification = out.first_fine_verification;
  } else {
    out.repair = RepairPath(checker, space, out.path, ceiling, out.verification_resolution,
                            options.repair_options, stop);
    if (stop.Interrupted()) return interrupted();
  }
  if (out.first_fine_verification.cut_short || out.repair.final_verification.cut_short)
    return stopped_in_verification();
  if (!out.repair.repaired) {
    const PathVerification& v = out.repair.final_verification;
    out.failure = "the path fails verification at " + std::to_string(out.verification_factor) +
                  "x finer resolution (" + FormatSignificant(out.verification_resolution, 6) + ")";
    if (!v.defects.empty()) out.failure += ": " + DescribeDefect(v.defects.front(), scene);
    if (v.defects.size() > 1) out.failure += " (and " + std::to_string(v.defects.size() - 1) + " more)";
    out.failure += "; it could not be repaired";
  }
  return finish(out.repair.repaired ? PlanStatus::kSolved : PlanStatus::kUnverified);
}

}  // namespace nudge
