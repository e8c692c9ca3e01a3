// OsmesaRenderer: projection exactness, determinism, sizes, textures, occlusion, validation.
#include "episervo/render/osmesa_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpTranslationVector.h>
#include <visp3/io/vpImageIo.h>

#include "episervo/geometry/pose.h"
#include "episervo/render/texture.h"
#include "render_fixtures.h"

namespace episervo {
namespace render {
namespace {

using testing::Blob;
using testing::findColor;
using testing::identical;
using testing::sameColor;
using testing::vispProject;

const std::string kTextureDir = std::string(EPISERVO_SOURCE_DIR) + "/scenes/textures";

vision::Scene emptyScene() {
  vision::Scene s;
  s.ground.enabled = false;
  s.background = {0.0, 0.0, 0.0};
  return s;
}

vpHomogeneousMatrix generalPose(double tx, double ty, double tz, double rx, double ry, double rz) {
  return vpHomogeneousMatrix(vpTranslationVector(tx, ty, tz), vpRotationMatrix(vpRxyzVector(rx, ry, rz)));
}

// --- The projection matrices alone (no GL) -----------------------------------------------

TEST(GlMatrices, MapTheVispPinholeOntoTheViewport) {
  const vpCameraParameters cam(812.5, 797.25, 301.3, 255.7);
  const unsigned int W = 640, H = 480;
  const auto P = glProjectionMatrix(cam, W, H, 0.05, 200.0);
  const vpHomogeneousMatrix cMw = generalPose(0.3, -0.1, 0.7, 0.05, -0.4, 0.02);
  const auto M = glModelViewMatrix(cMw);
  for (const std::array<double, 3>& wP : {std::array<double, 3>{0.0, 0.0, 5.0}, {1.7, -0.9, 6.1}, {-2.4, 1.1, 9.3}}) {
    double eye[4] = {0, 0, 0, 0}, clip[4] = {0, 0, 0, 0};
    const double p[4] = {wP[0], wP[1], wP[2], 1.0};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) eye[r] += M[c * 4 + r] * p[c];
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) clip[r] += P[c * 4 + r] * eye[c];
    const double xw = (clip[0] / clip[3] + 1.0) * 0.5 * W, yw = (clip[1] / clip[3] + 1.0) * 0.5 * H;
    double u = 0.0, v = 0.0;
    ASSERT_TRUE(vispProject(cam, cMw, wP, u, v));
    EXPECT_NEAR(xw, u + 0.5, 1e-9);
    EXPECT_NEAR(yw, H - v - 0.5, 1e-9);
    const double z_ndc = clip[2] / clip[3];
    EXPECT_GT(z_ndc, -1.0);
    EXPECT_LT(z_ndc, 1.0);
  }
}

// --- Rendering ---------------------------------------------------------------------------

class OsmesaRendererTest : public ::testing::Test {
 protected:
  const vpCameraParameters cam_{800.0, 800.0, 320.0, 240.0};   // for 640 x 480
  const vpCameraParameters cam320_{400.0, 400.0, 160.0, 120.0};  // for 320 x 240
  const vpCameraParameters cam64_{80.0, 80.0, 32.0, 24.0};       // for 64 x 48
};

TEST_F(OsmesaRendererTest, UsesMesaSoftwareRenderer) {
  OsmesaRenderer renderer(emptyScene(), cam_, 64, 48);
  EXPECT_NE(renderer.glRenderer().find("llvmpipe"), std::string::npos) << renderer.glRenderer();
  EXPECT_NE(renderer.glVersion().find("Mesa"), std::string::npos) << renderer.glVersion();
}

TEST_F(OsmesaRendererTest, LandmarkMarkerCentroidIsVispProjection) {
  // Landmarks far apart, each with its own colour, no ground: each marker is found by colour.
  vision::Scene scene = emptyScene();
  const std::vector<std::array<double, 3>> points = {
      {0.0, 0.0, 5.0}, {1.37, -0.61, 6.2}, {-2.11, 0.43, 8.7}, {0.373, 0.219, 3.3}, {-0.95, -1.02, 4.45}, {3.1, 0.9, 9.9}};
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double c = (k + 1) / double(points.size() + 1);
    scene.landmarks.push_back({points[k], {1.0, c, 1.0 - c}});
  }
  // An off-centre, anisotropic camera as well as the centred one.
  for (const vpCameraParameters& cam : {cam_, vpCameraParameters(780.0, 805.5, 301.37, 255.81)}) {
    OsmesaRenderer renderer(scene, cam, 640, 480);
    const std::vector<vpHomogeneousMatrix> poses = {
        geometry::worldPoseInCamera({0.0, 0.0, 0.0}), geometry::worldPoseInCamera({0.31, -1.17, 0.12}),
        geometry::worldPoseInCamera({-0.77, -0.43, -0.21}), generalPose(0.11, -0.23, 0.37, 0.08, -0.13, 0.05),
        generalPose(-0.2, 0.15, -0.6, -0.05, 0.21, -0.11)};
    vpImage<vpRGBa> image;
    int checked = 0;
    for (const vpHomogeneousMatrix& cMw : poses) {
      renderer.render(cMw, image);
      for (const vision::Landmark& lm : scene.landmarks) {
        double u = 0.0, v = 0.0;
        if (!vispProject(cam, cMw, lm.position, u, v)) continue;
        if (u < 5.0 || u > 634.0 || v < 5.0 || v > 474.0) continue;  // marker not fully inside
        const Blob blob = findColor(image, toRGBa(lm.color));
        ASSERT_EQ(blob.count, 25u) << "5 x 5 px marker expected at u=" << u << " v=" << v;
        EXPECT_LE(std::abs(blob.u - u), 0.5) << "u=" << u;
        EXPECT_LE(std::abs(blob.v - v), 0.5) << "v=" << v;
        // Exactly the projection rounded to the pixel grid (away from ties).
        if (std::abs(std::abs(u - std::floor(u)) - 0.5) > 1e-6) {
          EXPECT_EQ(blob.u, std::round(u)) << "u=" << u;
        }
        if (std::abs(std::abs(v - std::floor(v)) - 0.5) > 1e-6) {
          EXPECT_EQ(blob.v, std::round(v)) << "v=" << v;
        }
        ++checked;
      }
    }
    EXPECT_GE(checked, 20);
  }
}

TEST_F(OsmesaRendererTest, IsDeterministic) {
  OsmesaRenderer renderer(testing::demoScene(kTextureDir), cam320_, 320, 240);
  const geometry::Pose2 pose{-0.8, -3.0, -0.15};
  const vpImage<vpRGBa> a = renderer.render(pose);
  renderer.render(geometry::Pose2{1.0, -5.0, 0.4});
  const vpImage<vpRGBa> b = renderer.render(pose);
  EXPECT_TRUE(identical(a, b));
  OsmesaRenderer other(testing::demoScene(kTextureDir), cam320_, 320, 240);
  EXPECT_TRUE(identical(a, other.render(pose)));
  EXPECT_GT(testing::countNot(a, toRGBa(vision::Scene().background)), 320u * 240u / 2);
}

TEST_F(OsmesaRendererTest, ImageSizeFollowsTheRequest) {
  vision::Scene scene = emptyScene();
  scene.landmarks.push_back({{0.0, 0.0, 5.0}, {1.0, 1.0, 1.0}});
  for (const auto& size : {std::array<unsigned int, 2>{320, 240}, {640, 480}, {97, 61}}) {
    const vpCameraParameters cam(size[0] * 1.25, size[0] * 1.25, 0.5 * size[0], 0.5 * size[1]);
    OsmesaRenderer renderer(scene, cam, size[0], size[1]);
    EXPECT_EQ(renderer.width(), size[0]);
    EXPECT_EQ(renderer.height(), size[1]);
    const vpImage<vpRGBa> image = renderer.render(geometry::Pose2{});
    ASSERT_EQ(image.getWidth(), size[0]);
    ASSERT_EQ(image.getHeight(), size[1]);
    const Blob blob = findColor(image, vpRGBa(255, 255, 255));
    EXPECT_EQ(blob.count, 25u);
    EXPECT_LE(std::abs(blob.u - 0.5 * size[0]), 0.5);
    EXPECT_LE(std::abs(blob.v - 0.5 * size[1]), 0.5);
  }
}

TEST_F(OsmesaRendererTest, EmptySceneRendersTheBackgroundOnly) {
  vision::Scene scene = emptyScene();
  scene.background = {0.25, 0.5, 0.75};
  OsmesaRenderer renderer(scene, cam_, 160, 120);
  const vpImage<vpRGBa> image = renderer.render(geometry::Pose2{0.3, -2.0, 0.2});
  const vpRGBa bg = toRGBa(scene.background);
  EXPECT_EQ(testing::countNot(image, bg), 0u);
  for (unsigned int k = 0; k < image.getSize(); ++k) ASSERT_EQ(image.bitmap[k].A, 255);
}

TEST_F(OsmesaRendererTest, MissingTextureFileThrowsNamingIt) {
  vision::Scene scene = emptyScene();
  vision::Quad q;
  q.texture.kind = vision::Texture::Kind::Image;
  q.texture.image_path = "/nonexistent/episervo/wall_missing.png";
  scene.quads.push_back(q);
  try {
    OsmesaRenderer renderer(scene, cam_, 64, 48);
    FAIL() << "no exception";
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/episervo/wall_missing.png"), std::string::npos) << e.what();
    EXPECT_EQ(e.path(), "/nonexistent/episervo/wall_missing.png");
  }
  // An unreadable file (not an image) on a box.
  const std::string bad = ::testing::TempDir() + "episervo_not_an_image.png";
  std::ofstream(bad) << "not a png";
  vision::Scene box_scene = emptyScene();
  vision::Box box;
  box.texture.kind = vision::Texture::Kind::Image;
  box.texture.image_path = bad;
  box_scene.boxes.push_back(box);
  try {
    OsmesaRenderer renderer(box_scene, cam_, 64, 48);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  std::remove(bad.c_str());
}

TEST_F(OsmesaRendererTest, BoxAppearsWhereItsCornersProject) {
  vision::Scene scene;  // with the default checker ground
  vision::Box box;
  box.center = {0.8, -0.1, 6.0};
  box.size = {1.0, 1.2, 0.8};
  box.yaw = 0.4;
  box.texture.kind = vision::Texture::Kind::Solid;
  box.texture.color_a = {0.1, 0.2, 0.9};
  scene.boxes.push_back(box);
  OsmesaRendererOptions options;
  options.shading = false;
  OsmesaRenderer renderer(scene, cam_, 640, 480, options);
  const vpHomogeneousMatrix cMw = geometry::worldPoseInCamera({0.0, 0.0, 0.0});  // the target pose
  const vpImage<vpRGBa> image = renderer.render(geometry::Pose2{});
  const vpRGBa box_color = toRGBa(box.texture.color_a);

  double u = 0.0, v = 0.0;
  ASSERT_TRUE(vispProject(cam_, cMw, box.center, u, v));
  EXPECT_TRUE(sameColor(image[unsigned(std::lround(v))][unsigned(std::lround(u))], box_color));
  // The box's pixels lie within the bounding rectangle of its projected corners, and fill
  // most of the projected hull's bounding box.
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  for (int k = 0; k < 8; ++k) {
    const double lx = ((k & 1) ? 0.5 : -0.5) * box.size[0], ly = ((k & 2) ? 0.5 : -0.5) * box.size[1],
                 lz = ((k & 4) ? 0.5 : -0.5) * box.size[2];
    const std::array<double, 3> corner = {box.center[0] + c * lx + s * lz, box.center[1] + ly,
                                          box.center[2] - s * lx + c * lz};
    ASSERT_TRUE(vispProject(cam_, cMw, corner, u, v));
    umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  }
  std::size_t inside = 0, outside = 0;
  for (unsigned int i = 0; i < image.getHeight(); ++i) {
    for (unsigned int j = 0; j < image.getWidth(); ++j) {
      if (!sameColor(image[i][j], box_color)) continue;
      const bool in = j >= umin - 1.0 && j <= umax + 1.0 && i >= vmin - 1.0 && i <= vmax + 1.0;
      (in ? inside : outside) += 1;
    }
  }
  EXPECT_EQ(outside, 0u);
  EXPECT_GT(double(inside), 0.6 * (umax - umin) * (vmax - vmin));
  // Just outside the rectangle: floor or sky, not the box.
  EXPECT_FALSE(sameColor(image[unsigned(0.5 * (vmin + vmax))][unsigned(umax + 4.0)], box_color));
  EXPECT_FALSE(sameColor(image[unsigned(vmin - 4.0)][unsigned(0.5 * (umin + umax))], box_color));
}

TEST_F(OsmesaRendererTest, ShadingDarkensFacesDifferentlyAndKeepsTheHue) {
  vision::Scene scene = emptyScene();
  vision::Box box;
  box.center = {0.0, 0.6, 5.0};  // its top (y = 0.1) is below the camera: the top face shows
  box.yaw = 0.6;
  box.texture.color_a = {0.9, 0.1, 0.1};
  scene.boxes.push_back(box);
  OsmesaRenderer renderer(scene, cam_, 640, 480, OsmesaRendererOptions());
  const vpImage<vpRGBa> image = renderer.render(geometry::Pose2{});
  std::vector<vpRGBa> shades;
  for (unsigned int k = 0; k < image.getSize(); ++k) {
    const vpRGBa& p = image.bitmap[k];
    if (sameColor(p, vpRGBa(0, 0, 0))) continue;
    EXPECT_LE(p.R, 230);  // 0.9 * 255 at most
    EXPECT_GT(p.R, 100);
    EXPECT_LT(p.G, p.R / 4);
    EXPECT_LT(p.B, p.R / 4);
    bool known = false;
    for (const vpRGBa& q : shades) known = known || sameColor(p, q);
    if (!known) shades.push_back(p);
  }
  EXPECT_GE(shades.size(), 2u);  // the visible faces are shaded differently
}

/// A 2 x 2 px PNG: red top-left, green top-right, blue bottom-left, white bottom-right.
std::string writeQuadrantImage() {
  vpImage<vpRGBa> I(2, 2);
  I[0][0] = vpRGBa(255, 0, 0);
  I[0][1] = vpRGBa(0, 255, 0);
  I[1][0] = vpRGBa(0, 0, 255);
  I[1][1] = vpRGBa(255, 255, 255);
  const std::string path = ::testing::TempDir() + "episervo_quadrants.png";
  vpImageIo::write(I, path);
  return path;
}

void expectQuadrants(const vpImage<vpRGBa>& image, double u0, double v0, double half_px) {
  auto at = [&](double du, double dv) { return image[unsigned(v0 + dv * half_px)][unsigned(u0 + du * half_px)]; };
  auto dominant = [](const vpRGBa& p) {
    if (p.R > 200 && p.G > 200 && p.B > 200) return 'w';
    if (p.R > 200 && p.G < 60 && p.B < 60) return 'r';
    if (p.G > 200 && p.R < 60 && p.B < 60) return 'g';
    if (p.B > 200 && p.R < 60 && p.G < 60) return 'b';
    return '?';
  };
  EXPECT_EQ(dominant(at(-0.5, -0.5)), 'r');
  EXPECT_EQ(dominant(at(0.5, -0.5)), 'g');
  EXPECT_EQ(dominant(at(-0.5, 0.5)), 'b');
  EXPECT_EQ(dominant(at(0.5, 0.5)), 'w');
}

TEST_F(OsmesaRendererTest, ImageTexturesAreUprightOnQuadsAndBoxFaces) {
  const std::string path = writeQuadrantImage();
  OsmesaRendererOptions options;
  options.shading = false;
  options.mipmaps = false;
  // A fronto-parallel quad, corner top-left, u to the right, v down: 2 m wide at 5 m = 320 px.
  vision::Scene scene = emptyScene();
  vision::Quad q;
  q.corner = {-1.0, -1.0, 5.0};
  q.u_edge = {2.0, 0.0, 0.0};
  q.v_edge = {0.0, 2.0, 0.0};
  q.texture = vision::Texture{vision::Texture::Kind::Image, {}, {}, 1.0, path};
  scene.quads.push_back(q);
  OsmesaRenderer quad_renderer(scene, cam_, 640, 480, options);
  expectQuadrants(quad_renderer.render(geometry::Pose2{}), 320.0, 240.0, 160.0);
  // The -z face of a box, seen from the target pose; and its +x face, seen looking along -x.
  vision::Scene box_scene = emptyScene();
  vision::Box box;
  box.center = {0.0, 0.0, 6.0};
  box.size = {2.0, 2.0, 2.0};
  box.texture = q.texture;
  box_scene.boxes.push_back(box);
  OsmesaRenderer box_renderer(box_scene, cam_, 640, 480, options);
  expectQuadrants(box_renderer.render(geometry::Pose2{}), 320.0, 240.0, 160.0);
  // Camera at (6, 0, 6) heading phi = +90 deg: optical axis (-sin phi, 0, cos phi) = -x.
  expectQuadrants(box_renderer.render(geometry::Pose2{6.0, 6.0, M_PI / 2}), 320.0, 240.0, 160.0);
  std::remove(path.c_str());
}

TEST_F(OsmesaRendererTest, SceneTextureFilesRender) {
  OsmesaRenderer renderer(testing::demoScene(kTextureDir), cam320_, 320, 240);
  const vpImage<vpRGBa> image = renderer.render(geometry::Pose2{0.0, -2.0, 0.0});
  // The brick wall fills the upper middle of the view: reddish pixels.
  const vpRGBa p = image[60][120];
  EXPECT_GT(p.R, p.B + 30) << int(p.R) << " " << int(p.G) << " " << int(p.B);
}

TEST_F(OsmesaRendererTest, LandmarksAreOccludedByBoxesButNotByTheirWall) {
  vision::Scene scene = emptyScene();
  vision::Quad wall;
  wall.corner = {-3.0, -2.0, 10.0};
  wall.u_edge = {6.0, 0.0, 0.0};
  wall.v_edge = {0.0, 4.0, 0.0};
  wall.texture.color_a = {0.5, 0.5, 0.5};
  scene.quads.push_back(wall);
  scene.landmarks.push_back({{0.5, 0.0, 10.0}, {1.0, 0.0, 0.0}});   // on the wall: visible
  scene.landmarks.push_back({{-2.0, 0.0, 10.0}, {0.0, 1.0, 0.0}});  // behind the box (u = 160): hidden
  vision::Box box;
  box.center = {-1.0, 0.0, 5.0};
  box.size = {0.5, 0.5, 0.5};
  scene.boxes.push_back(box);
  OsmesaRenderer renderer(scene, cam_, 640, 480);
  const vpImage<vpRGBa> image = renderer.render(geometry::Pose2{});
  EXPECT_EQ(findColor(image, vpRGBa(255, 0, 0)).count, 25u);
  EXPECT_EQ(findColor(image, vpRGBa(0, 255, 0)).count, 0u);
  vision::Scene no_box = scene;
  no_box.boxes.clear();
  OsmesaRenderer unoccluded(no_box, cam_, 640, 480);
  EXPECT_EQ(findColor(unoccluded.render(geometry::Pose2{}), vpRGBa(0, 255, 0)).count, 25u);
  OsmesaRendererOptions no_markers;
  no_markers.draw_landmarks = false;
  OsmesaRenderer plain(scene, cam_, 640, 480, no_markers);
  EXPECT_EQ(findColor(plain.render(geometry::Pose2{}), vpRGBa(255, 0, 0)).count, 0u);
}

TEST_F(OsmesaRendererTest, TwoRenderersKeepTheirOwnContexts) {
  vision::Scene a = emptyScene(), b = emptyScene();
  a.background = {1.0, 0.0, 0.0};
  b.background = {0.0, 0.0, 1.0};
  a.landmarks.push_back({{0.0, 0.0, 4.0}, {0.0, 1.0, 0.0}});
  OsmesaRenderer ra(a, cam64_, 64, 48);
  const vpImage<vpRGBa> first = ra.render(geometry::Pose2{});
  EXPECT_EQ(findColor(first, vpRGBa(0, 255, 0)).count, 25u);
  {
    OsmesaRenderer rb(b, cam64_, 80, 60);
    const vpImage<vpRGBa> ib = rb.render(geometry::Pose2{});
    EXPECT_EQ(testing::countNot(ib, vpRGBa(0, 0, 255)), 0u);
    EXPECT_TRUE(identical(first, ra.render(geometry::Pose2{})));
  }  // rb destroyed while current
  EXPECT_TRUE(identical(first, ra.render(geometry::Pose2{})));
}

TEST_F(OsmesaRendererTest, RejectsBadInput) {
  const vision::Scene scene = emptyScene();
  OsmesaRendererOptions bad;
  bad.near_m = 0.0;
  EXPECT_THROW(OsmesaRenderer(scene, cam_, 64, 48, bad), std::invalid_argument);
  bad = OsmesaRendererOptions();
  bad.far_m = bad.near_m;
  EXPECT_THROW(OsmesaRenderer(scene, cam_, 64, 48, bad), std::invalid_argument);
  bad = OsmesaRendererOptions();
  bad.marker_size_px = 0.0;
  EXPECT_THROW(OsmesaRenderer(scene, cam_, 64, 48, bad), std::invalid_argument);
  EXPECT_THROW(OsmesaRenderer(scene, vpCameraParameters(-800, 800, 32, 24), 64, 48), std::invalid_argument);
  EXPECT_THROW(OsmesaRenderer(scene, cam_, 0, 48), std::invalid_argument);
  EXPECT_THROW(OsmesaRenderer(scene, cam_, 5000, 48), std::invalid_argument);
  vision::Scene flat = emptyScene();
  flat.boxes.push_back(vision::Box{});
  flat.boxes.back().size = {1.0, 0.0, 1.0};
  EXPECT_THROW(OsmesaRenderer(flat, cam_, 64, 48), std::invalid_argument);

  OsmesaRenderer renderer(scene, cam_, 64, 48);
  vpImage<vpRGBa> wrong(10, 10);
  EXPECT_THROW(renderer.render(geometry::Pose2{}, wrong), std::invalid_argument);
  EXPECT_THROW(renderer.render(geometry::Pose2{0.0, NAN, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace render
}  // namespace episervo
