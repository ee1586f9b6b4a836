#pragma once
// path.csv: a path as a table, one row per configuration (RFC 4180 CSV, "\n" line ends).
//
// Header: index,x,y,z,qw,qx,qy,qz,angle_deg,axis_x,axis_y,axis_z, then
// NAME.dx,NAME.dy,NAME.dz for each active part in offset order (a field holding a comma,
// quote or line break is quoted, quotes doubled). Rows: the configuration's index
// (0-based), the robot's position, its rotation quaternion (w, x, y, z), the same rotation
// as a turn of angle_deg degrees in [0, 180] about a unit axis (AxisAngleDegFromRotation,
// for reading by eye: "90 degrees about z"), then each part's offset, in scene units.
// Numbers are written with 17 significant digits (the angle and axis with 6), so reading a
// file back gives the same doubles. The reader takes the quaternion; it also reads files
// of the older layout without the four angle columns (index,x,y,z,qw,qx,qy,qz, ...).

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/space/plan_result.h"

namespace nudge {

/// Writes the header and one row per configuration. Every configuration must have
/// part_names.size() offsets (else it aborts).
void WritePathCsv(std::ostream& out, const Path& path, const std::vector<std::string>& part_names);
std::string PathCsv(const Path& path, const std::vector<std::string>& part_names);

struct PathTable {
  std::vector<std::string> part_names;
  Path path;
};

/// Reads what WritePathCsv writes (quaternions further than 1e-12 from unit norm are
/// normalised; others are kept bit for bit). Throws InputError naming
/// `file_name`, the line and the column on a malformed header, a wrong field count, a
/// non-number or a non-consecutive index.
PathTable ReadPathCsv(std::istream& in, const std::string& file_name = "path.csv");

}  // namespace nudge
