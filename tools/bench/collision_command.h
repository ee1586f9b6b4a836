#pragma once
// `nudge-bench collision`: the collision backends raced on the same pose sets in one
// process (issue 3). Per scene: queries per second on uniform poses and on poses near the
// start-goal line (InCollision, early exit), and motion checks per second on RRT-like
// short motions at one resolution (both querying every pose; Bullet also with its
// clearance skipping, `bullet-skip`, to show what the skipping buys). Each figure is measured `runs`
// times; the table and the JSON give min, median and max.

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace nudge::bench {

class CollisionCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const;
  int Run();

 private:
  CLI::App* command_ = nullptr;
  std::vector<std::string> scenes_;
  std::vector<std::string> active_;
  int poses_ = 10000;
  int motions_ = 2000;
  int runs_ = 5;
  std::uint64_t seed_ = 1;
  double range_fraction_ = 0.02;
  double resolution_fraction_ = 0.002;
  std::string json_;
};

}  // namespace nudge::bench
