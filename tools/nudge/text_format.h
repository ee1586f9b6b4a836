#pragma once
// Plain-text formatting of numbers, vectors, poses and aligned tables for terminal output.

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.h"

namespace nudge::cli {

/// Up to 6 significant digits, no trailing zeros ("12.5", "0.001", "-3").
std::string FormatNumber(double value);
/// "[x, y, z]" with FormatNumber.
std::string FormatVector(const Eigen::Vector3d& v);
/// "position [x, y, z], rpy_deg [r, p, y]" (rotation omitted when identity).
std::string FormatPose(const Pose& pose);

/// Columns padded to their widest cell.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : rows_{std::move(header)} {}
  void AddRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void Print(std::ostream& out, const std::string& indent = "") const;

 private:
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace nudge::cli
