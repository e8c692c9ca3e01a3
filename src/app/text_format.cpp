#include "text_format.h"

#include <cmath>
#include <cstdio>

#include "episervo/common/units.h"

namespace episervo {
namespace app {

std::string poseText(const geometry::Pose2& pose) {
  char buf[128];
  // + 0.0: no "-0"
  std::snprintf(buf, sizeof buf, "(%g, %g, %g°)", std::round(pose.x * 1000.0) / 1000.0 + 0.0,
                std::round(pose.z * 1000.0) / 1000.0 + 0.0,
                std::round(pose.phi * common::kRadToDeg * 100.0) / 100.0 + 0.0);
  return buf;
}

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  const std::string s = buf;
  // No "-0.0": a negative value that rounds to zero is written as zero.
  return s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos ? s.substr(1) : s;
}

std::string signedFixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", decimals, value);
  return buf;
}

}  // namespace app
}  // namespace episervo
