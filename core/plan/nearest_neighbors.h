#pragma once
// Exact nearest-neighbour queries over configurations under ConfigSpace::Distance, with
// one-at-a-time insertion (the RRT adds a node per iteration), fast at 10^5 nodes.
//
// Method: every configuration is embedded in R^(7 + 3k) as
//   e(q) = (p, quat, w * o_1, ..., w * o_k)   (unit quat, sign chosen so that its w >= 0).
// For an axis-aligned box of that space and a query, a lower bound of the distance to
// every configuration embedded in the box is
//   sqrt(gap_p^2 + gap_o^2 + (R * 4 asin(c / 2))^2):
// gap_p and gap_o are the Euclidean distances from the query's position and weighted
// offsets to the box's, exact parts of eq. (2); c is the distance from the query's
// quaternion (the nearer of q and -q) to the box's quaternion coordinates, and a unit
// quaternion at chord c from q is a rotation by 4 asin(c / 2), so no rotation in the box
// is nearer (asin is replaced by a truncation of its series, a lower bound within 0.1%).
// For a single point the bound is the distance itself to within that, so pruning is tight.
//
// The embedded points go into kd-trees (split at the median of the widest dimension,
// quaternion spreads counted as 2R times their size, about the arc they stand for; leaves
// of at most kLeafSize points stored contiguously), each node keeping the bounding box of
// its points; a search visits the nearer child first and skips a box whose lower bound
// cannot beat the current answer. When the offsets can add little to any distance (w times
// the sum of the balls' diameters below 1e-3 of the bounds' diagonal, as with the default
// weight) their gaps are left out of the box bounds, which stay lower bounds. Bentley and
// Saxe's logarithmic method keeps the trees balanced whatever the insertion order: static
// trees of kBufferSize * 2^i points, merged like a binary counter as points arrive, plus a
// buffer of fewer than kBufferSize points scanned directly; insertion costs O(log^2 n)
// amortised. A query skips a box only when its lower bound exceeds the current answer by
// more than a slack (1e-9 relative plus 1e-10 of the space's size) that covers rounding,
// and evaluates ConfigSpace::Distance on every point it cannot skip, so the answers are
// exact.
//
// Ties: results are ordered by (distance, index), so among equally distant nodes the
// earliest inserted comes first, exactly as a brute-force scan with the same rule.
// Distances are ConfigSpace::Distance(query, node), argument order included.
//
// Queries are const and keep no state: several threads may query one structure while
// none inserts.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/space/config_space.h"
#include "core/space/configuration.h"

namespace nudge {

struct Neighbor {
  std::size_t index = 0;  ///< insertion index (0 for the first Add)
  double distance = 0.0;  ///< ConfigSpace::Distance(query, node)
  friend bool operator==(const Neighbor&, const Neighbor&) = default;
};

class NearestNeighbors {
 public:
  /// Points of the buffer before it becomes a tree; also the smallest tree's size.
  static constexpr std::size_t kBufferSize = 32;
  /// Most points in a kd-tree leaf.
  static constexpr std::size_t kLeafSize = 8;

  explicit NearestNeighbors(const ConfigSpace& space);

  /// Adds q (PartCount() offsets) and returns its index, which is Size() before the call.
  std::size_t Add(const Configuration& q);
  std::size_t Size() const { return configurations_.size(); }
  bool Empty() const { return configurations_.empty(); }
  const Configuration& At(std::size_t index) const { return configurations_.at(index); }
  /// Every configuration added, in insertion order (index i is At(i)).
  std::span<const Configuration> Configurations() const { return configurations_; }
  void Clear();

  /// The nearest node to q; the structure must not be empty (else it aborts).
  Neighbor Nearest(const Configuration& q) const;
  /// The min(k, Size()) nearest nodes, ascending by (distance, index).
  std::vector<Neighbor> KNearest(const Configuration& q, std::size_t k) const;
  /// Every node with distance <= radius, ascending by (distance, index).
  std::vector<Neighbor> WithinRadius(const Configuration& q, double radius) const;

  const ConfigSpace& Space() const { return space_; }

 private:
  struct KdNode {
    std::uint32_t begin = 0, end = 0;    ///< rows [begin, end) of KdTree::points
    std::int32_t left = -1, right = -1;  ///< children; -1 in a leaf
  };
  /// A static tree over the insertion indices [first, first + count).
  struct KdTree {
    std::size_t first = 0, count = 0;
    std::vector<std::uint32_t> items;  ///< insertion index of each row
    std::vector<double> points;        ///< embedded rows, dim per row, in leaf order
    std::vector<KdNode> nodes;         ///< nodes[0] is the root
    /// Box of node n: (lo, hi) pairs for each dimension, at [2 dim n, 2 dim (n + 1)).
    std::vector<double> boxes;
  };
  class Collector;
  struct Query {
    const Configuration* q = nullptr;
    std::vector<double> e;  ///< embedding
  };

  void Embed(const Configuration& q, double* out) const;
  void BuildTree(KdTree& tree) const;
  std::int32_t BuildNode(KdTree& tree, const std::vector<double>& unordered, std::uint32_t begin,
                         std::uint32_t end) const;
  /// Square of the lower bound for a squared position (and offset) gap po2 and squared
  /// quaternion chord c2.
  double LowerBound2(double po2, double c2) const;
  /// Square of the lower bound from the query to a box.
  double BoxLowerBound2(const double* e, const double* box) const;
  /// Whether a squared lower bound lb2 can still be within `bound` (the slack applied).
  bool MayBeWithin2(double lb2, double bound) const {
    const double b = bound * (1.0 + 1e-9) + absolute_slack_;
    return lb2 <= b * b;
  }
  void Search(const Configuration& q, Collector& collector) const;
  void Visit(const KdTree& tree, std::int32_t node, const Query& query, Collector& collector) const;
  void Offer(std::size_t index, const double* p, const Query& query, Collector& collector) const;

  ConfigSpace space_;
  std::size_t dim_;
  double absolute_slack_;  ///< 1e-10 * (bounds diagonal + pi R + w * sum of 2 play)
  bool offsets_in_boxes_;  ///< whether box bounds include the offset gaps
  std::vector<Configuration> configurations_;
  std::vector<KdTree> trees_;     ///< oldest first; counts strictly decreasing
  std::size_t buffer_first_ = 0;  ///< configurations [buffer_first_, Size()) are in no tree
  std::vector<double> buffer_points_;  ///< their embeddings
};

}  // namespace nudge
