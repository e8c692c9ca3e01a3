#pragma once
/// \file units.h
/// \brief The angle constants: radians inside, degrees at the edges (YAML `_deg` keys, summaries, texts).

namespace episervo {
namespace common {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;  ///< [rad/deg]
constexpr double kRadToDeg = 180.0 / kPi;  ///< [deg/rad]

}  // namespace common
}  // namespace episervo
