#pragma once
/// \file scene_geometry.h
/// \brief Internal: the vertices of the scene's boxes and quads, shared by the renderer and
/// the map so that both draw the same geometry.

#include <array>
#include <cmath>

#include "episervo/vision/scene.h"

namespace episervo {
namespace render {
namespace detail {

using Vec3 = std::array<double, 3>;

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// A planar rectangle: vertices corner, corner + u, corner + u + v, corner + v. Seen from
/// outside (from the side `normal` points to), u runs to the right and v down, so an image
/// (row 0 at the corner) appears upright and not mirrored. normal = v x u / |v x u|.
struct Face {
  Vec3 corner;
  Vec3 u;
  Vec3 v;
  Vec3 normal;
};

/// Box yaw: the standard right-handed rotation about the world y axis,
/// Ry(yaw) = [[c, 0, s], [0, 1, 0], [-s, 0, c]], applied to the box's local coordinates.
inline Vec3 rotateY(const Vec3& p, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]};
}

inline Vec3 faceNormal(const Vec3& u, const Vec3& v) {
  const Vec3 n = cross(v, u);
  const double l = norm(n);
  return l > 0.0 ? scale(n, 1.0 / l) : Vec3{0.0, -1.0, 0.0};
}

/// The six faces of a box, outward normals: -z, +z, -x, +x, -y (top), +y (bottom).
inline std::array<Face, 6> boxFaces(const vision::Box& box) {
  const double hx = 0.5 * box.size[0], hy = 0.5 * box.size[1], hz = 0.5 * box.size[2];
  // Local faces: {corner, u, v}. Side faces: v = +y (down), u = the viewer's right.
  const std::array<std::array<Vec3, 3>, 6> local = {{
      {{{-hx, -hy, -hz}, {2 * hx, 0, 0}, {0, 2 * hy, 0}}},   // -z face
      {{{hx, -hy, hz}, {-2 * hx, 0, 0}, {0, 2 * hy, 0}}},    // +z face
      {{{-hx, -hy, hz}, {0, 0, -2 * hz}, {0, 2 * hy, 0}}},   // -x face
      {{{hx, -hy, -hz}, {0, 0, 2 * hz}, {0, 2 * hy, 0}}},    // +x face
      {{{-hx, -hy, hz}, {2 * hx, 0, 0}, {0, 0, -2 * hz}}},   // -y face (top)
      {{{-hx, hy, -hz}, {2 * hx, 0, 0}, {0, 0, 2 * hz}}},    // +y face (bottom)
  }};
  std::array<Face, 6> faces;
  for (std::size_t i = 0; i < 6; ++i) {
    Face& f = faces[i];
    f.corner = add(box.center, rotateY(local[i][0], box.yaw));
    f.u = rotateY(local[i][1], box.yaw);
    f.v = rotateY(local[i][2], box.yaw);
    f.normal = faceNormal(f.u, f.v);
  }
  return faces;
}

/// The footprint of a box on the x-z plane: its 4 vertical edges, in order.
inline std::array<Vec3, 4> boxFootprint(const vision::Box& box) {
  const double hx = 0.5 * box.size[0], hz = 0.5 * box.size[2];
  const std::array<Vec3, 4> local = {{{-hx, 0, -hz}, {hx, 0, -hz}, {hx, 0, hz}, {-hx, 0, hz}}};
  std::array<Vec3, 4> out;
  for (std::size_t i = 0; i < 4; ++i) out[i] = add(box.center, rotateY(local[i], box.yaw));
  return out;
}

inline Face quadFace(const vision::Quad& quad) {
  return Face{quad.corner, quad.u_edge, quad.v_edge, faceNormal(quad.u_edge, quad.v_edge)};
}

}  // namespace detail
}  // namespace render
}  // namespace episervo
