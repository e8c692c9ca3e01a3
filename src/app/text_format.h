#pragma once
/// \file text_format.h
/// \brief Numbers and poses as people read them (figure titles, report.md).

#include <string>

#include "episervo/geometry/pose.h"

namespace episervo {
namespace app {

/// `(x, z, phi°)`: x and z in metres to the millimetre, phi in degrees to 0.01°, without
/// trailing zeros or a negative zero, e.g. `(-3, -8, -30°)`.
std::string poseText(const geometry::Pose2& pose);

/// \p value with \p decimals decimals (`%.*f`; a negative value that rounds to zero as zero), or with
/// a sign always (`%+.*f`).
std::string fixed(double value, int decimals);
std::string signedFixed(double value, int decimals);

/// `yes` or `no`.
inline std::string yesNo(bool b) { return b ? "yes" : "no"; }

}  // namespace app
}  // namespace episervo
