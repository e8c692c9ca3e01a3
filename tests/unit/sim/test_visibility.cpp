// sim::LandmarkVisibility (the `visible` column of log.csv) counts exactly the correspondences that
// vision::projectLandmarks() and vision::matchCorrespondences() give a noise-free camera: the landmarks
// of the target image that are also inside the current image.
#include <gtest/gtest.h>

#include "episervo/common/random.h"
#include "episervo/sim/visibility.h"
#include "scene_landmarks.h"
#include "vision_fixtures.h"

namespace ev = episervo::vision;
namespace eg = episervo::geometry;
using namespace episervo::vision::testing;

namespace {
std::size_t correspondences(const ev::Scene& scene, const eg::Pose2& pose, const ev::CameraModel& camera) {
  ev::Correspondences matches;
  makeCorrespondences(scene, pose, camera, matches);
  return matches.size();
}
}  // namespace

// 20 000 random poses (x in [-12, 12] m, z in [-30, 18] m, any heading), the room scene and a random
// one, the paper's camera and a wider one: the counts agree exactly (a landmark within 1e-9 px of the
// image border could in principle round differently; at random poses that has probability ~0).
TEST(LandmarkVisibility, CountsTheCorrespondencesOfANoiseFreeCamera) {
  episervo::common::Random rng(14, 4);
  const ev::Scene room = sceneFrom(defaultSceneLandmarks());
  const ev::Scene random = randomScene(150, rng);
  const ev::CameraModel cameras[] = {paperCamera(), ev::CameraModel(450.0, 470.0, 800, 600)};
  long seen = 0, empty = 0;
  for (const ev::Scene* scene : {&room, &random}) {
    for (const ev::CameraModel& camera : cameras) {
      const episervo::sim::LandmarkVisibility visibility(*scene, camera);
      ev::ImagePoints target;
      ev::projectLandmarks(*scene, eg::Pose2{}, camera, target);
      ASSERT_EQ(visibility.landmarkCount(), target.size());
      for (int i = 0; i < 5000; ++i) {
        const eg::Pose2 pose{rng.uniform(-12.0, 12.0), rng.uniform(-30.0, 18.0), rng.uniform(-M_PI, M_PI)};
        const int n = visibility.count(pose);
        ASSERT_EQ(static_cast<std::size_t>(n), correspondences(*scene, pose, camera))
            << "pose " << pose.x << ", " << pose.z << ", " << pose.phi;
        seen += n > 0;
        empty += n == 0;
      }
    }
  }
  EXPECT_GT(seen, 2000);  // both cases occur
  EXPECT_GT(empty, 2000);
  // The room from the target: 66 of its 72 landmarks (README, Scenes for estimation).
  const episervo::sim::LandmarkVisibility visibility(room, paperCamera());
  EXPECT_EQ(visibility.landmarkCount(), 66u);
  EXPECT_EQ(visibility.count(eg::Pose2{}), 66);
  EXPECT_THROW(episervo::sim::LandmarkVisibility(room, paperCamera(), ev::ProjectionOptions{0.0}),
               std::invalid_argument);
}
