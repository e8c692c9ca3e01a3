// The Renderer interface (validation in the non-virtual entry) and NullRenderer.
#include "episervo/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <visp3/core/vpRotationMatrix.h>

#include "render_fixtures.h"

namespace episervo {
namespace render {
namespace {

/// Records what the hook receives.
class SpyRenderer final : public Renderer {
 public:
  SpyRenderer() : Renderer(32, 24) {}
  int calls = 0;
  vpHomogeneousMatrix last;

 protected:
  void doRender(const vpHomogeneousMatrix& cMw, vpImage<vpRGBa>& image) override {
    ++calls;
    last = cMw;
    EXPECT_EQ(image.getWidth(), 32u);
    EXPECT_EQ(image.getHeight(), 24u);
  }
};

TEST(Renderer, PlanarPoseIsTheWorldPoseInCamera) {
  SpyRenderer spy;
  vpImage<vpRGBa> image;
  const geometry::Pose2 pose{-3.0, -8.0, -0.52};
  spy.render(pose, image);
  ASSERT_EQ(spy.calls, 1);
  const vpHomogeneousMatrix expected = geometry::worldPoseInCamera(pose);
  for (unsigned int i = 0; i < 4; ++i)
    for (unsigned int j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(spy.last[i][j], expected[i][j]);
  EXPECT_EQ(image.getWidth(), 32u);  // an empty image is resized
  EXPECT_EQ(image.getHeight(), 24u);
}

TEST(Renderer, RejectsBadInputBeforeTheHook) {
  SpyRenderer spy;
  vpImage<vpRGBa> image(24, 32);
  EXPECT_THROW(spy.render(geometry::Pose2{NAN, 0.0, 0.0}, image), std::invalid_argument);
  EXPECT_THROW(spy.render(geometry::Pose2{0.0, 0.0, INFINITY}, image), std::invalid_argument);
  vpHomogeneousMatrix cMw;
  cMw[0][3] = NAN;
  EXPECT_THROW(spy.render(cMw, image), std::invalid_argument);
  vpHomogeneousMatrix skew;
  skew[0][1] = 0.5;  // not a rotation
  EXPECT_THROW(spy.render(skew, image), std::invalid_argument);
  vpImage<vpRGBa> wrong(24, 31);
  EXPECT_THROW(spy.render(geometry::Pose2{}, wrong), std::invalid_argument);
  EXPECT_EQ(spy.calls, 0);
  spy.render(vpHomogeneousMatrix(), image);
  EXPECT_EQ(spy.calls, 1);
}

TEST(NullRenderer, FillsTheBackground) {
  std::unique_ptr<Renderer> renderer = std::make_unique<NullRenderer>(40, 30, vision::Color{0.1, 0.2, 0.3});
  const vpImage<vpRGBa> image = renderer->render(geometry::Pose2{1.0, -2.0, 0.3});
  ASSERT_EQ(image.getWidth(), 40u);
  ASSERT_EQ(image.getHeight(), 30u);
  EXPECT_EQ(testing::countNot(image, vpRGBa(26, 51, 77)), 0u);
  EXPECT_THROW(NullRenderer(0, 10), std::invalid_argument);
}

TEST(ToRGBa, RoundsAndClamps) {
  EXPECT_TRUE(testing::sameColor(toRGBa({0.0, 0.5, 1.0}), vpRGBa(0, 128, 255)));
  EXPECT_TRUE(testing::sameColor(toRGBa({-1.0, 2.0, NAN}), vpRGBa(0, 255, 0)));
  EXPECT_EQ(toRGBa({0.2, 0.2, 0.2}).A, 255);
}

}  // namespace
}  // namespace render
}  // namespace episervo
