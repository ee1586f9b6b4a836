#include "tools/nudge/text_format.h"
#include "core/util/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nudge::cli {

std::string FormatNumber(double value) {
  if (value == 0.0) return "0";  // also turns -0 into 0
  return FormatSignificant(value, 6);
}

std::string FormatVector(const Eigen::Vector3d& v) {
  std::string out = "[";
  out.append(FormatNumber(v.x())).append(", ").append(FormatNumber(v.y())).append(", ");
  out.append(FormatNumber(v.z())).append("]");
  return out;
}

std::string FormatPose(const Pose& pose) {
  std::string out = "position " + FormatVector(pose.position);
  if (pose.rotation.angularDistance(Eigen::Quaterniond::Identity()) > 1e-12)
    out += ", rpy_deg " + FormatVector(RpyDegFromRotation(pose.rotation));
  return out;
}

void TextTable::Print(std::ostream& out, const std::string& indent) const {
  std::vector<std::size_t> widths;
  for (const auto& row : rows_) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  for (const auto& row : rows_) {
    std::string line = indent;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - row[c].size() + 2, ' ');
    }
    out << line << "\n";
  }
}

}  // namespace nudge::cli
