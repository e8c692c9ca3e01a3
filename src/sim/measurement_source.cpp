/// \file measurement_source.cpp
/// \brief makeMeasurementSource(): the source `epipoles.source` names.

#include "episervo/sim/measurement_source.h"

#include "episervo/sim/analytic_source.h"
#include "episervo/sim/epipole_sensor.h"

namespace episervo {
namespace sim {

std::unique_ptr<MeasurementSource> makeMeasurementSource(const Scenario& scenario, const vision::Scene* scene) {
  switch (scenario.epipoles.source) {
    case EpipolesConfig::Source::Analytic:
      return std::make_unique<AnalyticSource>(scenario, scene);
    case EpipolesConfig::Source::Estimated:
      if (!scene) throw ConfigError("scene", "epipoles.source: estimated needs a scene file");
      return std::make_unique<EpipoleSensor>(scenario, *scene);
  }
  throw ConfigError("epipoles.source", "unknown source");
}

}  // namespace sim
}  // namespace episervo
