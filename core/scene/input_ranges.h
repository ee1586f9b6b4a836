#pragma once
// The range of every number nudge reads from a scene file, an OMPL.app .cfg or the command
// line, in one table. A number out of its range is bad input (exit 2) naming the key (file
// and line) or the option. S is the scene's size: the largest distance of a mesh vertex
// from its body's origin, over the robot and every part, scale applied (SceneSizeOf).
//
//   what                                 keys / options                         range
//   mesh vertex coordinate, after scale  mesh, scale                            |c| <= 1e15
//   scale (per axis; negative mirrors)   robot.scale, parts[i].scale            1e-6 <= |s| <= 1e6
//   position, bounds, .cfg coordinates   *.position, bounds.*, start.x, ...     |c| <= 1e9 * S
//   play                                 parts[i].play, --active NAME:PLAY      0, or up to 1e9 * S
//   angle                                rpy_deg, angle_deg / .cfg *.theta      |a| <= 1e6 deg / 2e4 rad
//   quaternion, rotation axis            quaternion, axis, *.axis.*             finite, not all zero
//   resolution, range                    planner.*, --resolution, --range       0 < x <= 1e30
//   obstacle weight                      planner.obstacle_weight, --obstacle-weight
//                                                                               1e-12 to 1e12
//   goal bias                            planner.goal_bias, --goal-bias         0 to 1
//   time limit (s)                       planner.time_limit_s / --time-limit    0 < t <= 1e9 / 0 to 1e9
//   threads                              planner.threads, --threads             1 to 256
//   seed                                 planner.seed, --seed                   0 to 2^64 - 1
//   iteration and node limits            max_iterations, max_nodes, --max-*     1 to 2^64 - 1
// and everywhere: a non-zero number must not underflow (below 2.2e-308 in magnitude, like
// 1e-400): it would read as 0 or a denormal (a play of 1e-400 would make a part passive).
//
// Why these: the planner's arithmetic squares and sums lengths (distances, bounding boxes,
// the scene's diagonal, Bullet's transforms). Coordinates up to 1e9 * S <= 1e9 * sqrt(3) *
// 1e15 < 2e24, and offsets weighted by up to 1e12, keep every such sum below 1e80, far from
// overflowing to inf (1.8e308); an inf or NaN there reached CollisionChecker::
// CheckConfiguration as a non-finite pose and aborted (exit 134). The weight may be twelve
// orders of magnitude either side of 1 (the paper uses 1e-3 and 1): beyond, one set of DOFs
// is lost in the other's rounding (doubles hold 16 digits). The scale range admits every
// unit conversion (um to km); the pose count a resolution, a play or a small scale implies
// is limited where motions are made, not here. The time limit becomes a steady_clock
// deadline in int64 nanoseconds (292 years): 1e9 s (31 years) cannot overflow it. 256
// threads is the most a machine runs usefully (std::thread fails, or memory runs out, long
// before 2e9).

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace nudge {

struct Scene;

namespace ranges {

inline constexpr double kMaxMeshCoordinate = 1e15;
inline constexpr double kMinScale = 1e-6;
inline constexpr double kMaxScale = 1e6;
/// Positions, bounds, .cfg coordinates and plays: at most this many times the scene's size.
inline constexpr double kSceneSizeFactor = 1e9;
inline constexpr double kMaxAngleDeg = 1e6;
inline constexpr double kMaxAngleRad = 2e4;
inline constexpr double kMaxStepLength = 1e30;  ///< resolution, range
inline constexpr double kMinObstacleWeight = 1e-12;
inline constexpr double kMaxObstacleWeight = 1e12;
inline constexpr double kMaxTimeLimitS = 1e9;
inline constexpr int kMaxThreads = 256;
inline constexpr std::uint64_t kMaxSeed = std::numeric_limits<std::uint64_t>::max();
inline constexpr std::uint64_t kMaxCount = std::numeric_limits<std::uint64_t>::max();

/// The scene's size S of the table above (its meshes must be loaded).
double SceneSizeOf(const Scene& scene);
/// The largest magnitude of a position, bound or play in this scene: kSceneSizeFactor * S
/// (kMaxMeshCoordinate while the scene has no geometry, S = 0).
double MaxSceneLength(const Scene& scene);
/// "must be at most 1.7e9 mm in magnitude (1e9 times the scene's size, ...)": the words of
/// an out-of-range length's message, before ", got ...".
std::string SceneLengthLimitText(const Scene& scene);

/// Whether number text denotes a non-zero value whose double `value` underflowed: 0 or a
/// denormal from text like "1e-400". Zero text ("0", "-0.0", "0e5") does not.
bool Underflows(std::string_view text, double value);
/// The words for such a number, after "must be ...": "a number 0 or at least 2.2e-308 in magnitude".
std::string UnderflowText();

/// What number text holds, by ParseNumberText.
enum class NumberText { kNumber, kNotFinite, kUnderflow, kNotANumber };
/// Reads the whole of `text` as a decimal or scientific number (std::from_chars' general
/// format: a leading '-' but no '+', no spaces, no hex). "inf", "nan" and text that overflows
/// a double are kNotFinite; non-zero text that underflows (1e-400) is kUnderflow, not 0. Sets
/// `value` for kNumber and kUnderflow (to 0 or the denormal it read as). The readers strip
/// what their format adds (a '+', YAML's ".inf") first.
NumberText ParseNumberText(std::string_view text, double& value);

/// The first vertex whose coordinates, times `scale` (per axis), exceed kMaxMeshCoordinate
/// in magnitude, and its largest such coordinate.
struct CoordinateBeyondLimit {
  std::size_t vertex = 0;
  double largest = 0.0;
};
std::optional<CoordinateBeyondLimit> FindCoordinateBeyondLimit(const std::vector<Eigen::Vector3d>& vertices,
                                                               const Eigen::Vector3d& scale);
/// "FILE has a coordinate of 1.2e+16" + `scaled` + ": mesh coordinates must be at most 1e+15 in
/// magnitude": the message of such a vertex.
std::string CoordinateBeyondLimitText(const std::string& file, double largest, const std::string& scaled = "");

/// Shortest text that reads back as the same double.
std::string FormatNumber(double value);
/// Four significant digits ("1.732e+09"): enough to compare a number with a limit.
std::string FormatRounded(double value);

}  // namespace ranges
}  // namespace nudge
