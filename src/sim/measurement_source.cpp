/// \file measurement_source.cpp
/// \brief makeMeasurementSource(): the source `epipoles.source` names.

#include "episervo/sim/measurement_source.h"

#include "episervo/sim/analytic_source.h"
#include "episervo/sim/epipole_sensor.h"

namespace episervo {
namespace sim {

std::unique_ptr<MeasurementSource> makeMeasurementSource(const Scenario& scenario, const vision::Scene* scene,
                                                         const FeatureCameraFactory& cameras) {
  switch (scenario.epipoles.source) {
    case EpipolesConfig::Source::Analytic:
      return std::make_unique<AnalyticSource>(scenario, scene);
    case EpipolesConfig::Source::Estimated:
      if (!scene) throw ConfigError("scene", "epipoles.source: estimated needs a scene file");
      return std::make_unique<EpipoleSensor>(scenario, *scene);
    case EpipolesConfig::Source::Images:
      if (!scene) throw ConfigError("scene", "epipoles.source: images needs a scene file");
      if (!cameras)
        throw ConfigError("epipoles.source",
                          "images needs a renderer: this program does not provide one "
                          "(the episervo executable does)");
      return std::make_unique<EpipoleSensor>(scenario, *scene, cameras(scenario, *scene));
  }
  throw ConfigError("epipoles.source", "unknown source");
}

}  // namespace sim
}  // namespace episervo
