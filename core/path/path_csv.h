#pragma once
// path.csv: a path as a table, one row per configuration (RFC 4180 CSV, "\n" line ends).
//
// Header: index,x,y,z,qw,qx,qy,qz, then NAME.dx,NAME.dy,NAME.dz for each active part in
// offset order (a field holding a comma, quote or line break is quoted, quotes doubled).
// Rows: the configuration's index (0-based), the robot's position, its rotation quaternion
// (w, x, y, z), then each part's offset, in scene units. Numbers are written with 17
// significant digits, so reading a file back gives the same doubles.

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
