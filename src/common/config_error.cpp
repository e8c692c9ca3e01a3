#include "episervo/common/config_error.h"

#include <cmath>
#include <cstdio>

namespace episervo {
namespace common {

std::string show(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

void requireFinite(const double& value, const char* name) {
  if (!std::isfinite(value)) throw ConfigError(&value, name, "expected a finite number, got " + show(value));
}

void requirePositive(const double& value, const char* name) {
  requireFinite(value, name);
  if (!(value > 0.0)) throw ConfigError(&value, name, "expected a number > 0, got " + show(value));
}

void requireNonNegative(const double& value, const char* name) {
  requireFinite(value, name);
  if (!(value >= 0.0)) throw ConfigError(&value, name, "expected a number >= 0, got " + show(value));
}

void requireAtLeast(const double& value, double min, const char* name) {
  requireFinite(value, name);
  if (!(value >= min)) throw ConfigError(&value, name, "expected a number >= " + show(min) + ", got " + show(value));
}

void requireFraction(const double& value, bool one_allowed, const char* name) {
  requireFinite(value, name);
  if (!(value >= 0.0 && (one_allowed ? value <= 1.0 : value < 1.0)))
    throw ConfigError(&value, name,
                      std::string("expected a number in [0, 1") + (one_allowed ? "]" : ")") + ", got " + show(value));
}

void requireOpen(const double& value, double lo, double hi, const char* interval, const char* name) {
  requireFinite(value, name);
  if (!(value > lo && value < hi))
    throw ConfigError(&value, name, std::string("expected a number in ") + interval + ", got " + show(value));
}

void requireAtLeast(const int& value, int min, const char* name, const char* why) {
  if (value < min)
    throw ConfigError(&value, name,
                      "expected an integer >= " + std::to_string(min) + why + ", got " + std::to_string(value));
}

}  // namespace common
}  // namespace episervo
