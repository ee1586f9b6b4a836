#include "core/plan/nearest_neighbors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "core/util/demand.h"

namespace nudge {
namespace {

// Distance from x to [lo, hi] (0 inside).
inline double Gap(double x, double lo, double hi) { return std::max({lo - x, x - hi, 0.0}); }

// A lower bound of asin(x) for x in [0, 1]: the Maclaurin series of asin has only positive
// terms, so any truncation is below it. Through x^11 it is within 0.1% of asin at
// x = 1/sqrt(2), the largest value a chord between nearest quaternions gives, and much
// closer for small x; libm's asin would cost more than the rest of a box test.
inline double AsinLowerBound(double x) {
  const double x2 = x * x;
  return x * (1.0 + x2 * (1.0 / 6 + x2 * (3.0 / 40 + x2 * (5.0 / 112 + x2 * (35.0 / 1152 + x2 * (63.0 / 2816))))));
}

// Dimensions of the embedding: position, rotation (4), then the offsets.
constexpr std::size_t kRotationBegin = 3;
constexpr std::size_t kRotationEnd = 7;
inline bool IsRotation(std::size_t d) { return d >= kRotationBegin && d < kRotationEnd; }

}  // namespace

// The answer being built: the k best (distance, index) pairs, or every pair within a radius.
class NearestNeighbors::Collector {
 public:
  static Collector K(std::size_t k) { return Collector(k, std::numeric_limits<double>::infinity(), false); }
  static Collector Radius(double r) { return Collector(0, r, true); }

  /// Distance a node must not exceed to be of interest.
  double Bound() const { return bound_; }

  void Offer(std::size_t index, double distance) {
    const Entry e{distance, index};
    if (by_radius_) {
      if (distance <= bound_) best_.push_back(e);
      return;
    }
    if (best_.size() < k_) {
      best_.push_back(e);
      std::push_heap(best_.begin(), best_.end());
    } else if (e < best_.front()) {
      std::pop_heap(best_.begin(), best_.end());
      best_.back() = e;
      std::push_heap(best_.begin(), best_.end());
    } else {
      return;
    }
    if (best_.size() == k_) bound_ = best_.front().first;
  }

  std::vector<Neighbor> Take() {
    std::sort(best_.begin(), best_.end());
    std::vector<Neighbor> out;
    out.reserve(best_.size());
    for (const auto& [d, i] : best_) out.push_back({i, d});
    return out;
  }

 private:
  using Entry = std::pair<double, std::size_t>;  // (distance, index): max-heap by this order
  Collector(std::size_t k, double bound, bool by_radius) : k_(k), by_radius_(by_radius), bound_(bound) {}

  std::size_t k_;
  bool by_radius_;
  double bound_;
  std::vector<Entry> best_;
};

NearestNeighbors::NearestNeighbors(const ConfigSpace& space)
    : space_(space), dim_(kRotationEnd + 3 * space.PartCount()) {
  double size = (space.BoundsMax() - space.BoundsMin()).norm() + std::numbers::pi * space.RobotRadius();
  double offsets_extent = 0.0;
  for (const double play : space.Plays()) offsets_extent += space.ObstacleWeight() * 2.0 * play;
  absolute_slack_ = 1e-10 * (size + offsets_extent);
  offsets_in_boxes_ = offsets_extent >= 1e-3 * (space.BoundsMax() - space.BoundsMin()).norm();
}

void NearestNeighbors::Embed(const Configuration& q, double* out) const {
  for (int a = 0; a < 3; ++a) out[a] = q.robot.position[a];
  const Eigen::Quaterniond r = q.robot.rotation.normalized();
  const double sign = r.w() < 0.0 ? -1.0 : 1.0;
  for (int a = 0; a < 4; ++a) out[kRotationBegin + a] = sign * r.coeffs()[a];
  const double w = space_.ObstacleWeight();
  for (std::size_t i = 0; i < q.offsets.size(); ++i)
    for (int a = 0; a < 3; ++a) out[kRotationEnd + 3 * i + a] = w * q.offsets[i][a];
}

void NearestNeighbors::Clear() {
  configurations_.clear();
  trees_.clear();
  buffer_first_ = 0;
  buffer_points_.clear();
}

std::size_t NearestNeighbors::Add(const Configuration& q) {
  NUDGE_DEMAND(q.offsets.size() == space_.PartCount(),
               "NearestNeighbors::Add: configuration has " + std::to_string(q.offsets.size()) +
                   " offsets, the space has " + std::to_string(space_.PartCount()));
  NUDGE_DEMAND(configurations_.size() < std::numeric_limits<std::uint32_t>::max(),
               "NearestNeighbors::Add: too many nodes");
  const std::size_t index = configurations_.size();
  configurations_.push_back(q);
  buffer_points_.resize(buffer_points_.size() + dim_);
  Embed(q, buffer_points_.data() + buffer_points_.size() - dim_);

  if (Size() - buffer_first_ < kBufferSize) return index;
  // The buffer becomes a tree; equal-sized trees merge (their index ranges are adjacent).
  KdTree tree;
  tree.first = buffer_first_;
  tree.count = Size() - buffer_first_;
  while (!trees_.empty() && trees_.back().count == tree.count) {
    tree.first = trees_.back().first;
    tree.count *= 2;
    trees_.pop_back();
  }
  BuildTree(tree);
  trees_.push_back(std::move(tree));
  buffer_first_ = Size();
  buffer_points_.clear();
  return index;
}

void NearestNeighbors::BuildTree(KdTree& tree) const {
  // Rows in insertion order first; the build permutes `items`, then rows are laid out in
  // that order so that every leaf's rows are contiguous.
  std::vector<double> unordered(tree.count * dim_);
  for (std::size_t i = 0; i < tree.count; ++i) Embed(configurations_[tree.first + i], unordered.data() + i * dim_);
  tree.items.resize(tree.count);
  for (std::size_t i = 0; i < tree.count; ++i) tree.items[i] = static_cast<std::uint32_t>(tree.first + i);
  const std::size_t expected_nodes = 2 * (tree.count / kLeafSize + 1);
  tree.nodes.clear();
  tree.nodes.reserve(expected_nodes);
  tree.boxes.clear();
  tree.boxes.reserve(expected_nodes * 2 * dim_);
  BuildNode(tree, unordered, 0, static_cast<std::uint32_t>(tree.count));
  tree.points.resize(tree.count * dim_);
  for (std::size_t k = 0; k < tree.count; ++k) {
    const double* row = unordered.data() + (tree.items[k] - tree.first) * dim_;
    std::copy(row, row + dim_, tree.points.data() + k * dim_);
  }
}

std::int32_t NearestNeighbors::BuildNode(KdTree& tree, const std::vector<double>& unordered,
                                         std::uint32_t begin, std::uint32_t end) const {
  const auto id = static_cast<std::int32_t>(tree.nodes.size());
  tree.nodes.push_back({begin, end, -1, -1});
  auto at = [&](std::uint32_t item, std::size_t d) { return unordered[(item - tree.first) * dim_ + d]; };
  // The box of these points, and its widest dimension.
  tree.boxes.resize(tree.boxes.size() + 2 * dim_);
  double* box = tree.boxes.data() + 2 * dim_ * id;
  std::size_t split = 0;
  double spread = 0.0;
  const double rotation_scale = 2.0 * space_.RobotRadius();
  for (std::size_t d = 0; d < dim_; ++d) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::uint32_t k = begin; k < end; ++k) {
      lo = std::min(lo, at(tree.items[k], d));
      hi = std::max(hi, at(tree.items[k], d));
    }
    box[2 * d] = lo;
    box[2 * d + 1] = hi;
    const double s = (IsRotation(d) ? rotation_scale : 1.0) * (hi - lo);
    if (s > spread) {
      spread = s;
      split = d;
    }
  }
  if (end - begin <= kLeafSize || !(spread > 0.0)) return id;  // a leaf (or all points alike)
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(tree.items.begin() + begin, tree.items.begin() + mid, tree.items.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) { return at(a, split) < at(b, split); });
  const std::int32_t left = BuildNode(tree, unordered, begin, mid);
  const std::int32_t right = BuildNode(tree, unordered, mid, end);
  tree.nodes[id].left = left;
  tree.nodes[id].right = right;
  return id;
}

double NearestNeighbors::LowerBound2(double po2, double c2) const {
  const double half_chord = std::min(1.0, 0.5 * std::sqrt(c2));
  const double arc = space_.RobotRadius() * 4.0 * AsinLowerBound(half_chord);
  return po2 + arc * arc;
}

double NearestNeighbors::BoxLowerBound2(const double* e, const double* box) const {
  double po2 = 0.0;
  for (std::size_t d = 0; d < kRotationBegin; ++d) {
    const double g = Gap(e[d], box[2 * d], box[2 * d + 1]);
    po2 += g * g;
  }
  double plus = 0.0, minus = 0.0;
  for (std::size_t d = kRotationBegin; d < kRotationEnd; ++d) {
    const double gp = Gap(e[d], box[2 * d], box[2 * d + 1]);
    const double gm = Gap(-e[d], box[2 * d], box[2 * d + 1]);
    plus += gp * gp;
    minus += gm * gm;
  }
  if (offsets_in_boxes_) {
    for (std::size_t d = kRotationEnd; d < dim_; ++d) {
      const double g = Gap(e[d], box[2 * d], box[2 * d + 1]);
      po2 += g * g;
    }
  }
  return LowerBound2(po2, std::min(plus, minus));
}

void NearestNeighbors::Offer(std::size_t index, const double* p, const Query& query,
                             Collector& collector) const {
  const double* e = query.e.data();
  double po2 = 0.0;
  for (std::size_t d = 0; d < kRotationBegin; ++d) po2 += (e[d] - p[d]) * (e[d] - p[d]);
  double plus = 0.0, minus = 0.0;
  for (std::size_t d = kRotationBegin; d < kRotationEnd; ++d) {
    plus += (e[d] - p[d]) * (e[d] - p[d]);
    minus += (e[d] + p[d]) * (e[d] + p[d]);
  }
  const double bound = collector.Bound();
  const double robot2 = LowerBound2(po2, std::min(plus, minus));
  if (!MayBeWithin2(robot2, bound)) return;
  if (offsets_in_boxes_) {
    double offsets2 = 0.0;
    for (std::size_t d = kRotationEnd; d < dim_; ++d) offsets2 += (e[d] - p[d]) * (e[d] - p[d]);
    if (!MayBeWithin2(robot2 + offsets2, bound)) return;
  }
  collector.Offer(index, space_.Distance(*query.q, configurations_[index]));
}

void NearestNeighbors::Visit(const KdTree& tree, std::int32_t node_id, const Query& query,
                             Collector& collector) const {
  const KdNode& node = tree.nodes[node_id];
  if (node.left < 0) {
    for (std::uint32_t k = node.begin; k < node.end; ++k)
      Offer(tree.items[k], tree.points.data() + k * dim_, query, collector);
    return;
  }
  const double* e = query.e.data();
  std::int32_t first = node.left, second = node.right;
  double lb_first = BoxLowerBound2(e, tree.boxes.data() + 2 * dim_ * first);
  double lb_second = BoxLowerBound2(e, tree.boxes.data() + 2 * dim_ * second);
  if (lb_second < lb_first) {
    std::swap(first, second);
    std::swap(lb_first, lb_second);
  }
  if (MayBeWithin2(lb_first, collector.Bound())) Visit(tree, first, query, collector);
  if (MayBeWithin2(lb_second, collector.Bound())) Visit(tree, second, query, collector);
}

void NearestNeighbors::Search(const Configuration& q, Collector& collector) const {
  NUDGE_DEMAND(q.offsets.size() == space_.PartCount(),
               "NearestNeighbors: query has " + std::to_string(q.offsets.size()) +
                   " offsets, the space has " + std::to_string(space_.PartCount()));
  Query query;
  query.q = &q;
  query.e.resize(dim_);
  Embed(q, query.e.data());
  for (const KdTree& tree : trees_) {  // largest first: it gives a good bound early
    if (MayBeWithin2(BoxLowerBound2(query.e.data(), tree.boxes.data()), collector.Bound()))
      Visit(tree, 0, query, collector);
  }
  for (std::size_t i = buffer_first_; i < Size(); ++i)
    Offer(i, buffer_points_.data() + (i - buffer_first_) * dim_, query, collector);
}

Neighbor NearestNeighbors::Nearest(const Configuration& q) const {
  NUDGE_DEMAND(!Empty(), "NearestNeighbors::Nearest on an empty structure");
  Collector collector = Collector::K(1);
  Search(q, collector);
  return collector.Take().front();
}

std::vector<Neighbor> NearestNeighbors::KNearest(const Configuration& q, std::size_t k) const {
  if (k == 0 || Empty()) return {};
  Collector collector = Collector::K(k);
  Search(q, collector);
  return collector.Take();
}

std::vector<Neighbor> NearestNeighbors::WithinRadius(const Configuration& q, double radius) const {
  if (!(radius >= 0.0)) return {};
  Collector collector = Collector::Radius(radius);
  Search(q, collector);
  return collector.Take();
}

}  // namespace nudge
