// Numbers as they appear in messages.
#pragma once

#include <Eigen/Core>
#include <sstream>
#include <string>

namespace gcasp {

// "(x, y, z)" with `precision` significant digits, for messages that name a
// vector (box extents, sizes).
inline std::string FormatVector(const Eigen::Vector3d& v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

}  // namespace gcasp
