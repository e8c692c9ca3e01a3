/// \file controllers.cpp
/// \brief The registry of controllers: one line per controller.

#include "episervo/sim/controllers.h"

#include "episervo/control/epipolar_smc_controller.h"
#include "episervo/control/pbvs_controller.h"
#include "episervo/sim/simulation.h"

namespace episervo {
namespace sim {

namespace {

std::unique_ptr<control::Controller> makeEpipolarSmc(const Scenario &s) {
  return std::make_unique<control::EpipolarSmcController>(taskParameters(s));
}

std::unique_ptr<control::Controller> makePbvs(const Scenario &s) {
  return std::make_unique<control::PbvsController>(s.controller.pbvs, s.controller.smc.d);
}

}  // namespace

const std::vector<ControllerType> &controllerTypes() {
  static const std::vector<ControllerType> types = {
      {"epipolar_smc", makeEpipolarSmc},  // the commuted sliding-mode servo of
                                          // the paper (EpipolarSmcTask)
      {"pbvs", makePbvs},                 // PBVS baseline: polar law on the relative pose
  };
  return types;
}

std::string controllerTypeNames() {
  std::string names;
  for (const ControllerType &t : controllerTypes()) names += (names.empty() ? "" : "|") + std::string(t.name);
  return names;
}

const ControllerType *findControllerType(const std::string &name) {
  for (const ControllerType &t : controllerTypes()) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

void requireControllerType(const std::string &type) {
  if (!findControllerType(type))
    throw ConfigError(&type, "ControllerConfig::type",
                      "expected one of " + controllerTypeNames() + ", got \"" + type + "\"");
}

std::unique_ptr<control::Controller> makeController(const Scenario &scenario) {
  requireControllerType(scenario.controller.type);
  return findControllerType(scenario.controller.type)->make(scenario);
}

}  // namespace sim
}  // namespace episervo
