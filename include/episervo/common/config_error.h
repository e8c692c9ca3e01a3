#pragma once
/// \file config_error.h
/// \brief ConfigError, and the range checks every component's validate() is written with.
///
/// Each component owns its parameter struct, with its defaults and one validate() (e.g.
/// control::EpipolarSmcParams, vision::EstimatorOptions, robot::ActuatorLimits). A failing check
/// names the member by its address, so that whoever holds the struct maps it to its own name for
/// it: sim::Scenario's key table (io/scenario_yaml.h) turns `&scenario.controller.smc.d` into the
/// key `controller.d_m`, with the file and line where it was set.

#include <stdexcept>
#include <string>

namespace episervo {

/// A configuration value out of range or inconsistent. Either key() is the dotted scenario key
/// (e.g. "controller.T_s", "scene"), or member() is the address of the offending member of the
/// struct that was validated, and name() its name there ("EpipolarSmcParams::d").
class ConfigError : public std::invalid_argument {
public:
  /// An error about the scenario key \p key.
  ConfigError(std::string key, const std::string& message)
      : std::invalid_argument(key + ": " + message), key_(std::move(key)), message_(message) {}
  /// An error about the member at \p member, called \p name in its struct.
  ConfigError(const void* member, std::string name, const std::string& message)
      : std::invalid_argument(name + ": " + message), name_(std::move(name)), message_(message), member_(member) {}

  const std::string& key() const { return key_; }          ///< "" for a member error
  const std::string& name() const { return name_; }        ///< the member's name, "" for a key error
  const std::string& message() const { return message_; }  ///< without the key or name
  const void* member() const { return member_; }           ///< nullptr for a key error

private:
  std::string key_, name_, message_;
  const void* member_ = nullptr;
};

namespace common {

/// The checks of validate() functions: each throws ConfigError(&value, name, "expected ..., got ...").
void requireFinite(const double& value, const char* name);
void requirePositive(const double& value, const char* name);             ///< finite and > 0
void requireNonNegative(const double& value, const char* name);          ///< finite and >= 0
void requireAtLeast(const double& value, double min, const char* name);  ///< finite and >= min
/// Finite, in [0, 1] (\p one_allowed) or [0, 1).
void requireFraction(const double& value, bool one_allowed, const char* name);
/// Finite and in the open interval (lo, hi); \p interval is its text, e.g. "(0, pi/2)".
void requireOpen(const double& value, double lo, double hi, const char* interval, const char* name);
/// An integer >= \p min; \p why is appended to the rule, e.g. " (eight correspondences at least)".
void requireAtLeast(const int& value, int min, const char* name, const char* why = "");

/// A number as the messages show it (`%g`).
std::string show(double value);

}  // namespace common
}  // namespace episervo
