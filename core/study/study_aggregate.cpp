#include "core/study/study_aggregate.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace nudge {
namespace {

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double h = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

SampleStats DescribeSamples(std::vector<double> v) {
  SampleStats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size());
  for (const double x : v) s.mean += x;
  s.mean /= n;
  if (v.size() > 1) {
    double ss = 0.0;
    for (const double x : v) ss += (x - s.mean) * (x - s.mean);
    s.stddev = std::sqrt(ss / (n - 1.0));
  }
  s.min = v.front();
  s.max = v.back();
  s.median = Quantile(v, 0.5);
  s.q25 = Quantile(v, 0.25);
  s.q75 = Quantile(v, 0.75);
  return s;
}

StudySummary SummariseStudy(const StudySpec& spec, const std::vector<StudyTrialRecord>& trials) {
  const std::size_t P = spec.grid.plays.size(), V = spec.grid.variants.size();
  std::vector<std::vector<const StudyTrialRecord*>> by_cell(P * V);
  StudySummary out;
  out.expected_trials = TrialCount(spec.grid);
  for (const StudyTrialRecord& t : trials) {
    const auto p = std::find(spec.grid.plays.begin(), spec.grid.plays.end(), t.play);
    const auto v = std::find(spec.grid.variants.begin(), spec.grid.variants.end(), t.variant);
    if (p == spec.grid.plays.end() || v == spec.grid.variants.end()) continue;
    by_cell[static_cast<std::size_t>(p - spec.grid.plays.begin()) * V +
            static_cast<std::size_t>(v - spec.grid.variants.begin())]
        .push_back(&t);
    ++out.trials;
    out.trials_s += t.total_s;
  }
  for (std::size_t pi = 0; pi < P; ++pi)
    for (std::size_t vi = 0; vi < V; ++vi) {
      const auto& list = by_cell[pi * V + vi];
      CellStats c;
      c.play = spec.grid.plays[pi];
      c.variant = spec.grid.variants[vi];
      c.expected = static_cast<std::size_t>(spec.grid.runs);
      c.trials = list.size();
      std::vector<double> time, time_solved, total, iterations, checks, max_used, max_upper, max_lower;
      std::map<std::string, std::size_t> statuses;
      std::vector<std::vector<double>> used(spec.parts.size()), lower(spec.parts.size()), upper(spec.parts.size());
      for (const StudyTrialRecord* t : list) {
        time.push_back(t->time_s);
        total.push_back(t->total_s);
        iterations.push_back(static_cast<double>(t->iterations));
        checks.push_back(static_cast<double>(t->collision_checks));
        ++statuses[ToString(t->status)];
        if (!t->Solved()) continue;
        ++c.solved;
        time_solved.push_back(t->time_s);
        double mu = 0.0, mup = 0.0, mlo = 0.0;
        bool any_pd = false;
        for (std::size_t k = 0; k < t->parts.size() && k < spec.parts.size(); ++k) {
          const StudyTrialPart& part = t->parts[k];
          used[k].push_back(part.used_displacement);
          mu = std::max(mu, part.used_displacement);
          if (part.pd_upper && part.pd_lower) {
            lower[k].push_back(*part.pd_lower);
            upper[k].push_back(*part.pd_upper);
            mup = std::max(mup, *part.pd_upper);
            mlo = std::max(mlo, *part.pd_lower);
            any_pd = true;
          }
        }
        max_used.push_back(mu);
        if (any_pd) {
          max_upper.push_back(mup);
          max_lower.push_back(mlo);
        }
      }
      c.success_rate = c.trials ? static_cast<double>(c.solved) / static_cast<double>(c.trials) : 0.0;
      c.time_s = DescribeSamples(time);
      c.time_solved_s = DescribeSamples(time_solved);
      c.total_s = DescribeSamples(total);
      c.iterations = DescribeSamples(iterations);
      c.collision_checks = DescribeSamples(checks);
      c.statuses.assign(statuses.begin(), statuses.end());
      for (std::size_t k = 0; k < spec.parts.size(); ++k)
        c.parts.push_back({spec.parts[k].name, DescribeSamples(used[k]), DescribeSamples(lower[k]), DescribeSamples(upper[k])});
      c.max_used_displacement = DescribeSamples(max_used);
      c.max_pd_upper = DescribeSamples(max_upper);
      c.max_pd_lower = DescribeSamples(max_lower);
      out.cells.push_back(std::move(c));
    }
  return out;
}

}  // namespace nudge
