#pragma once
/// \file controllers.h
/// \brief The registry of controllers (control/controller.h) that
/// `controller.type` selects.

#include <memory>
#include <string>
#include <vector>

#include "episervo/control/controller.h"
#include "episervo/sim/scenario.h"

namespace episervo {
namespace sim {

/// One registered controller: its `controller.type` name and how a scenario
/// builds it.
struct ControllerType {
  const char *name;
  std::unique_ptr<control::Controller> (*make)(const Scenario &scenario);
  /// It servos on image points: the analytic source then also projects the scene's landmarks
  /// (control::EpipoleMeasurement::points), and the scenario must have a scene.
  bool needs_points = false;
};

/// Whether the controller \p scenario selects servos on image points (ControllerType::needs_points).
bool controllerNeedsPoints(const Scenario &scenario);

/// Every registered controller, in registration order (sim/controllers.cpp: one
/// line each).
const std::vector<ControllerType> &controllerTypes();

/// The names of the registered controllers, `a|b|c`.
std::string controllerTypeNames();

/// The registered controller called \p name, or nullptr.
const ControllerType *findControllerType(const std::string &name);

/// Throws ConfigError (member \p type, `ControllerConfig::type`; the key table
/// names the key `controller.type`) if no controller is registered under \p
/// type (ControllerConfig::validate()).
void requireControllerType(const std::string &type);

/// The controller `controller.type` names, built from \p scenario (not yet
/// initialised). \throws ConfigError (member `ControllerConfig::type`) if no
/// controller has that name.
std::unique_ptr<control::Controller> makeController(const Scenario &scenario);

}  // namespace sim
}  // namespace episervo
