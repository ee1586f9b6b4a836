#pragma once
// Exact nearest-neighbour queries over configurations under ConfigSpace::Distance, with
// one-at-a-time insertion (the RRT adds a node per iteration), fast at 10^5 nodes: the
// configurations embedded in R^(7 + 3k), in kd-trees kept balanced by Bentley and Saxe's
// logarithmic method, searched with a lower bound of the distance to a box (how, and why
// the bound holds: docs/algorithms.md, "Nearest neighbours").
//
// Contract: the answers are exact (ConfigSpace::Distance is evaluated on every node a
// query cannot skip; a box is skipped only when its lower bound exceeds the current answer
// by more than a rounding slack). Ties: results are ordered by (distance, index), so among
// equally distant nodes the earliest inserted comes first, exactly as a brute-force scan
// with the same rule. Distances are ConfigSpace::Distance(query, node), argument order
// included. Insertion costs O(log^2 n) amortised. Queries are const and keep no state:
// several threads may query one structure while none inserts.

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
