#include "core/analysis/run_turn.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "core/space/interpolation.h"

namespace nudge {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kInfeasible = std::numeric_limits<double>::infinity();
/// The need of q is first computed from poses this many resolutions apart (see Evaluate).
constexpr double kCoarse = 4.0;

/// The ways to turn the run (see the header comment): rigidly as it is, or laid at the
/// binding orientation along a line (the robot's axis nearest the travel, or the travel).
enum class Way { kRigid, kAlongBody, kAlongTravel };

class RunTurner {
 public:
  RunTurner(CollisionChecker& checker, const ConfigSpace& space, PenetrationDepthAnalyser& analyser,
            const Path& path, double resolution, const std::vector<double>& weights, RunTurnResult& result)
      : checker_(checker), space_(space), analyser_(analyser), path_(path), resolution_(resolution),
        weights_(weights), result_(result), mode_(space.InterpolationMode()),
        radius_(std::max(space.RobotRadius(), 1e-12)), margin_(resolution / 40.0) {}

  /// Finds the binding pair, the run and its window; false when there is nothing to turn.
  bool Setup(std::size_t widen) {
    double best = -1.0;
    for (std::size_t j = 0; j < path_.size(); ++j)
      for (std::size_t q = 0; q < weights_.size() && q < path_[j].offsets.size(); ++q) {
        const double v = weights_[q] * path_[j].offsets[q].norm();
        if (v > best) {
          best = v;
          slot_ = q;
          binding_ = j;
        }
      }
    if (!(best > 0.0) || path_.size() < 3 || !(weights_[slot_] > 0.0)) return false;
    objective_ = best;
    weight_ = weights_[slot_];
    length_ = path_[binding_].offsets[slot_].norm();
    escape_ = path_[binding_].offsets[slot_] / length_;
    part_ = analyser_.ActiveParts().at(slot_);
    // The run: consecutive configurations about the binding one where q's offset is not
    // zero, start and goal excluded.
    std::size_t lo = std::clamp<std::size_t>(binding_, 1, path_.size() - 2);
    std::size_t hi = lo;
    while (lo > 1 && path_[lo - 1].offsets[slot_].norm() > 0.0) --lo;
    while (hi + 2 < path_.size() && path_[hi + 1].offsets[slot_].norm() > 0.0) ++hi;
    lo = lo > widen ? std::max<std::size_t>(1, lo - widen) : 1;
    hi = std::min(path_.size() - 2, hi + widen);
    first_ = lo - 1;
    last_ = hi + 1;
    // J outside what the window may change (q's offsets at first_ + 1 .. last_).
    outside_ = 0.0;
    for (std::size_t j = 0; j < path_.size(); ++j)
      for (std::size_t q = 0; q < weights_.size() && q < path_[j].offsets.size(); ++q) {
        if (q == slot_ && j > first_ && j <= last_) continue;
        outside_ = std::max(outside_, weights_[q] * path_[j].offsets[q].norm());
      }
    if (outside_ >= objective_) return false;
    pivot_ = path_[binding_].robot.position;
    reference_ = path_[binding_].robot.rotation;
    Vector3d travel = path_[last_].robot.position - path_[first_].robot.position;
    line_ = travel.norm() > 1e-9 * radius_ ? Vector3d(travel.normalized()) : Vector3d(escape_.unitOrthogonal());
    // The robot's own axis nearest its travel.
    const Eigen::Matrix3d frame = reference_.toRotationMatrix();
    body_axis_ = frame.col(0);
    for (int a = 1; a < 3; ++a)
      if (std::abs(frame.col(a).dot(line_)) > std::abs(body_axis_.dot(line_))) body_axis_ = frame.col(a);
    travel -= travel.dot(escape_) * escape_;
    travel = travel.norm() > 1e-9 * radius_ ? Vector3d(travel.normalized()) : Vector3d(escape_.unitOrthogonal());
    axes_ = {Vector3d(travel.cross(escape_).normalized()), travel, escape_};
    return true;
  }

  double Objective() const { return objective_; }
  double Length() const { return length_; }
  double Weight() const { return weight_; }
  double Radius() const { return radius_; }
  std::size_t First() const { return first_; }
  std::size_t Last() const { return last_; }
  const std::vector<Vector3d>& Axes() const { return axes_; }

  /// J of the path with the run turned by `turn` the given way about the pivot, slid by
  /// -lambda e and q's offsets in the window recomputed; kInfeasible when the window is not
  /// valid or J would not drop below `bound`. `out`: the window's configurations then.
  double Evaluate(const Quaterniond& turn, Way way, double lambda, double bound,
                  std::vector<Configuration>* out) {
    ++result_.evaluations;
    std::vector<Configuration> w(path_.begin() + static_cast<std::ptrdiff_t>(first_),
                                 path_.begin() + static_cast<std::ptrdiff_t>(last_) + 1);
    const std::size_t m = w.size();
    for (std::size_t k = 1; k + 1 < m; ++k) {
      Pose& p = w[k].robot;
      switch (way) {
        case Way::kRigid:
          p.position = pivot_ + turn * (p.position - pivot_);
          p.rotation = (turn * p.rotation).normalized();
          break;
        case Way::kAlongBody:
        case Way::kAlongTravel: {
          const Vector3d& d = way == Way::kAlongBody ? body_axis_ : line_;
          p.position = pivot_ + turn * ((p.position - pivot_).dot(d) * d);
          p.rotation = (turn * reference_).normalized();
          break;
        }
      }
      p.position -= lambda * escape_;
    }
    // The segment after the window, when its offsets change and they interpolate linearly.
    const bool linear = mode_ == ObstacleInterpolation::kLinear;
    const std::optional<Configuration> after =
        linear && last_ + 1 < path_.size() ? std::optional<Configuration>(path_[last_ + 1]) : std::nullopt;
    const double cap = std::min(bound / weight_ - margin_, space_.Play(slot_));
    if (!(cap > 0.0)) return kInfeasible;
    // q's offset at w[k]: first from the poses sampled at kCoarse times the resolution;
    // when the check then finds q alone touched on a segment that offset covers, again
    // from the poses at the resolution itself (the checker's).
    const auto need = [&](std::size_t k, double sampling) {
      double s = 0.0;
      const auto sweep = [&](const Configuration& a, const Configuration& b) {
        const std::int64_t steps = MotionSteps(a, b, space_.RobotRadius(), sampling, mode_);
        if (steps > kMaxMotionPoses) s = cap;  // too many poses to sample: infeasible
        for (std::int64_t i = 0; i <= steps && s < cap; ++i) {
          Configuration c = Interpolate(a, b, static_cast<double>(i) / static_cast<double>(steps), mode_);
          c.offsets[slot_].setZero();
          ++result_.clearing_queries;
          s = std::max(s, analyser_.ClearingAlong(c, part_, escape_, cap));
        }
      };
      sweep(w[k - 1], w[k]);
      if (linear && k + 1 < m) sweep(w[k], w[k + 1]);
      if (linear && k + 1 == m && after) sweep(w[k], *after);
      if (!(s < cap)) return false;
      w[k].offsets[slot_] = s > 0.0 ? Vector3d((s + margin_) * escape_) : Vector3d::Zero();
      return space_.Satisfies(w[k]);
    };
    for (std::size_t k = 1; k < m; ++k)
      if (!need(k, kCoarse * resolution_)) return kInfeasible;
    std::vector<bool> refined(m, false);
    const auto only_q = [&](const ContactSet& c) {
      return c.passive.empty() && c.active.size() == 1 && c.active.front() == part_;
    };
    for (std::size_t k = 0; k + 1 < m;) {
      ++result_.motion_checks;
      const MotionCheck mc = checker_.CheckMotion(w[k], w[k + 1], mode_, resolution_);
      if (mc.free) {
        ++k;
        continue;
      }
      // Teleportation: segment k carries w[k + 1]'s offsets; linear: also w[k]'s.
      std::size_t r = k + 1;
      if (linear && k > 0 && refined[k + 1] && !refined[k]) r = k;
      if (!only_q(mc.contacts) || refined[r]) return kInfeasible;
      refined[r] = true;
      if (!need(r, resolution_)) return kInfeasible;
      if (r < k + 1) k = r - 1;  // the segment before w[r] uses its offset too
    }
    if (after) {
      ++result_.motion_checks;
      if (!checker_.CheckMotion(w[m - 1], *after, mode_, resolution_).free) return kInfeasible;
    }
    double worst = 0.0;
    for (std::size_t k = 1; k < m; ++k) worst = std::max(worst, w[k].offsets[slot_].norm());
    const double j = std::max(outside_, weight_ * worst);
    if (!(j < bound)) return kInfeasible;
    if (out != nullptr) *out = std::move(w);
    return j;
  }

  /// The slide for a given turn (see the header comment), from `start`: {J, lambda},
  /// J = kInfeasible when no slide gives a valid window; `best` only stops the bisection
  /// early once it cannot be beaten.
  std::pair<double, double> Slide(const Quaterniond& turn, Way way, double start, double best) {
    const double precision = resolution_ / 20.0;
    const double reach = length_ + resolution_;
    double good_f = Evaluate(turn, way, start, kInfeasible, nullptr);
    double good = start;
    double bad = start;
    bool have_bad = false;
    if (good_f < kInfeasible) {
      // Slide against e until something stops it.
      for (double step = precision; step <= 2.0 * reach; step *= 2.0) {
        const double lambda = start + step;
        const double f = Evaluate(turn, way, lambda, kInfeasible, nullptr);
        if (!(f < kInfeasible)) {
          bad = lambda;
          have_bad = true;
          break;
        }
        good = lambda;
        good_f = f;
      }
    } else {
      // Slide along e (towards the part) until the window is valid.
      double previous = start;
      for (double step = precision; step <= 2.0 * reach; step *= 2.0) {
        const double lambda = start - step;
        const double f = Evaluate(turn, way, lambda, kInfeasible, nullptr);
        if (f < kInfeasible) {
          good = lambda;
          good_f = f;
          bad = previous;
          have_bad = true;
          break;
        }
        previous = lambda;
      }
      if (!have_bad) return {kInfeasible, 0.0};
    }
    // A slide by d changes every clearing length by at most d, so J by at most the binding
    // weight times d: the bisection stops once no value in the bracket can beat `best`.
    while (have_bad && std::abs(bad - good) > precision &&
           good_f - weight_ * std::abs(bad - good) < best) {
      const double mid = 0.5 * (good + bad);
      const double f = Evaluate(turn, way, mid, kInfeasible, nullptr);
      if (f < kInfeasible) {
        good = mid;
        good_f = f;
      } else {
        bad = mid;
      }
    }
    return {good_f, good};
  }

 private:
  CollisionChecker& checker_;
  const ConfigSpace& space_;
  PenetrationDepthAnalyser& analyser_;
  const Path& path_;
  double resolution_;
  const std::vector<double>& weights_;
  RunTurnResult& result_;
  ObstacleInterpolation mode_;
  double radius_;
  double margin_;
  std::size_t slot_ = 0, binding_ = 0, part_ = 0, first_ = 0, last_ = 0;
  double objective_ = 0.0, weight_ = 1.0, length_ = 0.0, outside_ = 0.0;
  Vector3d escape_ = Vector3d::Zero();
  Vector3d pivot_ = Vector3d::Zero();
  Quaterniond reference_ = Quaterniond::Identity();
  Vector3d line_ = Vector3d::UnitX();       ///< the window's travel, unit
  Vector3d body_axis_ = Vector3d::UnitX();  ///< the robot's axis at b nearest line_
  std::vector<Vector3d> axes_;
};

}  // namespace

RunTurnResult TurnBindingRun(CollisionChecker& checker, const ConfigSpace& space,
                             PenetrationDepthAnalyser& analyser, Path& path, double resolution,
                             const std::vector<double>& weights, double tolerance, int max_evaluations,
                             const StopSignal& stop) {
  RunTurnResult result;
  struct Best {
    double j;
    Quaterniond turn;
    double lambda;
    double angle;
    Way way;
    std::size_t widen;
  };
  std::optional<Best> kept;
  double objective = 0.0;
  double threshold = 0.0;  ///< J must drop below it
  for (const std::size_t widen : {std::size_t{0}, std::size_t{1}, std::size_t{3}}) {
    RunTurner turner(checker, space, analyser, path, resolution, weights, result);
    if (!turner.Setup(widen)) continue;
    objective = turner.Objective();
    threshold = objective - tolerance * turner.Weight();
    const double min_step = resolution / (8.0 * turner.Radius());
    if (min_step > 0.5) break;  // a robot radius under a quarter of the resolution: no turn to resolve
    const double first_step = std::clamp(turner.Length() / turner.Radius(), min_step, 0.5);
    for (const Way way : {Way::kAlongBody, Way::kAlongTravel, Way::kRigid}) {
      if (way == Way::kRigid && widen > 0) continue;  // the rigid turn of the run as it is
      if (stop.Stopped()) return result;
      const bool along = way == Way::kAlongBody || way == Way::kAlongTravel;
      const int budget_end = result.evaluations + max_evaluations;
      Quaterniond turn = Quaterniond::Identity();
      double slide = 0.0;
      // The rigid turn starts from the path itself and must improve on the best so far at
      // every step; the runs laid along a line start from a new path, possibly worse.
      double best = along ? kInfeasible : (kept ? std::min(kept->j, objective) : objective);
      std::optional<Best> found;
      const auto [f0, l0] = turner.Slide(turn, way, 0.0, best);
      if (f0 < best) {
        best = f0;
        slide = l0;
        found = Best{f0, turn, l0, 0.0, way, widen};
      }
      if (along && !found) continue;
      for (double step = first_step; step >= min_step && result.evaluations < budget_end;) {
        bool improved = false;
        for (const Vector3d& axis : turner.Axes()) {
          for (const double sign : {1.0, -1.0}) {
            if (stop.Stopped()) return result;
            const Quaterniond candidate = (Eigen::AngleAxisd(sign * step, axis) * turn).normalized();
            const auto [f, lambda] = turner.Slide(candidate, way, slide, best);
            if (f < best) {
              best = f;
              turn = candidate;
              slide = lambda;
              found = Best{f, candidate, lambda, Eigen::AngleAxisd(candidate).angle(), way, widen};
              improved = true;
              break;
            }
            if (result.evaluations >= budget_end) break;
          }
          if (improved || result.evaluations >= budget_end) break;
        }
        if (!improved) step *= 0.5;
      }
      if (found && (!kept || found->j < kept->j)) kept = found;
    }
    // A wider run only when this one found nothing.
    if (kept && kept->j < threshold) break;
  }
  result.objective_before = objective;
  result.objective_after = objective;
  if (!kept || !(kept->j < threshold)) return result;
  RunTurner turner(checker, space, analyser, path, resolution, weights, result);
  turner.Setup(kept->widen);
  std::vector<Configuration> window;
  const double j = turner.Evaluate(kept->turn, kept->way, kept->lambda, objective, &window);
  if (!(j < kInfeasible)) return result;  // deterministic: cannot happen
  std::copy(window.begin(), window.end(), path.begin() + static_cast<std::ptrdiff_t>(turner.First()));
  result.improved = true;
  result.objective_after = j;
  result.angle_rad = kept->angle;
  result.slide = kept->lambda;
  result.way = static_cast<int>(kept->way);
  result.widen = static_cast<int>(kept->widen);
  return result;
}

}  // namespace nudge
