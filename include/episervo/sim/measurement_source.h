#pragma once
/// \file measurement_source.h
/// \brief Where a camera frame's measurement comes from (`epipoles.source`): the seam between the
///        simulated camera and the controller.
///
/// The simulation (sim/simulation.h) decides when a frame is taken (camera rate, jitter, dropped
/// frames) and asks its source for the measurement at the robot's true pose. Sources:
///  - `analytic` (AnalyticSource): eq. (5) at the true pose with the true alpha_x, and the pose's branch;
///  - `estimated` (EpipoleSensor): the scene's landmarks projected into the target and current
///    images, corrupted, and given to the epipole estimator;
///  - `images` (EpipoleSensor with a FeatureCamera, sim/feature_camera.h): the rendered current view's
///    features matched to the target image's, given to the same estimator.
/// Adding one: a class implementing MeasurementSource in its own file of src/sim/, a value of
/// EpipolesConfig::Source with its name (the key table, io/scenario_yaml.cpp), and one case of
/// makeMeasurementSource().

#include <memory>

#include "episervo/control/measurement.h"
#include "episervo/geometry/pose.h"
#include "episervo/sim/faults.h"
#include "episervo/sim/feature_camera.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/step_record.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace sim {

class ResectionHandover;

class MeasurementSource {
public:
  virtual ~MeasurementSource() = default;

  /// Takes one frame at the robot's true \p pose: fills \p measurement for the controller and
  /// \p record (the `frame`, estimator and refusal columns of log.csv). \p faults: the injector
  /// whose current frame this is (its image faults apply), or nullptr when the source is read
  /// every control period without camera frames (analytic epipoles and no frame fault).
  virtual void measure(const geometry::Pose2& pose, control::EpipoleMeasurement& measurement, EstimateRecord& record,
                       FaultInjector* faults) = 0;

  /// The correspondences of the last frame (run images draw them); nullptr for a source without image points.
  virtual const vision::Correspondences* lastCorrespondences() const { return nullptr; }
  /// The estimator's statistics of the pair (current, initial) of the last frame (step 2); nullptr if not estimated.
  virtual const EstimateRecord* lastThirdViewRecord() const { return nullptr; }
  /// The near-goal hand-over (sim/resection_handover.h); nullptr when the source has none.
  virtual const ResectionHandover* handover() const { return nullptr; }
};

/// The source `epipoles.source` of \p scenario names; \p scene (kept by reference: it must outlive
/// the source) for the estimated and images ones; \p cameras builds the images source's camera.
/// \throws ConfigError (key `scene`) when the estimated or images source has no scene, or its target image
///         has too few landmarks (features); (key `epipoles.source`) for `images` without \p cameras.
std::unique_ptr<MeasurementSource> makeMeasurementSource(const Scenario& scenario, const vision::Scene* scene,
                                                         const FeatureCameraFactory& cameras = {});

}  // namespace sim
}  // namespace episervo
