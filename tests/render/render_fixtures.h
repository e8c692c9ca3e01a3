#pragma once
// Shared helpers of the render tests.

#include <cstddef>
#include <string>
#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPoint.h>
#include <visp3/core/vpRGBa.h>

#include "episervo/vision/scene.h"

namespace episervo {
namespace render {
namespace testing {

inline bool sameColor(const vpRGBa& a, const vpRGBa& b) { return a.R == b.R && a.G == b.G && a.B == b.B; }

/// ViSP's own projection of a world point: vpPoint::project + vpMeterPixelConversion.
/// Returns false when the point is behind the camera.
inline bool vispProject(const vpCameraParameters& cam, const vpHomogeneousMatrix& cMw,
                        const std::array<double, 3>& wP, double& u, double& v) {
  vpPoint point(wP[0], wP[1], wP[2]);
  point.changeFrame(cMw);
  if (point.get_Z() <= 0.0) return false;
  point.project();
  vpMeterPixelConversion::convertPoint(cam, point.get_x(), point.get_y(), u, v);
  return true;
}

/// Centroid (u = mean column, v = mean row) and count of the pixels of colour \p c.
struct Blob {
  double u = 0.0;
  double v = 0.0;
  std::size_t count = 0;
};

inline Blob findColor(const vpImage<vpRGBa>& I, const vpRGBa& c) {
  Blob b;
  double su = 0.0, sv = 0.0;
  for (unsigned int i = 0; i < I.getHeight(); ++i) {
    for (unsigned int j = 0; j < I.getWidth(); ++j) {
      if (sameColor(I[i][j], c)) {
        su += j;
        sv += i;
        ++b.count;
      }
    }
  }
  if (b.count > 0) {
    b.u = su / b.count;
    b.v = sv / b.count;
  }
  return b;
}

inline std::size_t countNot(const vpImage<vpRGBa>& I, const vpRGBa& c) {
  std::size_t n = 0;
  for (unsigned int k = 0; k < I.getSize(); ++k) n += sameColor(I.bitmap[k], c) ? 0 : 1;
  return n;
}

inline bool identical(const vpImage<vpRGBa>& a, const vpImage<vpRGBa>& b) {
  if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight()) return false;
  for (unsigned int k = 0; k < a.getSize(); ++k) {
    if (!(a.bitmap[k] == b.bitmap[k])) return false;
  }
  return true;
}

/// A scene like the default one: floor, walls (one textured with a file), boxes, 40 landmarks.
inline vision::Scene demoScene(const std::string& texture_dir) {
  using vision::Texture;
  vision::Scene s;
  s.name = "demo";
  vision::Quad back;
  back.corner = {-6.0, -2.5, 12.0};
  back.u_edge = {12.0, 0.0, 0.0};
  back.v_edge = {0.0, 3.0, 0.0};
  back.texture = Texture{Texture::Kind::Image, {}, {}, 1.0, texture_dir + "/bricks.png"};
  s.quads.push_back(back);
  vision::Quad left;
  left.corner = {-6.0, -2.5, -4.0};
  left.u_edge = {0.0, 0.0, 16.0};
  left.v_edge = {0.0, 3.0, 0.0};
  left.texture = Texture{Texture::Kind::Stripes, {0.9, 0.9, 0.85}, {0.6, 0.65, 0.7}, 0.5, {}};
  s.quads.push_back(left);
  vision::Quad poster;
  poster.corner = {2.0, -2.0, 11.95};
  poster.u_edge = {2.0, 0.0, 0.0};
  poster.v_edge = {0.0, 2.0, 0.0};
  poster.texture = Texture{Texture::Kind::Image, {}, {}, 1.0, texture_dir + "/poster.png"};
  s.quads.push_back(poster);
  s.boxes.push_back({{-2.0, 0.0, 6.0}, {1.0, 1.0, 1.0}, 0.3, Texture{Texture::Kind::Solid, {0.8, 0.3, 0.2}, {}, 0.5, {}}});
  s.boxes.push_back({{2.5, -0.25, 8.0}, {1.5, 1.5, 0.8}, -0.4,
                     Texture{Texture::Kind::Checker, {0.2, 0.4, 0.8}, {0.9, 0.9, 0.9}, 0.25, {}}});
  s.boxes.push_back({{0.5, 0.1, 3.5}, {0.6, 0.8, 0.6}, 0.0, Texture{Texture::Kind::Image, {}, {}, 1.0, texture_dir + "/concrete.png"}});
  for (int k = 0; k < 40; ++k) {
    const double x = -5.0 + 10.0 * ((k * 37) % 40) / 39.0;
    const double y = -2.2 + 2.5 * ((k * 13) % 40) / 39.0;
    s.landmarks.push_back({{x, y, 11.9}, {1.0, 0.1, 0.1}});
  }
  return s;
}

}  // namespace testing
}  // namespace render
}  // namespace episervo
