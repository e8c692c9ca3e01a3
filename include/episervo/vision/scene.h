#pragma once
/// \file scene.h
/// \brief The 3-D world seen by the cameras: landmarks and textured surfaces.
///
/// A plain description, shared by the feature projection (vision) and the renderer.
/// All coordinates are in the world frame = the target camera's frame (x right,
/// y down, z forward, metres). The robot's camera moves in the plane y = 0, so a
/// floor 0.5 m below the camera is the plane y = +0.5.
/// Files are read by episervo::io::loadScene() (scenes/*.yaml); the core never reads them.

#include <array>
#include <string>
#include <vector>

namespace episervo {
namespace vision {

/// An RGB colour, components in [0, 1].
using Color = std::array<double, 3>;

/// How a surface is coloured. Either an image file (the path is resolved by the
/// loader, absolute) or a procedural pattern.
struct Texture {
  enum class Kind { Solid, Checker, Stripes, Image };
  Kind kind = Kind::Solid;
  Color color_a{0.7, 0.7, 0.7};  ///< solid colour, or the first colour of a pattern
  Color color_b{0.2, 0.2, 0.2};  ///< second colour of a pattern
  double cell_m = 0.5;           ///< pattern period (checker cell, stripe width) [m]
  std::string image_path;        ///< Kind::Image: absolute path of a PNG/JPEG file
};

/// A 3-D feature point, the source of the image correspondences.
struct Landmark {
  std::array<double, 3> position{0.0, 0.0, 0.0};  ///< world coordinates [m]
  Color color{1.0, 0.1, 0.1};                       ///< marker colour in renderings
};

/// A rectangle: corner + u_edge + v_edge are its four vertices. Texture coordinates
/// run from (0,0) at `corner` to (1,1) at corner + u_edge + v_edge.
struct Quad {
  std::array<double, 3> corner{0.0, 0.0, 0.0};   ///< [m]
  std::array<double, 3> u_edge{1.0, 0.0, 0.0};   ///< [m]
  std::array<double, 3> v_edge{0.0, 1.0, 0.0};   ///< [m]
  Texture texture;
};

/// An axis-aligned box (about the vertical y axis rotated by yaw).
struct Box {
  std::array<double, 3> center{0.0, 0.0, 0.0};  ///< [m]
  std::array<double, 3> size{1.0, 1.0, 1.0};    ///< edge lengths along x, y, z [m], > 0
  double yaw = 0.0;                             ///< rotation about y [rad]
  Texture texture;
};

/// The floor, a horizontal plane y = height below the camera plane.
struct Ground {
  bool enabled = true;
  double height = 0.5;       ///< y of the floor [m]; > 0 means below the camera
  double half_extent = 40.0; ///< the floor is a square of this half-size centred on the origin [m]
  Texture texture{Texture::Kind::Checker, {0.55, 0.55, 0.55}, {0.35, 0.35, 0.35}, 1.0, {}};
};

struct Scene {
  std::string name;                  ///< free text, for logs and titles
  std::vector<Landmark> landmarks;   ///< feature points
  std::vector<Quad> quads;           ///< textured rectangles (walls, posters)
  std::vector<Box> boxes;            ///< textured boxes
  Ground ground;
  Color background{0.8, 0.85, 0.9};  ///< sky colour in renderings
};

}  // namespace vision
}  // namespace episervo
