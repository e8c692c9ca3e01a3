/// \file controllers.cpp
/// \brief The registry of controllers: one line per controller.

#include "episervo/sim/controllers.h"

#include "episervo/control/epipolar_smc_controller.h"
#include "episervo/control/ibvs_controller.h"
#include "episervo/control/pbvs_controller.h"
#include "episervo/control/two_step_controller.h"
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

/// The believed camera of a controller that servos on points; \throws ConfigError without a scene.
control::IbvsCamera pointCamera(const Scenario &s) {
  if (s.scene.empty())
    throw ConfigError("scene", "controller.type: " + s.controller.type +
                                   " servos on the scene's landmarks and needs a scene file (key `scene`)");
  const double a = s.believedAlphaX();
  return {a, a, 0.5 * s.camera.image_size_px[0], 0.5 * s.camera.image_size_px[1]};
}

std::unique_ptr<control::Controller> makeIbvs(const Scenario &s) {
  return std::make_unique<control::IbvsController>(s.controller.ibvs, pointCamera(s));
}

std::unique_ptr<control::Controller> makeTwoStep(const Scenario &s) {
  return std::make_unique<control::TwoStepController>(s.controller.two_step, s.believedAlphaX(), s.controller.smc.d,
                                                      pointCamera(s));
}

}  // namespace

const std::vector<ControllerType> &controllerTypes() {
  static const std::vector<ControllerType> types = {
      {"epipolar_smc", makeEpipolarSmc, false},  // the commuted sliding-mode servo of
                                                 // the paper (EpipolarSmcTask)
      {"pbvs", makePbvs, false},                 // PBVS baseline: polar law on the relative pose
      {"ibvs", makeIbvs, true},                  // IBVS baseline: vpServo on the matched image points
      {"two_step", makeTwoStep, true},           // two-step epipolar servo (Mariottini et al. 2007)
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

bool controllerNeedsPoints(const Scenario &scenario) {
  const ControllerType *t = findControllerType(scenario.controller.type);
  return t && t->needs_points;
}

std::unique_ptr<control::Controller> makeController(const Scenario &scenario) {
  requireControllerType(scenario.controller.type);
  return findControllerType(scenario.controller.type)->make(scenario);
}

}  // namespace sim
}  // namespace episervo
