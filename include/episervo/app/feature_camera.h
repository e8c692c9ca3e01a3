#pragma once
/// \file feature_camera.h
/// \brief The camera of `epipoles.source: images` (sim/feature_camera.h) as the program builds it: each
///        frame renders the current view off-screen (render::OsmesaRenderer, no window; landmark markers
///        not drawn), converts it to grey, detects and describes its features and matches them to the
///        target image's (vision::FeatureMatcher). The target image (the view at the target pose) is
///        rendered and described once, at construction.
///
/// Evaluation only (never given to the estimator): each match is checked against the renderer's depth
/// buffer (render::Renderer::readDepth): the target feature's pixel, back-projected with the depth drawn
/// there (any of its 3 x 3 neighbours: a corner on a silhouette has two surfaces), projected into the
/// current camera at the true pose, must fall within kTrueMatchPx of the current feature; otherwise the
/// match's is_outlier is 1 (log column `true_inlier_share`).

#include <memory>

#include "episervo/sim/feature_camera.h"

namespace episervo {
namespace app {

/// A match is geometrically true when the target point reprojects within this of the current feature [px]:
/// the detectors' localisation error is below 1 px at the finest scale and grows with the pyramid level
/// (ORB: 1.2^level), 3 px is the robust estimators' inlier threshold.
constexpr double kTrueMatchPx = 3.0;

/// Builds, for a scenario and its scene, the rendering feature camera above.
/// \throws std::runtime_error if the OSMesa context cannot be created; render::TextureError for a texture.
std::unique_ptr<sim::FeatureCamera> makeRenderedFeatureCamera(const sim::Scenario& scenario,
                                                              const vision::Scene& scene);

/// makeRenderedFeatureCamera as the factory sim::Simulation takes. Both load the media module
/// (run_images.h: libepiservo_media.so) at their first camera, not before: a run whose epipoles do not
/// come from images never loads it. \throws std::runtime_error if the module cannot be loaded.
sim::FeatureCameraFactory renderedFeatureCameras();

}  // namespace app
}  // namespace episervo

/// The media module's entry point for the camera (the caller owns the result).
extern "C" episervo::sim::FeatureCamera* episervo_media_make_feature_camera(const episervo::sim::Scenario& scenario,
                                                                          const episervo::vision::Scene& scene);
