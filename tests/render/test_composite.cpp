// 2-D annotation, map and composite frame.
#include "episervo/render/composite.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render_fixtures.h"

namespace episervo {
namespace render {
namespace {

const vpRGBa kGrey(128, 128, 128);

vpImage<vpRGBa> greyView() { return vpImage<vpRGBa>(480, 640, kGrey); }

vpRGBa rgba(const vpColor& c) { return vpRGBa(c.R, c.G, c.B); }

/// Number of pixels of colour c in the rectangle [u0, u1) x [v0, v1).
std::size_t countIn(const vpImage<vpRGBa>& I, const vpRGBa& c, unsigned u0, unsigned u1, unsigned v0, unsigned v1) {
  std::size_t n = 0;
  for (unsigned int i = v0; i < v1 && i < I.getHeight(); ++i)
    for (unsigned int j = u0; j < u1 && j < I.getWidth(); ++j) n += testing::sameColor(I[i][j], c) ? 1 : 0;
  return n;
}

vision::Scene mapScene() {
  vision::Scene s;
  s.boxes.push_back({{2.0, 0.0, 5.0}, {1.0, 1.0, 1.0}, 0.3, {}});
  vision::Quad wall;
  wall.corner = {-4.0, -2.0, 10.0};
  wall.u_edge = {8.0, 0.0, 0.0};
  wall.v_edge = {0.0, 2.5, 0.0};
  s.quads.push_back(wall);
  s.landmarks.push_back({{-1.0, -1.0, 10.0}, {1.0, 0.0, 0.0}});
  return s;
}

TEST(AnnotateView, DrawsPointsLinesAndText) {
  vpImage<vpRGBa> I = greyView();
  ViewAnnotation a;
  a.current_points = {{100.0, 300.0}, {NAN, 10.0}, {-5000.0, 200.0}};
  a.target_points = {{200.0, 350.0}, {50.0, 50.0}, {300.0, 200.0}};
  a.law = "decoupling (14)";
  a.time_s = 3.25;
  AnnotationStyle style;
  annotateView(I, a, style);
  EXPECT_GT(countIn(I, rgba(style.current_color), 95, 106, 295, 306), 5u);
  EXPECT_GT(countIn(I, rgba(style.target_color), 195, 206, 345, 356), 5u);
  EXPECT_GT(countIn(I, rgba(style.correspondence_color), 140, 160, 310, 340), 3u);
  EXPECT_GT(countIn(I, rgba(style.text_color), 0, 640, 0, 30), 20u);  // the text line
  EXPECT_GT(countIn(I, rgba(style.target_color), 45, 56, 45, 56), 5u);  // target without a current point
}

TEST(AnnotateView, EpipoleInsideIsACross) {
  vpImage<vpRGBa> I = greyView();
  ViewAnnotation a;
  a.current_epipole = ImageEpipole::atPixel(400.0, 240.0);
  AnnotationStyle style;
  annotateView(I, a, style);
  EXPECT_GT(countIn(I, rgba(style.epipole_color), 390, 411, 230, 251), 20u);
}

TEST(AnnotateView, EpipoleOutsideIsAnArrowAtTheBorderTowardIt) {
  AnnotationStyle style;
  const vpRGBa ec = rgba(style.epipole_color);
  {
    vpImage<vpRGBa> I = greyView();
    ViewAnnotation a;
    a.current_epipole = ImageEpipole::atPixel(5000.0, 240.0);  // far right
    annotateView(I, a, style);
    EXPECT_GT(countIn(I, ec, 600, 640, 220, 260), 20u);
    EXPECT_EQ(countIn(I, ec, 0, 400, 0, 480), 0u);
  }
  {
    vpImage<vpRGBa> I = greyView();
    ViewAnnotation a;
    a.current_epipole = ImageEpipole::fromHomogeneous(vpColVector({-3.0, 0.0, 0.0}));  // at infinity, to the left
    ASSERT_TRUE(a.current_epipole->isAtInfinity());
    annotateView(I, a, style);
    EXPECT_GT(countIn(I, ec, 0, 40, 220, 260), 20u);
    EXPECT_EQ(countIn(I, ec, 240, 640, 0, 480), 0u);
  }
  {
    vpImage<vpRGBa> I = greyView();
    ViewAnnotation a;
    a.current_epipole = ImageEpipole{-2000.0, -1000.0, -1.0};  // w < 0: the point (2000, 1000), right, below
    annotateView(I, a, style);
    // The ray from the centre (319.5, 239.5) toward (2000, 1000) leaves through the right border at v = 382.
    EXPECT_GT(countIn(I, ec, 600, 640, 360, 400), 10u);
    EXPECT_EQ(countIn(I, ec, 0, 640, 0, 300), 0u);
  }
}

TEST(ImageEpipole, FromTheXCoordinateOfEquation5) {
  const ImageEpipole e = ImageEpipole::fromXCoordinate(-120.0, 320.0, 240.0);
  EXPECT_FALSE(e.isAtInfinity());
  EXPECT_DOUBLE_EQ(e.u / e.w, 200.0);
  EXPECT_DOUBLE_EQ(e.v / e.w, 240.0);
  const ImageEpipole inf = ImageEpipole::fromXCoordinate(-INFINITY, 320.0, 240.0);
  EXPECT_TRUE(inf.isAtInfinity());
  EXPECT_LT(inf.u, 0.0);
  vpImage<vpRGBa> I = greyView();
  ViewAnnotation a;
  a.current_epipole = ImageEpipole::fromXCoordinate(NAN, 320.0, 240.0);
  annotateView(I, a);  // nothing drawn for it, no crash
  EXPECT_EQ(countIn(I, rgba(AnnotationStyle().epipole_color), 0, 640, 0, 480), 0u);
}

TEST(Map, DrawsTargetRobotPathAndScene) {
  const vision::Scene scene = mapScene();
  const std::vector<geometry::Pose2> path = {{-3.0, -8.0, -0.5}, {-2.0, -5.0, -0.3}, {-1.0, -2.0, -0.1}};
  const MapBounds bounds = mapBounds(scene, path);
  EXPECT_LE(bounds.x_min_m, -4.0 - 1.0 + 1e-12);
  EXPECT_GE(bounds.z_max_m, 10.0 + 1.0 - 1e-12);
  EXPECT_LE(bounds.z_min_m, -8.0 - 1.0 + 1e-12);
  MapStyle style;
  const vpImage<vpRGBa> I = drawMap(scene, path, path.back(), bounds, 300, 400, style);
  ASSERT_EQ(I.getWidth(), 300u);
  ASSERT_EQ(I.getHeight(), 400u);
  // Where the origin lands: uniform scale, centred.
  const double sx = bounds.x_max_m - bounds.x_min_m, sz = bounds.z_max_m - bounds.z_min_m;
  const double scale = std::min((300.0 - 16.0) / sx, (400.0 - 16.0) / sz);
  const double u0 = 149.5 + scale * (0.0 - 0.5 * (bounds.x_min_m + bounds.x_max_m));
  const double v0 = 199.5 - scale * (0.0 - 0.5 * (bounds.z_min_m + bounds.z_max_m));
  EXPECT_GT(countIn(I, rgba(style.target_color), unsigned(u0 - 6), unsigned(u0 + 7), unsigned(v0 - 6), unsigned(v0 + 7)), 5u);
  const double ur = u0 + scale * path.back().x, vr = v0 - scale * path.back().z;
  EXPECT_GT(countIn(I, rgba(style.robot_color), unsigned(ur - 6), unsigned(ur + 7), unsigned(vr - 6), unsigned(vr + 7)), 5u);
  EXPECT_GT(countIn(I, rgba(style.path_color), 0, 300, 0, 400), 50u);
  EXPECT_GT(countIn(I, vpRGBa(255, 0, 0), 0, 300, 0, 400), 3u);  // the landmark dot
  EXPECT_THROW(drawMap(scene, path, path.back(), MapBounds{1.0, 0.0, 0.0, 1.0}, 300, 400), std::invalid_argument);
  EXPECT_THROW(drawMap(scene, path, path.back(), bounds, 8, 400), std::invalid_argument);
}

TEST(Composite, IsTheViewBesideTheMap) {
  const vision::Scene scene = mapScene();
  const std::vector<geometry::Pose2> path = {{-3.0, -8.0, -0.5}, {-2.0, -5.0, -0.3}};
  ViewAnnotation a;
  a.current_points = {{320.0, 240.0}};
  a.target_points = {{330.0, 250.0}};
  a.current_epipole = ImageEpipole::atPixel(-100.0, 240.0);
  a.law = "bounded (15)";
  a.time_s = 42.0;
  const vpImage<vpRGBa> view = greyView();
  const vpImage<vpRGBa> frame = composeFrame(view, a, scene, path, path.back(), mapBounds(scene, path));
  EXPECT_EQ(frame.getWidth(), 640u + 480u);
  EXPECT_EQ(frame.getHeight(), 480u);
  EXPECT_GT(testing::countNot(frame, kGrey), 480u * 480u / 2);  // the map is not grey
  EXPECT_GT(countIn(frame, kGrey, 0, 640, 0, 480), 640u * 480u * 9 / 10);
  EXPECT_TRUE(testing::sameColor(view[240][320], kGrey));  // the view itself is not modified

  CompositeStyle narrow;
  narrow.map_width_px = 200;
  EXPECT_EQ(composeFrame(view, a, scene, path, path.back(), mapBounds(scene, path), narrow).getWidth(), 840u);
  EXPECT_THROW(composeFrame(vpImage<vpRGBa>(8, 8), a, scene, path, path.back(), mapBounds(scene, path)),
               std::invalid_argument);
}

TEST(FrameComposer, ReusedAcrossFramesMatchesTheFreeFunction) {
  const vision::Scene scene = mapScene();
  std::vector<geometry::Pose2> path = {{-3.0, -8.0, -0.5}};
  const MapBounds bounds = mapBounds(scene, path);
  ViewAnnotation a;
  a.current_points = {{100.0, 100.0}};
  a.target_points = {{120.0, 90.0}};
  a.current_epipole = ImageEpipole::atInfinity(1.0, 0.0);
  FrameComposer first;
  FrameComposer composer(std::move(first));
  for (int k = 0; k < 3; ++k) {
    path.push_back({path.back().x + 0.5, path.back().z + 1.0, path.back().phi + 0.1});
    a.time_s = k;
    const vpImage<vpRGBa>& frame = composer.compose(greyView(), a, scene, path, path.back(), bounds);
    EXPECT_TRUE(testing::identical(frame, composeFrame(greyView(), a, scene, path, path.back(), bounds)));
  }
  vpImage<vpRGBa> map;
  composer.drawMap(scene, path, path.back(), bounds, 200, 100, map);
  EXPECT_TRUE(testing::identical(map, drawMap(scene, path, path.back(), bounds, 200, 100)));
}

TEST(SideBySide, PadsTheShorterImage) {
  const vpImage<vpRGBa> left(10, 4, vpRGBa(1, 2, 3)), right(6, 5, vpRGBa(4, 5, 6));
  const vpImage<vpRGBa> out = sideBySide(left, right, vpRGBa(9, 9, 9));
  ASSERT_EQ(out.getWidth(), 9u);
  ASSERT_EQ(out.getHeight(), 10u);
  EXPECT_TRUE(testing::sameColor(out[9][0], vpRGBa(1, 2, 3)));
  EXPECT_TRUE(testing::sameColor(out[5][4], vpRGBa(4, 5, 6)));
  EXPECT_TRUE(testing::sameColor(out[6][4], vpRGBa(9, 9, 9)));
}

}  // namespace
}  // namespace render
}  // namespace episervo
