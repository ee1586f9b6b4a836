#include "core/plan/part_reach.h"

#include <algorithm>
#include <utility>

#include "core/util/demand.h"

namespace nudge {
namespace {

double Distance(const Aabb& box, const Eigen::Vector3d& p) {
  return (p.cwiseMax(box.min).cwiseMin(box.max) - p).norm();
}

bool Overlap(const Aabb& a, const Aabb& b) {
  return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
}

}  // namespace

PartReach::PartReach(std::vector<Aabb> part_boxes, std::vector<double> plays, double reach) : reach_(reach) {
  NUDGE_DEMAND(part_boxes.size() == plays.size(), "PartReach: one play per part box");
  NUDGE_DEMAND(reach >= 0.0, "PartReach: reach must be >= 0");
  grown_ = std::move(part_boxes);
  for (std::size_t i = 0; i < grown_.size(); ++i)
    if (!grown_[i].Empty()) {
      grown_[i].min.array() -= plays[i];
      grown_[i].max.array() += plays[i];
    }
  awake_.assign(grown_.size(), false);
  for (std::size_t i = 0; i < grown_.size(); ++i) asleep_.push_back(i);
  for (std::size_t i = 0; i < grown_.size(); ++i)
    if (grown_[i].Empty()) Wake(i);
}

void PartReach::Wake(std::size_t part) {
  // Depth first over the parts whose grown boxes overlap an awake one's.
  std::vector<std::size_t> stack{part};
  while (!stack.empty()) {
    const std::size_t p = stack.back();
    stack.pop_back();
    if (awake_[p]) continue;
    awake_[p] = true;
    asleep_.erase(std::find(asleep_.begin(), asleep_.end(), p));
    if (grown_[p].Empty()) continue;
    for (const std::size_t q : asleep_)
      if (!grown_[q].Empty() && Overlap(grown_[p], grown_[q])) stack.push_back(q);
  }
}

void PartReach::Update(std::span<const Configuration> tree) {
  if (awake_.empty()) return;
  if (tree.size() < seen_) {  // a new tree
    std::fill(awake_.begin(), awake_.end(), false);
    asleep_.clear();
    for (std::size_t i = 0; i < grown_.size(); ++i) asleep_.push_back(i);
    for (std::size_t i = 0; i < grown_.size(); ++i)
      if (grown_[i].Empty()) Wake(i);
    seen_ = 0;
  }
  for (std::size_t n = seen_; n < tree.size() && !asleep_.empty(); ++n) {
    const Eigen::Vector3d& p = tree[n].robot.position;
    for (std::size_t k = 0; k < asleep_.size();) {
      const std::size_t part = asleep_[k];
      if (Distance(grown_[part], p) <= reach_) {
        Wake(part);
        k = 0;  // Wake may have removed several entries
      } else {
        ++k;
      }
    }
  }
  seen_ = tree.size();
}

std::size_t PartReach::AwakeCount() const {
  return awake_.empty() ? 0 : static_cast<std::size_t>(std::count(awake_.begin(), awake_.end(), true));
}

}  // namespace nudge
