// epipoles.source: images through the core's seam (sim/feature_camera.h) with a scripted camera: the
// landmarks' exact projections stand for matched features (the target features are the target image's
// landmarks, their index the id), and the camera loses its matches from a given time. What is tested is the
// core's part: the sensor and the loop act on what the camera gives, and never on a refused estimate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "episervo/io/scene_yaml.h"
#include "episervo/sim/feature_camera.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/simulation.h"
#include "episervo/vision/camera.h"

namespace {

namespace sim = episervo::sim;
namespace vision = episervo::vision;
namespace geo = episervo::geometry;

/// The part the scripted cameras share: the scene's exact projections, matched by landmark id, as a renderer's
/// features would be; each camera scripts what its matches become over the frames.
class ProjectedCamera : public sim::FeatureCamera {
 public:
  ProjectedCamera(const sim::Scenario& sc, const vision::Scene& scene)
      : scene_(scene),
        camera_(sc.camera.alphaX(), sc.camera.alphaY(), sc.camera.image_size_px[0], sc.camera.image_size_px[1]),
        rate_hz_(sc.camera.rate_hz) {
    vision::projectLandmarks(scene_, geo::Pose2{}, camera_, target_);
  }
  const std::vector<Eigen::Vector2d>& targetFeatures() const override { return target_.pixels; }
  double now() const override { return 0.0; }

 protected:
  /// The first camera frame at or after \p t_s.
  long frameAt(double t_s) const { return static_cast<long>(std::ceil(t_s * rate_hz_)); }
  /// The landmarks seen from \p pose and from the target, their ids still the landmarks'.
  void project(const geo::Pose2& pose, vision::Correspondences& out) {
    vision::projectLandmarks(scene_, pose, camera_, current_);
    vision::matchCorrespondences(current_, target_, out);
  }
  /// A landmark id -> its target feature's index (target_.ids is increasing: a binary search).
  int targetIndex(int id) const {
    return static_cast<int>(std::lower_bound(target_.ids.begin(), target_.ids.end(), id) - target_.ids.begin());
  }
  void fillStats(const vision::Correspondences& out, sim::FeatureFrameStats& stats) const {
    stats.features = static_cast<int>(current_.size());
    stats.matches = static_cast<int>(out.size());
  }

  const vision::Scene& scene_;
  long frame_ = 0;

 private:
  vision::CameraModel camera_;
  double rate_hz_;
  vision::ImagePoints target_, current_;
};

/// Matches = the landmarks seen in both views (exact projections); from `lose_at_s` on, only `kept` of them.
class ScriptedCamera final : public ProjectedCamera {
 public:
  ScriptedCamera(const sim::Scenario& sc, const vision::Scene& scene, double lose_at_s, std::size_t kept)
      : ProjectedCamera(sc, scene), lose_at_frame_(frameAt(lose_at_s)), kept_(kept) {}
  void match(const geo::Pose2& pose, vision::Correspondences& out, sim::FeatureFrameStats& stats) override {
    project(pose, out);
    for (int& id : out.ids) id = targetIndex(id);
    if (frame_++ >= lose_at_frame_ && out.size() > kept_) {
      out.ids.resize(kept_);
      out.current.resize(kept_);
      out.target.resize(kept_);
      out.is_outlier.resize(kept_);
    }
    fillStats(out, stats);
  }

 private:
  long lose_at_frame_;
  std::size_t kept_;
};

/// Matches of a camera that, from `from_s` to `until_s`, sees only the floor's landmarks (the floor points and the
/// boxes' bottom corners, all on the plane y = 0.5 m: the epipolar estimate is degenerate, a plane-induced
/// homography that is no rotation), their ids those of the first target features, in order (so the resection
/// against the reconstructed points is refused). Otherwise all the landmarks seen, as ScriptedCamera.
class PlanarSpellCamera final : public ProjectedCamera {
 public:
  PlanarSpellCamera(const sim::Scenario& sc, const vision::Scene& scene, double from_s, double until_s)
      : ProjectedCamera(sc, scene), from_frame_(frameAt(from_s)), until_frame_(frameAt(until_s)) {}
  void match(const geo::Pose2& pose, vision::Correspondences& out, sim::FeatureFrameStats& stats) override {
    project(pose, out);
    const bool spell = frame_ >= from_frame_ && frame_ < until_frame_;
    ++frame_;
    vision::Correspondences kept;
    int wrong_id = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const bool floor = scene_.landmarks[static_cast<std::size_t>(out.ids[i])].position[1] > 0.49;
      if (spell && !floor) continue;
      kept.ids.push_back(spell ? wrong_id++ : targetIndex(out.ids[i]));
      kept.current.push_back(out.current[i]);
      kept.target.push_back(out.target[i]);
      kept.is_outlier.push_back(0);
    }
    out = kept;
    fillStats(out, stats);
  }

 private:
  long from_frame_, until_frame_;
};

/// A camera that, from `from_s` on, returns the view from one fixed pose beside the target, (-3, 0, 0): the current
/// camera's centre is in the target's image plane, the epipole at infinity (refused), and the frame is the same
/// every time, as a rendered view of a robot holding still.
class StillBesideCamera final : public ProjectedCamera {
 public:
  StillBesideCamera(const sim::Scenario& sc, const vision::Scene& scene, double from_s)
      : ProjectedCamera(sc, scene), from_frame_(frameAt(from_s)) {}
  void match(const geo::Pose2& pose, vision::Correspondences& out, sim::FeatureFrameStats& stats) override {
    project(frame_++ >= from_frame_ ? geo::Pose2{-3.0, 0.0, 0.0} : pose, out);
    for (int& id : out.ids) id = targetIndex(id);
    fillStats(out, stats);
  }

 private:
  long from_frame_;
};

sim::Scenario imagesScenario() {
  sim::Scenario sc;
  sc.epipoles.source = sim::EpipolesConfig::Source::Images;
  sc.epipoles.estimator.method = "planar_ransac";
  sc.sim.duration_s = 4.0;
  return sc;
}

vision::Scene room() { return episervo::io::loadScene(std::string(EPISERVO_SOURCE_DIR) + "/scenes/default.yaml"); }

TEST(ImagesSource, WithoutACameraFactoryIsAConfigErrorNamingTheSource) {
  const vision::Scene scene = room();
  try {
    sim::Simulation s(imagesScenario(), &scene);
    FAIL() << "no error";
  } catch (const episervo::ConfigError& e) {
    EXPECT_EQ(e.key(), "epipoles.source");
  }
}

TEST(ImagesSource, ActsOnTheCamerasMatchesAndHoldsWhenTooFewSurvive) {
  const vision::Scene scene = room();
  const sim::Scenario sc = imagesScenario();
  // From t = 2 s, 6 matches survive: fewer than the 8 the estimator needs.
  const sim::FeatureCameraFactory cameras = [](const sim::Scenario& s, const vision::Scene& sc_scene) {
    return std::make_unique<ScriptedCamera>(s, sc_scene, 2.0, 6);
  };
  sim::Simulation simulation(sc, &scene, cameras);
  int acted = 0, held_after_loss = 0, rows_after_loss = 0;
  simulation.run([&](const sim::StepRecord& r) {
    if (r.t < 1.99) {
      // Exact projections: every frame before the loss is accepted, and the robot is driven.
      EXPECT_TRUE(r.measurement_valid) << r.t;
      EXPECT_GE(r.estimate.matches, 8) << r.t;
      acted += (r.commanded.v != 0.0 || r.commanded.w != 0.0) ? 1 : 0;
      if (r.estimate.frame) {
        EXPECT_DOUBLE_EQ(r.estimate.true_inlier_share, 1.0) << r.t;  // no false match given
      }
    } else if (r.t >= 2.0 + 1.0 / sc.camera.rate_hz + sc.sim.dt_s) {
      // After the first frame with 6 matches: refused (too few points), the task holds, zero command.
      ++rows_after_loss;
      EXPECT_FALSE(r.measurement_valid) << r.t;
      EXPECT_EQ(std::string(r.estimate.refusal), "too_few_points") << r.t;
      EXPECT_EQ(r.estimate.matches, 6) << r.t;
      EXPECT_EQ(r.law, episervo::control::Law::Hold) << r.t;
      EXPECT_EQ(r.commanded.v, 0.0) << r.t;
      EXPECT_EQ(r.commanded.w, 0.0) << r.t;
      held_after_loss += r.law == episervo::control::Law::Hold ? 1 : 0;
    }
  });
  EXPECT_GT(acted, 100);
  EXPECT_GT(rows_after_loss, 150);
  EXPECT_EQ(held_after_loss, rows_after_loss);
}

// Degenerate frames far from the target are weak geometry (here: only the floor's points in view), not the goal.
// Without the hand-over nothing tells them apart: three in a row end the servo (law stop, for good). With it, the
// last accepted resection places the robot at about one initial distance: the frames are held (zero command) and
// the servo resumes when the scene is back (README, Limits and failure behaviour).
TEST(ImagesSource, DegenerateFramesFarFromTheTargetHoldWithTheHandover) {
  const vision::Scene scene = room();
  const sim::FeatureCameraFactory cameras = [](const sim::Scenario& s, const vision::Scene& sc_scene) {
    return std::make_unique<PlanarSpellCamera>(s, sc_scene, 1.0, 2.0);
  };
  for (const bool handover : {false, true}) {
    SCOPED_TRACE(handover ? "hand-over" : "no hand-over");
    sim::Scenario sc = imagesScenario();
    if (handover) sc.epipoles.handover = sim::EpipolesConfig::Handover::Resection;
    sim::Simulation simulation(sc, &scene, cameras);
    int degenerate = 0, stopped = 0, held_in_spell = 0, rows_in_spell = 0, acted_after = 0;
    simulation.run([&](const sim::StepRecord& r) {
      const bool in_spell = r.t >= 1.0 + 1.0 / sc.camera.rate_hz && r.t < 2.0;
      if (r.estimate.frame && in_spell) {
        EXPECT_GE(r.estimate.matches, 8) << r.t;
        degenerate += std::string(r.estimate.refusal) == "degenerate" ? 1 : 0;
      }
      stopped += r.law == episervo::control::Law::Stop ? 1 : 0;
      if (in_spell) {
        ++rows_in_spell;
        held_in_spell += r.law == episervo::control::Law::Hold || r.law == episervo::control::Law::Stop ? 1 : 0;
        EXPECT_EQ(r.commanded.v, 0.0) << r.t;
        EXPECT_EQ(r.commanded.w, 0.0) << r.t;
      }
      if (r.t > 2.2) acted_after += (r.commanded.v != 0.0 || r.commanded.w != 0.0) ? 1 : 0;
    });
    EXPECT_GE(degenerate, 25);  // every frame of the spell, refused as degenerate (the resection refused too)
    EXPECT_GT(rows_in_spell, 80);
    EXPECT_EQ(held_in_spell, rows_in_spell);
    if (handover) {
      EXPECT_EQ(stopped, 0);
      EXPECT_GT(acted_after, 150);  // the servo goes on when the scene is back
    } else {
      EXPECT_GT(stopped, 0);
      EXPECT_EQ(acted_after, 0);
    }
  }
}

// A refused frame on which the robot holds is seen again, identical (a rendered view does not change at rest), and
// so refused again: without more, the robot would hold for good (the Fig. 2 a start on the textured room held 9 m
// away on an `epipole_at_infinity` frame). With the hand-over, a refusal repeated on an identical frame is bridged
// by the resected pose, as a degenerate frame is. Here the view from (-3, 0, 0), resected exactly.
TEST(ImagesSource, ARefusalRepeatedOnAnIdenticalFrameIsBridgedByTheHandover) {
  const vision::Scene scene = room();
  const sim::FeatureCameraFactory cameras = [](const sim::Scenario& s, const vision::Scene& sc_scene) {
    return std::make_unique<StillBesideCamera>(s, sc_scene, 1.0);
  };
  for (const bool handover : {false, true}) {
    SCOPED_TRACE(handover ? "hand-over" : "no hand-over");
    sim::Scenario sc = imagesScenario();
    if (handover) sc.epipoles.handover = sim::EpipolesConfig::Handover::Resection;
    sim::Simulation simulation(sc, &scene, cameras);
    int refused = 0, bridged = 0, frames = 0;
    simulation.run([&](const sim::StepRecord& r) {
      if (!r.estimate.frame || r.t < 1.0) return;
      ++frames;
      refused += std::string(r.estimate.refusal) == "epipole_at_infinity" ? 1 : 0;
      if (r.handover.used) {
        ++bridged;
        EXPECT_TRUE(r.measurement_valid) << r.t;
      }
    });
    EXPECT_GT(frames, 80);
    if (handover) {
      EXPECT_GT(bridged, 0);
    } else {
      EXPECT_EQ(refused, frames);  // every frame refused: the robot holds to the end
    }
  }
}

TEST(ImagesSource, ATargetImageWithTooFewFeaturesIsRefused) {
  const vision::Scene scene = room();
  const sim::FeatureCameraFactory cameras = [](const sim::Scenario& s, const vision::Scene& sc_scene) {
    auto camera = std::make_unique<ScriptedCamera>(s, sc_scene, 0.0, 6);
    return camera;
  };
  vision::Scene few = scene;
  few.landmarks.resize(7);  // the target image then has at most 7 features
  try {
    sim::Simulation s(imagesScenario(), &few, cameras);
    FAIL() << "no error";
  } catch (const episervo::ConfigError& e) {
    EXPECT_EQ(e.key(), "scene");
    EXPECT_NE(std::string(e.what()).find("features"), std::string::npos) << e.what();
  }
}

TEST(ImagesSource, RefusesPixelNoiseAndOutliers) {
  sim::Scenario sc = imagesScenario();
  sc.camera.noise.sigma_px = 1.0;
  try {
    sc.validate();
    FAIL() << "no error";
  } catch (const episervo::ConfigError& e) {
    EXPECT_EQ(e.key(), "camera.noise_px");
  }
}

}  // namespace
