#include "core/plan/rrt_planner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <string>

#include "core/plan/tree_balance.h"
#include "core/util/demand.h"

namespace nudge {
namespace {

/// Most extend steps of one greedy connection (each adds at least one node; a safety net,
/// the loop normally ends at a contact or at x).
constexpr int kMaxConnectSteps = 256;

std::vector<Eigen::Vector3d> PushCentres(const SearchTuning& tuning) {
  return tuning.push_away ? tuning.push_centres : std::vector<Eigen::Vector3d>{};
}

PlannerOptions SamplerOptions(const PlannerOptions& options) {
  PlannerOptions o = options;
  o.goal_bias = 0.0;  // the planner draws the goal bias itself (goal region, see the header)
  return o;
}

}  // namespace

RrtPlanner::RrtPlanner(const ConfigSpace& space, const PlannerOptions& options,
                       CollisionChecker& checker, const Configuration& start,
                       const Configuration& goal, double range, double resolution,
                       std::uint64_t seed, const SearchTuning& tuning)
    : space_(space),
      options_(options),
      tuning_(tuning),
      start_(start),
      goal_(goal),
      range_(range),
      rng_(seed),
      extender_(space, checker, options.extend, range, resolution, tuning.translate_when_blocked,
                PushCentres(tuning), tuning.slide_when_blocked),
      narrow_(space, options.narrow_sampler),
      bidirectional_(options.Bidirectional(space.PartCount() > 0)) {
  NUDGE_DEMAND(space_.Satisfies(start_) && space_.Satisfies(goal_),
               "RrtPlanner: start or goal outside the space");
  NUDGE_DEMAND(options.goal_bias >= 0.0 && options.goal_bias <= 1.0,
               "RrtPlanner: goal_bias " + std::to_string(options.goal_bias) + " outside [0, 1]");
  const PlannerOptions sampler_options = SamplerOptions(options);
  // The aligned rotation sampler's references (core/plan/rotation_sampler.h).
  std::vector<Eigen::Quaterniond> references{start_.robot.rotation, goal_.robot.rotation};
  if (tuning.shape_alignment) {  // core/plan/shape_alignment.h
    extender_.SetSlideFrame(tuning.shape_alignment->inverse());
    for (const Eigen::Quaterniond& r : {start_.robot.rotation, goal_.robot.rotation})
      references.push_back((r * *tuning.shape_alignment).normalized());
  }
  // The start's and the goal's rotations (references 0 and 1) are also turned about the
  // robot's own axes: an assembly at any angle in the world.
  constexpr std::size_t kOwnAxesReferences = 2;
  trees_.emplace_back(space_, TreeDirection::kForward, start_);
  samplers_.emplace_back(space_, sampler_options, NeighbourhoodSettings{}, references, kOwnAxesReferences);
  if (bidirectional_) {
    trees_.emplace_back(space_, TreeDirection::kBackward, goal_);
    samplers_.emplace_back(space_, sampler_options, NeighbourhoodSettings{}, references, kOwnAxesReferences);
  }
  distance_to_goal_ = space_.RobotDistance(start_, goal_);
  SetPartReach(tuning);
  if (tuning.retraction && tuning.robot_centre_radius > 0.0)
    retraction_.emplace(space_, tuning.robot_centre, tuning.robot_centre_radius);
}

void RrtPlanner::SetPartReach(const SearchTuning& tuning) {
  if (tuning.part_boxes.size() != space_.PartCount() || space_.PartCount() == 0) return;
  // An extend moves the reference point at most range_ per step from its node; any robot
  // point lies within the robot's bounding radius of it.
  const double reach = space_.RobotRadius() + range_;
  for (StateSampler& sampler : samplers_) sampler.SetPartReach(PartReach(tuning.part_boxes, space_.Plays(), reach));
}

bool RrtPlanner::AtNodeLimit() const { return options_.max_nodes && NodeCount() >= *options_.max_nodes; }

std::uint64_t RrtPlanner::NodeCount() const {
  std::uint64_t n = 0;
  for (const SearchTree& t : trees_) n += t.Size();
  return n;
}

Configuration RrtPlanner::GoalFor(const Configuration& q) const {
  if (region_ == nullptr) return goal_;
  Configuration goal = goal_;
  if (const std::optional<Pose> pose = region_->Towards(q.robot)) goal.robot = *pose;
  return goal;
}

Configuration RrtPlanner::Shoot(std::size_t tree) {
  const bool biased = rng_.Uniform01() < options_.goal_bias;
  if (biased) {
    Configuration shot = samplers_[tree].SampleSpace(rng_, trees_[tree].Configurations());
    shot.robot = (tree == 0 ? goal_ : start_).robot;
    if (tree == 0 && region_ != nullptr)
      if (const std::optional<Pose> pose = region_->Sample(rng_, goal_.robot.rotation)) shot.robot = *pose;
    return shot;
  }
  if (guide_ != nullptr && rng_.Uniform01() < guide_share_) return guide_->Sample(rng_, guide_first_, guide_last_);
  return narrow_.Sample(rng_, samplers_[tree], trees_[tree].Configurations(), extender_.Checker(),
                        narrow_checks_);
}

void RrtPlanner::NoteNewNodes(std::size_t tree, std::size_t count) {
  if (tree != 0) return;
  const SearchTree& t = trees_[0];
  for (std::size_t i = t.Size() - count; i < t.Size(); ++i) {
    if (const double d = space_.RobotDistance(t.At(i), GoalFor(t.At(i))); d < distance_to_goal_) {
      distance_to_goal_ = d;
      closest_node_ = i;
    }
    if (region_ != nullptr && !region_node_ && region_->Contains(t.At(i).robot)) region_node_ = i;
  }
}

std::optional<std::size_t> RrtPlanner::TryReachGoal(std::size_t x) {
  SearchTree& tree = trees_[0];
  // In the region already: the goal's offsets are tried below, but the node is a goal.
  const std::optional<std::size_t> in_region =
      region_ != nullptr && region_->Contains(tree.At(x).robot) ? std::optional(x) : std::nullopt;
  const Configuration goal = GoalFor(tree.At(x));
  if (SameConfiguration(tree.At(x), goal)) return x;
  if (space_.RobotDistance(tree.At(x), goal) > range_) return in_region;
  std::size_t at = x;
  if (!SameRobotPose(tree.At(x), goal)) {
    Configuration arrived = tree.At(x);
    arrived.robot = goal.robot;
    if (!extender_.CheckSegment(tree.At(x), arrived).free) return in_region;
    const auto added = extender_.AddEdge(tree, x, std::move(arrived), /*checked_as_edge=*/true);
    if (!added) return in_region;
    at = *added;
    NoteNewNodes(0, 1);
    if (SameConfiguration(tree.At(at), goal)) return at;
  }
  if (!extender_.CheckSegment(tree.At(at), goal).free) return region_ != nullptr && at != x ? std::optional(at) : in_region;
  const auto reached = extender_.AddEdge(tree, at, goal, /*checked_as_edge=*/true);
  if (reached) NoteNewNodes(0, 1);
  return reached ? reached : in_region;
}

std::optional<std::size_t> RrtPlanner::TryReachGoalFromNew(std::size_t count) {
  const std::size_t size = trees_[0].Size();
  for (std::size_t i = size - count; i < size; ++i)
    if (const auto g = TryReachGoal(i)) return g;
  return std::nullopt;
}

std::optional<std::size_t> RrtPlanner::ConnectToGoal(std::size_t x) {
  Configuration shot = samplers_[0].SampleSpace(rng_, trees_[0].Configurations());
  shot.robot = GoalFor(trees_[0].At(x)).robot;
  // Greedy: the connection goes on only while each step gets the robot closer to the goal.
  // A blocked step that adds nodes beside the block (a slide along the robot's axes, a
  // push's sidestep) and one back would otherwise repeat up to kMaxConnectSteps times
  // from every new node: in a search that cannot succeed, a bend-channel level made 280
  // nodes and 1,000 motion checks per iteration so (issue 20).
  double closest = space_.RobotDistance(trees_[0].At(x), shot);
  for (int step = 0; step < kMaxConnectSteps; ++step) {
    if (AtNodeLimit()) return std::nullopt;
    const ExtendResult r = extender_.Extend(trees_[0], x, shot);
    if (r.added == 0) return std::nullopt;
    NoteNewNodes(0, static_cast<std::size_t>(r.added));
    if (const auto g = TryReachGoalFromNew(static_cast<std::size_t>(r.added))) return g;
    x = r.last;
    const double d = space_.RobotDistance(trees_[0].At(x), shot);
    if (!(d < closest)) return std::nullopt;
    closest = d;
  }
  return std::nullopt;
}

bool RrtPlanner::Join(std::size_t s, std::size_t g) {
  const SearchTree& start_tree = trees_[0];
  const SearchTree& goal_tree = trees_[1];
  if (!extender_.CheckSegment(start_tree.At(s), goal_tree.At(g)).free) return false;
  path_.clear();
  for (const std::size_t i : start_tree.RootToNode(s)) path_.push_back(start_tree.At(i));
  if (!SameConfiguration(path_.back(), goal_tree.At(g))) path_.push_back(goal_tree.At(g));
  for (std::size_t c = g; goal_tree.Parent(c) != SearchTree::kNoParent; c = goal_tree.Parent(c)) {
    std::vector<Configuration> segment =
        BackwardSegment(goal_tree.At(c), goal_tree.At(goal_tree.Parent(c)), space_.InterpolationMode());
    for (Configuration& q : segment) path_.push_back(std::move(q));
  }
  return true;
}

bool RrtPlanner::Connect(std::size_t grow, std::size_t x) {
  const std::size_t other = 1 - grow;
  // A copy: Extend's shot must not change while a tree grows (x is in the other tree,
  // which this loop does not grow, but the copy keeps that independent of the loop).
  const Configuration target = trees_[other].At(x);
  SearchTree& tree = trees_[grow];
  std::size_t at = tree.Nearest(target).index;
  for (int step = 0;; ++step) {
    if (SameRobotPose(tree.At(at), target))
      return grow == 0 ? Join(at, x) : Join(x, at);
    if (step == kMaxConnectSteps || AtNodeLimit()) return false;
    const ExtendResult r = extender_.Extend(tree, at, target);
    if (r.added == 0) return false;
    NoteNewNodes(grow, static_cast<std::size_t>(r.added));
    at = r.last;
  }
}

std::size_t RrtPlanner::GrowAlongGuide(const StopCondition& stop) {
  const std::vector<Configuration>& points = guide_->Points();
  const std::size_t n = points.size();
  // Up to PathGuide::kMaxPoints short motions each way: the stop is looked at every 64 (a
  // motion of fewer than 16 poses never polls the checker's).
  const auto stopped = [&](std::size_t k) { return k % 64 == 0 && stop.Check(0, NodeCount()).has_value(); };
  std::size_t at = 0, i = 1;
  for (; i < n && !stopped(i); ++i) {
    const auto added = extender_.AddEdge(trees_[0], at, points[i], /*checked_as_edge=*/false);
    if (!added) break;
    NoteNewNodes(0, 1);
    at = *added;
    if (!SameConfiguration(trees_[0].At(at), points[i])) break;  // cut at a contact
  }
  std::size_t j = n - 1;  // the goal tree reaches points[j] .. points[n - 1]
  if (bidirectional_ && i < n) {
    std::size_t back = 0;
    while (j > i && !stopped(n - j)) {
      if (extender_.Checker().InCollision(points[j - 1])) break;
      const auto added = extender_.AddEdge(trees_[1], back, points[j - 1], /*checked_as_edge=*/false);
      if (!added) break;
      back = *added;
      --j;
    }
  }
  // The stretch the trees did not cover, with a margin of a tenth of the guide each side.
  const std::size_t margin = n / 10 + 1;
  guide_first_ = i > margin ? i - margin : 0;
  guide_last_ = std::min(n, std::max(j, i) + margin + 1);
  return at;
}

SearchOutcome RrtPlanner::Run(const StopCondition& stop,
                              const SearchObserver& observer) {
  NUDGE_DEMAND(!ran_, "RrtPlanner::Run called twice (a planner runs once)");
  ran_ = true;
  const auto began = std::chrono::steady_clock::now();
  SearchOutcome out;
  std::uint64_t iterations = 0;
  auto finish = [&](PlanStatus status) {
    out.status = status;
    out.counters.iterations = iterations;
    out.counters.nodes = NodeCount();
    out.counters.collision_checks =
        extender_.Counters().collision_checks + narrow_checks_ + retraction_checks_;
    out.counters.motion_checks = extender_.Counters().motion_checks;
    out.counters.time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    if (status == PlanStatus::kSolved) out.path = std::move(path_);
    out.closest = trees_[0].At(closest_node_);
    out.closest_distance = distance_to_goal_;
    return out;
  };
  auto solved_at = [&](std::size_t goal_node) {
    path_.clear();
    for (const std::size_t i : trees_[0].RootToNode(goal_node)) path_.push_back(trees_[0].At(i));
  };

  // Before the first shot: the start may already see the goal.
  const std::size_t guided = guide_ != nullptr ? GrowAlongGuide(stop) : 0;
  if (bidirectional_) {
    if (Connect(1, guided)) return finish(PlanStatus::kSolved);
  } else if (const auto g = TryReachGoal(guided)) {
    solved_at(*g);
    return finish(PlanStatus::kSolved);
  } else if (tuning_.goal_connect) {
    if (const auto c = ConnectToGoal(guided)) {
      solved_at(*c);
      return finish(PlanStatus::kSolved);
    }
  }

  for (;;) {
    if (const auto status = stop.Check(iterations, NodeCount())) return finish(*status);
    if (options_.max_iterations && iterations >= *options_.max_iterations)
      return finish(PlanStatus::kTimeout);
    if (options_.max_nodes && NodeCount() >= *options_.max_nodes)
      return finish(PlanStatus::kNodeLimit);
    const std::size_t a =
        bidirectional_ ? TreeToGrow(trees_[0].Size(), trees_[1].Size(), iterations, options_.balance_trees)
                       : 0;
    ++iterations;

    const Configuration shot = Shoot(a);
    const std::size_t near = trees_[a].Nearest(shot).index;
    ExtendResult r = extender_.Extend(trees_[a], near, shot);
    NoteNewNodes(a, static_cast<std::size_t>(r.added));
    // PlannerOptions::retraction: stopped short of the shot, walk on along the boundary.
    if (retraction_ && !SameRobotPose(trees_[a].At(r.last), shot)) {
      std::size_t last = r.last;
      if (const int walked = retraction_->Walk(extender_, trees_[a], r.last, shot, rng_, retraction_checks_, last)) {
        NoteNewNodes(a, static_cast<std::size_t>(walked));
        r.added += walked;
        r.last = last;
      }
    }

    if (!bidirectional_) {
      std::optional<std::size_t> g = TryReachGoalFromNew(static_cast<std::size_t>(r.added));
      if (!g && r.added > 0 && tuning_.goal_connect) g = ConnectToGoal(r.last);
      if (g) {
        solved_at(*g);
        return finish(PlanStatus::kSolved);
      }
    } else if (region_node_) {
      solved_at(*region_node_);
      return finish(PlanStatus::kSolved);
    } else if (r.added > 0 && Connect(1 - a, r.last)) {
      return finish(PlanStatus::kSolved);
    }

    if (observer) observer(SearchSnapshot{iterations, NodeCount(), distance_to_goal_});
  }
}

}  // namespace nudge
