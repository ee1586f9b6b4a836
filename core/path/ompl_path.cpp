#include "core/path/ompl_path.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/util/input_error.h"
#include "core/util/number_format.h"

namespace nudge {
namespace {

std::string Real(double v) { return v == 0.0 ? "0" : FormatSignificant(v, 17); }

}  // namespace

void WriteOmplPath(std::ostream& out, const Path& path) {
  for (const Configuration& c : path) {
    const Eigen::Vector3d& p = c.robot.position;
    const Eigen::Quaterniond& q = c.robot.rotation;
    for (const double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) out << Real(v) << ' ';
    out << '\n';
  }
  out << '\n';
}

std::string OmplPathText(const Path& path) {
  std::ostringstream out;
  WriteOmplPath(out, path);
  return out.str();
}

std::vector<Pose> ReadOmplPath(std::istream& in, const std::string& file_name) {
  std::vector<Pose> poses;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    std::istringstream fields(text);
    std::vector<double> reals;
    std::string field;
    while (fields >> field) {
      const char* begin = field.c_str();
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end != begin + field.size() || !std::isfinite(v))
        throw InputError(file_name, line, "", "expected a finite number, got \"" + field + "\"");
      reals.push_back(v);
    }
    if (reals.empty()) continue;
    if (reals.size() != 7)
      throw InputError(file_name, line, "",
                       "expected 7 numbers (x y z qx qy qz qw: an SE3 state), got " + std::to_string(reals.size()));
    Eigen::Quaterniond q(reals[6], reals[3], reals[4], reals[5]);
    if (!(q.norm() > 0.0)) throw InputError(file_name, line, "", "the quaternion qx qy qz qw is zero");
    if (std::abs(q.norm() - 1.0) > 1e-12) q.normalize();
    Pose pose;
    pose.position = Eigen::Vector3d(reals[0], reals[1], reals[2]);
    pose.rotation = q;
    poses.push_back(pose);
  }
  if (poses.empty()) throw InputError(file_name, std::nullopt, "", "no state in the file (an empty path)");
  return poses;
}

}  // namespace nudge
