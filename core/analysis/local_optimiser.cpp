#include "core/analysis/local_optimiser.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include <Eigen/Geometry>

#include "core/path/displacement_minimiser.h"
#include "core/space/interpolation.h"
#include "core/path/path_repair.h"
#include "core/path/path_travel.h"
#include "core/path/push_candidates.h"
#include "core/path/path_verifier.h"
#include "core/analysis/run_turn.h"
#include "core/util/demand.h"

namespace nudge {
namespace {

using Eigen::Vector3d;

/// Run turns per optimisation at most (step 3 of the header comment).
constexpr int kMaxRunTurns = 4;
/// Accepted paths verified at the finer resolution at most once the stop has come.
constexpr int kMaxCandidatesAfterStop = 2;


/// Splits segments longer than `max_length` (robot distance) into equal pieces; the new
/// configurations are the interpolation's (with teleportation they carry the segment's
/// end offsets, so the continuous motion is unchanged).
Path Densify(const ConfigSpace& space, const Path& path, double max_length) {
  if (path.size() < 2) return path;
  Path out;
  out.push_back(path.front());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double d = space.RobotDistance(path[i], path[i + 1]);
    // Clamped in double: a huge (or NaN) ratio must not reach the cast.
    const double wanted = std::ceil(d / max_length);
    const int pieces = wanted >= 64.0 ? 64 : wanted >= 1.0 ? static_cast<int>(wanted) : 1;
    for (int k = 1; k < pieces; ++k)
      out.push_back(space.Interpolate(path[i], path[i + 1], static_cast<double>(k) / pieces));
    out.push_back(path[i + 1]);
  }
  return out;
}

struct Binding {
  std::size_t slot = 0;
  std::size_t index = 0;
  double length = 0.0;  ///< |offset| there
};

Binding FindBinding(const Path& path, const std::vector<double>& weights) {
  Binding b;
  double best = -1.0;
  for (std::size_t j = 0; j < path.size(); ++j)
    for (std::size_t q = 0; q < weights.size() && q < path[j].offsets.size(); ++q) {
      const double v = weights[q] * path[j].offsets[q].norm();
      if (v > best) {
        best = v;
        b = {q, j, path[j].offsets[q].norm()};
      }
    }
  return b;
}

class Optimiser {
 public:
  Optimiser(CollisionChecker& checker, const ConfigSpace& space, double resolution, double fine,
            PenetrationDepthAnalyser* analyser, const StopSignal& stop, LocalOptimiserResult& result)
      : checker_(checker), space_(space), resolution_(resolution), fine_(fine), analyser_(analyser),
        stop_(stop), result_(result) {}

  bool SegmentsFree(const Path& path, std::size_t first, std::size_t last) {
    if (path.size() < 2) return true;
    last = std::min(last, path.size() - 2);
    for (std::size_t s = first; s <= last; ++s) {
      ++result_.motion_checks;
      if (!checker_.CheckMotion(path[s], path[s + 1], space_.InterpolationMode(), resolution_).free)
        return false;
    }
    return true;
  }

  /// Pushes robot poses of `path` off the active parts they touch, at resolution `check`,
  /// until every segment is free (see the header comment, step 2). `directions` are the
  /// parts' escape directions to try (unit, world; the robot moves against them). Only
  /// path[0] and path.back() never move. Returns false, leaving `path` partly changed,
  /// when a pose touches a passive part, no direction gives a free pose, or the budget of
  /// pushes ran out.
  bool Push(Path& path, const std::vector<Vector3d>& directions, double check, int budget) {
    if (analyser_ == nullptr) return false;
    const ObstacleInterpolation mode = space_.InterpolationMode();
    // First every configuration in contact by itself (the clamp moved its parts onto the
    // robot) is pushed off in place: the walk below then finds only the contacts between
    // configurations, a few per segment, where pushing the first contact pose of a segment
    // whose end is in contact too would creep along it a margin at a time.
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      if (stop_.Stopped()) return false;
      const ContactSet contacts = checker_.Contacts(path[k]);
      if (contacts.Empty()) continue;
      if (--budget < 0 || !contacts.OnlyActive()) return false;
      std::optional<Configuration> moved =
          PushPose(path, k, path[k], contacts, false, directions, check);
      if (!moved) return false;
      ++result_.pushes;
      path[k] = std::move(*moved);
    }
    std::size_t i = 0;
    while (i + 1 < path.size()) {
      if (stop_.Stopped()) return false;
      ++result_.motion_checks;
      const MotionCheck m = checker_.CheckMotion(path[i], path[i + 1], mode, check);
      if (m.free) {
        ++i;
        continue;
      }
      if (--budget < 0 || !m.contacts.OnlyActive()) return false;
      // The segment's end itself in contact (a carried offset or the clamp put its parts
      // onto the robot there): it is pushed off in place first.
      if (i + 2 < path.size()) {
        const ContactSet end = checker_.Contacts(path[i + 1]);
        if (!end.Empty()) {
          if (!end.OnlyActive()) return false;
          std::optional<Configuration> moved = PushPose(path, i + 1, path[i + 1], end, false, directions, check);
          if (!moved) return false;
          ++result_.pushes;
          path[i + 1] = std::move(*moved);
          continue;
        }
      }
      const double t = m.contact_fraction;
      // The configuration to move: path[i] for the jump pose (the robot still there with
      // path[i + 1]'s offsets), path[i + 1] for the end, else a new one at the contact.
      const bool jump = t <= 0.0;
      const Configuration contact = jump ? JumpPose(path[i], path[i + 1]) : space_.Interpolate(path[i], path[i + 1], t);
      std::size_t k = jump ? i : i + 1;
      const bool insert = !jump && t < 1.0;
      if (k == 0 || (!insert && k + 1 == path.size())) return false;
      std::optional<Configuration> chosen = PushPose(path, i, contact, m.contacts, jump, directions, check);
      if (!chosen && jump && i + 1 < path.size()) {
        // No push clears the jump pose: the parts touched there take path[i]'s offsets on
        // into path[i + 1] (the robot at path[i] is clear with them; no offset grows
        // beyond one the path already has), and segment i is checked again.
        Configuration carried = path[i + 1];
        for (const std::size_t part : m.contacts.active) carried.offsets[SlotOfPart(space_, part)] = path[i].offsets[SlotOfPart(space_, part)];
        if (carried.offsets != path[i + 1].offsets && !checker_.InCollision(JumpPose(path[i], carried))) {
          ++result_.pushes;
          path[i + 1] = std::move(carried);
          continue;
        }
      }
      if (!chosen) return false;
      ++result_.pushes;
      if (insert) {
        path.insert(path.begin() + static_cast<std::ptrdiff_t>(k), std::move(*chosen));
      } else {
        path[k] = std::move(*chosen);
      }
      i = k - 1;
    }
    return true;
  }

  /// The pushed pose for `contact` (on segment i, or path[i] itself; `jump`: the jump pose
  /// of segment i, the robot at path[i]), touching the active parts `contacts` only: the
  /// candidate direction u with the smallest clearing length s whose pose moved by
  /// -(s + margin) u is free and inside the bounds (see Push and the header comment).
  std::optional<Configuration> PushPose(const Path& path, std::size_t i, const Configuration& contact,
                                        const ContactSet& contacts,
                                        bool jump, const std::vector<Vector3d>& directions, double check) {
    const double margin = 0.25 * check;
    const double cap = 4.0 * space_.RobotRadius();
    // Candidates: the round's directions, then per touched part its own offset's direction
    // (and its offsets' on the neighbouring configurations) and the depth's escape
    // direction there, then the six axis directions; none nearly along the motion
    // (pushing the robot back along its way only moves the contact a little further on).
    // The segment's own direction counts only when it is long: after pushes the path
    // zig-zags over short segments whose direction is mostly the pushes' own.
    const std::size_t next = std::min(i + 1, path.size() - 1);
    Vector3d step = path[next].robot.position - path[i].robot.position;
    step = step.norm() >= 0.25 * space_.RobotRadius() ? Vector3d(step.normalized()) : Vector3d::Zero();
    const Vector3d travel = TravelDirection(path, i, 0.25 * space_.RobotRadius());
    const std::vector<Vector3d> candidates = PushCandidates(space_, path, i, contact, contacts, directions, analyser_);
    // With one part touched, its offset there may also turn to the candidate direction
    // (same length: the objective does not grow), so that the robot's push adds to it;
    // not at the jump pose, whose offsets are the next configuration's.
    const bool redirect = !jump && contacts.active.size() == 1;
    const std::size_t redirect_slot = redirect ? SlotOfPart(space_, contacts.active.front()) : 0;
    double best = cap;
    std::optional<Configuration> chosen;
    for (const Vector3d& u : candidates) {
      if (std::abs(u.dot(travel)) >= 0.5 || std::abs(u.dot(step)) >= 0.5) continue;
      for (int variant = 0; variant < (redirect ? 2 : 1); ++variant) {
        Configuration from = contact;
        if (variant == 1) {
          const double length = from.offsets[redirect_slot].norm();
          if (!(length > 0.0) || (from.offsets[redirect_slot] / length - u).norm() < 1e-9) continue;
          from.offsets[redirect_slot] = length * u;
        }
        double s = 0.0;
        for (const std::size_t part : contacts.active) s = std::max(s, analyser_->ClearingAlong(from, part, u, cap));
        if (!(s < cap) || s + margin >= best) continue;
        Configuration moved = jump ? path[i] : from;
        moved.robot.position -= (s + margin) * u;
        if (!space_.Satisfies(moved) || checker_.InCollision(moved)) continue;
        if (jump && checker_.InCollision(JumpPose(moved, path[i + 1]))) continue;
        best = s + margin;
        chosen = std::move(moved);
      }
    }
    return chosen;
  }

  /// Moves path[lo..hi] rigidly by the candidate moves until segments [first, last] are free.
  bool MoveRun(Path& path, std::size_t lo, std::size_t hi, std::size_t first, std::size_t last,
               const Vector3d& escape, const Vector3d& offset_direction, double saved,
               bool& used_escape) {
    std::vector<Vector3d> translations;
    if (escape.norm() > 0.5) translations.push_back(-escape);
    if (offset_direction.norm() > 0.5) translations.push_back(-offset_direction);
    // The axes of the world and of the robot at the run's first configuration (one rigid
    // move for the whole run): core/path/push_candidates.h, AxisDirections.
    const std::vector<Vector3d> axes = AxisDirections(path[lo].robot.rotation);
    translations.insert(translations.end(), axes.begin(), axes.end());
    const double radius = std::max(space_.RobotRadius(), 1e-12);
    const Path original = path;
    for (const double factor : {1.0, 2.0, 0.5}) {
      if (stop_.Stopped()) break;
      const double length = factor * saved;
      for (std::size_t m = 0; m < translations.size() + axes.size(); ++m) {
        for (std::size_t j = lo; j <= hi; ++j) {
          Configuration& c = path[j];
          c = original[j];
          if (m < translations.size()) {
            c.robot.position += length * translations[m];
          } else {
            const Vector3d& w = axes[m - translations.size()];
            c.robot.rotation = (Eigen::AngleAxisd(length / radius, w) * c.robot.rotation).normalized();
          }
        }
        bool inside = true;
        for (std::size_t j = lo; j <= hi && inside; ++j) inside = space_.Satisfies(path[j]);
        if (inside && SegmentsFree(path, first, last)) {
          used_escape = m == 0 && escape.norm() > 0.5;
          return true;
        }
      }
    }
    for (std::size_t j = lo; j <= hi; ++j) path[j] = original[j];
    return false;
  }

  /// One round; returns whether it lowered the binding offset.
  bool Round(Path& path, const std::vector<double>& weights, double eta, std::size_t max_size, bool push) {
    const Binding b = FindBinding(path, weights);
    const double saved = eta * b.length;
    const double target = b.length - saved;
    Path trial = path;
    std::vector<std::size_t> clamped;
    for (std::size_t j = 0; j < trial.size(); ++j) {
      Vector3d& o = trial[j].offsets[b.slot];
      const double n = o.norm();
      if (n > target) {
        o *= target / n;
        clamped.push_back(j);
      }
    }
    if (clamped.empty()) return false;
    // First the pushes along the contact normals, checked at the fine resolution.
    if (push && analyser_ != nullptr) {
      std::vector<Vector3d> directions;
      if (b.length > 0.0) directions.push_back(path[b.index].offsets[b.slot] / b.length);
      Configuration shifted = trial[b.index];
      shifted.robot.position -= shifted.offsets[b.slot];
      const PartDepth d = analyser_->Depth(shifted, analyser_->ActiveParts()[b.slot], DepthDetail::kBracket);
      if (d.escape_direction.norm() > 0.5) directions.push_back(d.escape_direction.normalized());
      Path pushed = trial;
      const int budget = static_cast<int>(max_size > trial.size() ? max_size - trial.size() : 0);
      if (Push(pushed, directions, fine_, budget) && pushed.size() <= max_size) {
        path = std::move(pushed);
        ++result_.push_rounds;
        return true;
      }
      if (stop_.Stopped()) return false;
    }
    const std::size_t n = trial.size();
    const bool teleport = space_.InterpolationMode() == ObstacleInterpolation::kTeleport;
    Vector3d escape = Vector3d::Zero();
    if (analyser_ != nullptr) {
      const std::size_t part = analyser_->ActiveParts()[b.slot];
      escape = analyser_->Depth(path[b.index], part, DepthDetail::kBracket).escape_direction;
    }
    const Vector3d offset_direction =
        b.length > 0.0 ? Vector3d(path[b.index].offsets[b.slot] / b.length) : Vector3d::Zero();
    int moves = 0, escape_moves = 0;
    // Runs of consecutive clamped configurations.
    for (std::size_t r = 0; r < clamped.size();) {
      if (stop_.Stopped()) return false;
      std::size_t e = r;
      while (e + 1 < clamped.size() && clamped[e + 1] == clamped[e] + 1) ++e;
      const std::size_t ja = clamped[r], jb = clamped[e];
      r = e + 1;
      if (ja == 0 && trial.size() > 0 && checker_.InCollision(trial[0])) return false;
      // Segments the clamp changes: ja - 1 .. jb (teleportation), ja - 1 .. jb (+1 linear).
      const std::size_t seg_first = ja > 0 ? ja - 1 : 0;
      const std::size_t seg_last = teleport ? (jb > 0 ? jb - 1 : 0) : jb;
      if (jb == 0 || SegmentsFree(trial, seg_first, seg_last)) continue;
      bool fixed = false;
      for (const std::size_t widen : {std::size_t{0}, std::size_t{1}, std::size_t{3}, n}) {
        if (fixed) break;
        const std::size_t lo = std::max<std::size_t>(1, ja > widen ? ja - widen : 0);
        const std::size_t hi = std::min(n - 2, jb + widen);
        if (n < 3 || lo > hi) break;
        const std::size_t first = std::min(lo, seg_first + 1) - 1;
        const std::size_t last = std::max(hi, seg_last);
        bool used_escape = false;
        if (MoveRun(trial, lo, hi, first, last, escape, offset_direction, saved, used_escape)) {
          fixed = true;
          ++moves;
          if (used_escape) ++escape_moves;
        }
      }
      if (!fixed) return false;
    }
    // Runs may share neighbours: the whole path must still be free.
    const PathVerification v = VerifyPath(checker_, space_, trial, resolution_);
    result_.motion_checks += v.motion_checks;
    if (!v.valid) return false;
    path = std::move(trial);
    result_.robot_moves += moves;
    result_.escape_moves += escape_moves;
    return true;
  }

 private:
  CollisionChecker& checker_;
  const ConfigSpace& space_;
  double resolution_;
  double fine_;
  PenetrationDepthAnalyser* analyser_;
  const StopSignal& stop_;
  LocalOptimiserResult& result_;
};

}  // namespace

double PlayObjective(const Path& path, const std::vector<double>& weights) {
  double j = 0.0;
  for (const Configuration& c : path)
    for (std::size_t q = 0; q < weights.size() && q < c.offsets.size(); ++q)
      j = std::max(j, weights[q] * c.offsets[q].norm());
  return j;
}

LocalOptimiserResult OptimisePlayLocally(CollisionChecker& checker, const ConfigSpace& space,
                                         const Path& path, double resolution,
                                         const std::vector<double>& weights,
                                         PenetrationDepthAnalyser* analyser,
                                         const LocalOptimiserOptions& options) {
  NUDGE_DEMAND(resolution > 0.0 && weights.size() == space.PartCount() && options.verification_factor >= 1,
               "OptimisePlayLocally: bad resolution, weights or verification factor");
  const auto began = std::chrono::steady_clock::now();
  LocalOptimiserResult result;
  result.path = path;
  result.objective_before = PlayObjective(path, weights);
  result.objective_after = result.objective_before;
  result.verified = true;  // the caller's claim for the input
  if (path.size() < 2 || space.PartCount() == 0) return result;
  const double tolerance = options.tolerance > 0.0 ? options.tolerance : resolution / 100.0;
  const double fine = resolution / options.verification_factor;

  Path current = path;
  {
    Path dense = Densify(space, path, std::max(0.25 * space.RobotRadius(), 20.0 * resolution));
    if (dense.size() > path.size()) {
      const PathVerification v = VerifyPath(checker, space, dense, resolution);
      result.motion_checks += v.motion_checks;
      if (v.valid) {
        current = std::move(dense);
        result.densified = true;
      }
    }
  }
  MinimiserOptions minimiser;
  minimiser.tolerance = tolerance;
  const auto minimise = [&](Path& p) {
    const MinimiserStats s = MinimiseDisplacements(checker, space, p, resolution, minimiser, WorkBudget(options.stop));
    result.motion_checks += s.motion_checks;
  };
  minimise(current);

  // Step 2: two descents from the minimised path, the accepted paths of both kept: with the
  // pushes (when there is an analyser), and with the rigid moves alone. Each reaches local
  // minima the other does not (pushes move single poses against the walls; rigid moves
  // keep runs of poses together).
  std::vector<Path> accepted{current};
  Optimiser optimiser(checker, space, resolution, fine, analyser, options.stop, result);
  const std::size_t max_size = 4 * current.size() + 256;
  const Path start = current;
  const auto descend = [&](const Path& from, bool push) {
    current = from;
    double eta = 0.25;
    for (int rounds = 0; rounds < options.max_rounds && !options.stop.Stopped(); ++rounds) {
      const Binding b = FindBinding(current, weights);
      if (weights[b.slot] <= 0.0 || b.length <= 0.0 || eta * b.length < tolerance) break;
      ++result.rounds;
      if (optimiser.Round(current, weights, eta, max_size, push)) {
        ++result.rounds_accepted;
        minimise(current);
        accepted.push_back(current);
        eta = std::min(0.5, eta * 1.5);
      } else {
        eta *= 0.5;
      }
    }
  };
  const auto objective_less = [&](const Path& a, const Path& b) {
    return PlayObjective(a, weights) < PlayObjective(b, weights);
  };
  for (const bool push : {true, false}) {
    if (push && analyser == nullptr) continue;
    descend(start, push);
  }
  // Step 3: the run turns, each followed by both descents from the turned path.
  if (analyser != nullptr) {
    for (int turn = 0; turn < kMaxRunTurns && !options.stop.Stopped(); ++turn) {
      Path turned = *std::min_element(accepted.begin(), accepted.end(), objective_less);
      const RunTurnResult t = TurnBindingRun(checker, space, *analyser, turned, resolution, weights, tolerance,
                                              400, options.stop);
      result.motion_checks += t.motion_checks;
      if (!t.improved) break;
      ++result.run_turns;
      minimise(turned);
      accepted.push_back(turned);
      descend(turned, true);
      descend(turned, false);
    }
  }
  // Step 4: best first (stable: ties keep the order found).
  std::stable_sort(accepted.begin(), accepted.end(), objective_less);

  // The finer verification, from the best accepted path on; once the stop ended the
  // descents, of the best kMaxCandidatesAfterStop only (each is a whole path's check).
  int tried = 0;
  for (auto it = accepted.begin(); it != accepted.end(); ++it) {
    if (PlayObjective(*it, weights) >= result.objective_before) break;
    if (options.stop.Stopped() && tried >= kMaxCandidatesAfterStop) break;
    ++tried;
    const PathVerification v = VerifyPath(checker, space, *it, fine);
    result.motion_checks += v.motion_checks;
    Path candidate = *it;
    bool valid = v.valid;
    if (!valid && analyser != nullptr) {
      // Touches between the poses checked at the resolution: push the robot off them
      // first (it keeps the offsets), at the fine resolution.
      Path pushed = candidate;
      if (optimiser.Push(pushed, {}, fine, static_cast<int>(max_size)) && pushed.size() <= max_size) {
        const PathVerification again = VerifyPath(checker, space, pushed, fine);
        result.motion_checks += again.motion_checks;
        if (again.valid) {
          candidate = std::move(pushed);
          valid = true;
        }
      }
    }
    if (!valid) {
      // Touches between the checked poses: grow the offsets back a few fine steps where
      // they do (core/path/path_repair.h), the accepted path itself as the ceiling.
      Path ceiling = candidate;
      const RepairStats repair = RepairPath(checker, space, candidate, ceiling, fine, {}, options.stop);
      result.motion_checks += repair.motion_checks;
      valid = repair.repaired;
    }
    if (valid && PlayObjective(candidate, weights) < result.objective_before) {
      result.path = std::move(candidate);
      result.objective_after = PlayObjective(result.path, weights);
      break;
    }
  }
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace nudge
