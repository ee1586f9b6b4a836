#include "core/path/path_csv.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "core/geometry/pose.h"
#include "core/util/demand.h"
#include "core/util/input_error.h"
#include "core/util/number_format.h"

namespace nudge {
namespace {

constexpr const char* kRobotColumns[] = {"index", "x", "y", "z", "qw", "qx", "qy", "qz"};
/// After kRobotColumns since issue 22; files without them are still read.
constexpr const char* kAngleColumns[] = {"angle_deg", "axis_x", "axis_y", "axis_z"};
constexpr const char* kOffsetSuffixes[] = {".dx", ".dy", ".dz"};

std::string Quote(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string Number(double v) {
  if (v == 0.0) return "0";  // also -0
  return FormatSignificant(v, 17);
}

/// The angle columns: for the eye, so 6 significant digits, and 0 below 1e-9.
std::string Rounded(double v) {
  if (std::abs(v) < 1e-9) return "0";
  return FormatSignificant(v, 6);
}

/// Splits one CSV record; a quoted field may hold commas, doubled quotes and line breaks
/// (then more lines are read). Returns false at the end of the input.
bool ReadRecord(std::istream& in, std::vector<std::string>& fields, int& line,
                const std::string& file_name) {
  fields.clear();
  std::string text;
  if (!std::getline(in, text)) return false;
  ++line;
  const int first_line = line;
  std::string field;
  bool quoted = false;
  std::size_t i = 0;
  while (true) {
    if (i == text.size()) {
      if (quoted) {
        std::string more;
        if (!std::getline(in, more))
          throw InputError(file_name, first_line, "", "unterminated quoted field");
        ++line;
        field += '\n';
        text = more;
        i = 0;
        continue;
      }
      break;
    }
    const char c = text[i++];
    if (quoted) {
      if (c == '"') {
        if (i < text.size() && text[i] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c == '\r' && i == text.size()) {
      // tolerate CRLF line ends
    } else {
      field += c;
    }
  }
  fields.push_back(field);
  return true;
}

double ParseNumber(const std::string& text, const std::string& file_name, int line,
                   const std::string& column) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || !std::isfinite(v))
    throw InputError(file_name, line, column, "expected a finite number, got \"" + text + "\"");
  return v;
}

}  // namespace

void WritePathCsv(std::ostream& out, const Path& path, const std::vector<std::string>& part_names) {
  std::string header;
  for (const char* c : kRobotColumns) {
    if (!header.empty()) header += ',';
    header += c;
  }
  for (const char* c : kAngleColumns) {
    header += ',';
    header += c;
  }
  for (const auto& name : part_names)
    for (const char* s : kOffsetSuffixes) {
      header += ',';
      header += Quote(name + s);
    }
  out << header << "\n";
  for (std::size_t j = 0; j < path.size(); ++j) {
    const Configuration& c = path[j];
    NUDGE_DEMAND(c.offsets.size() == part_names.size(),
                 "WritePathCsv: configuration " + std::to_string(j) + " has " +
                     std::to_string(c.offsets.size()) + " offsets for " + std::to_string(part_names.size()) +
                     " parts");
    const Eigen::Quaterniond& q = c.robot.rotation;
    out << j << "," << Number(c.robot.position.x()) << "," << Number(c.robot.position.y()) << ","
        << Number(c.robot.position.z()) << "," << Number(q.w()) << "," << Number(q.x()) << ","
        << Number(q.y()) << "," << Number(q.z());
    const AxisAngleDeg turn = AxisAngleDegFromRotation(q);
    out << "," << Rounded(turn.degrees) << "," << Rounded(turn.axis.x()) << "," << Rounded(turn.axis.y()) << ","
        << Rounded(turn.axis.z());
    for (const auto& o : c.offsets)
      out << "," << Number(o.x()) << "," << Number(o.y()) << "," << Number(o.z());
    out << "\n";
  }
}

std::string PathCsv(const Path& path, const std::vector<std::string>& part_names) {
  std::ostringstream out;
  WritePathCsv(out, path, part_names);
  return out.str();
}

PathTable ReadPathCsv(std::istream& in, const std::string& file_name) {
  PathTable table;
  std::vector<std::string> fields;
  int line = 0;
  if (!ReadRecord(in, fields, line, file_name))
    throw InputError(file_name, std::nullopt, "", "empty file; expected a header line");
  const std::size_t pose_columns = std::size(kRobotColumns);
  const bool angles = fields.size() > pose_columns && fields[pose_columns] == kAngleColumns[0];
  const std::size_t robot_columns = pose_columns + (angles ? std::size(kAngleColumns) : 0);
  if (fields.size() < robot_columns || (fields.size() - robot_columns) % 3 != 0)
    throw InputError(file_name, line, "", "expected a header of " + std::to_string(robot_columns) +
                                              " + 3 per part columns, got " + std::to_string(fields.size()));
  for (std::size_t c = 0; c < robot_columns; ++c) {
    const char* expected = c < pose_columns ? kRobotColumns[c] : kAngleColumns[c - pose_columns];
    if (fields[c] != expected)
      throw InputError(file_name, line, "column " + std::to_string(c + 1),
                       "expected \"" + std::string(expected) + "\", got \"" + fields[c] + "\"");
  }
  for (std::size_t c = robot_columns; c < fields.size(); c += 3) {
    const std::string& first = fields[c];
    const std::string suffix = kOffsetSuffixes[0];
    if (first.size() <= suffix.size() || first.compare(first.size() - suffix.size(), suffix.size(), suffix) != 0)
      throw InputError(file_name, line, "column " + std::to_string(c + 1),
                       "expected NAME.dx, got \"" + first + "\"");
    const std::string name = first.substr(0, first.size() - suffix.size());
    for (int k = 1; k < 3; ++k)
      if (fields[c + k] != name + kOffsetSuffixes[k])
        throw InputError(file_name, line, "column " + std::to_string(c + k + 1),
                         "expected \"" + name + kOffsetSuffixes[k] + "\", got \"" + fields[c + k] + "\"");
    table.part_names.push_back(name);
  }
  const std::size_t columns = fields.size();
  while (ReadRecord(in, fields, line, file_name)) {
    if (fields.size() == 1 && fields[0].empty()) continue;  // blank line
    if (fields.size() != columns)
      throw InputError(file_name, line, "", "expected " + std::to_string(columns) + " fields, got " +
                                                std::to_string(fields.size()));
    std::vector<double> v(columns);
    for (std::size_t c = 0; c < columns; ++c) {
      const std::string column = c < pose_columns    ? kRobotColumns[c]
                                 : c < robot_columns ? kAngleColumns[c - pose_columns]
                                                   : table.part_names[(c - robot_columns) / 3] +
                                                         kOffsetSuffixes[(c - robot_columns) % 3];
      v[c] = ParseNumber(fields[c], file_name, line, column);
    }
    if (v[0] != static_cast<double>(table.path.size()))
      throw InputError(file_name, line, "index", "expected " + std::to_string(table.path.size()) +
                                                     ", got \"" + fields[0] + "\"");
    Configuration q;
    q.robot.position = {v[1], v[2], v[3]};
    Eigen::Quaterniond rotation(v[4], v[5], v[6], v[7]);
    if (!(rotation.norm() > 0.0)) throw InputError(file_name, line, "qw", "zero quaternion");
    q.robot.rotation =
        std::abs(rotation.norm() - 1.0) <= 1e-12 ? rotation : rotation.normalized();
    for (std::size_t c = robot_columns; c < columns; c += 3) q.offsets.emplace_back(v[c], v[c + 1], v[c + 2]);
    table.path.push_back(std::move(q));
  }
  return table;
}

}  // namespace nudge
