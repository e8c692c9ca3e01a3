/// \file scene_yaml.cpp
/// \brief Strict scene loader (scenes/*.yaml) and the estimation pre-check.

#include "episervo/io/scene_yaml.h"

#include <Eigen/Core>
#include <Eigen/SVD>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "episervo/common/units.h"

namespace episervo {
namespace io {

namespace {

namespace fs = std::filesystem;
using Vec3 = std::array<double, 3>;

std::string show(const Vec3& v) {
  return "[" + formatNumber(v[0]) + ", " + formatNumber(v[1]) + ", " + formatNumber(v[2]) + "]";
}

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// Reads the parts of a scene file, all relative to one file.
class SceneReader {
public:
  explicit SceneReader(std::string path) : path_(std::move(path)), directory_(fs::path(path_).parent_path()) {}

  vision::Scene read() {
    const YamlValue root = parseYamlFile(path_);
    const Location at{path_, "", root.line};
    vision::Scene scene;
    scene.name = fs::path(path_).stem().string();
    if (root.kind == YamlValue::Kind::Null) return scene;
    if (root.kind != YamlValue::Kind::Map) fail(at, "expected a map of scene keys, got " + describe(root));
    checkKeys(root, at, {"name", "background", "ground", "landmark_color", "landmarks", "quads", "boxes"});

    if (const YamlEntry* e = root.find("name")) scene.name = readString(e->value, child(at, *e));
    if (const YamlEntry* e = root.find("background")) scene.background = readColor(e->value, child(at, *e));
    if (const YamlEntry* e = root.find("ground")) scene.ground = readGround(e->value, child(at, *e));
    vision::Color landmark_color = vision::Landmark{}.color;
    if (const YamlEntry* e = root.find("landmark_color")) landmark_color = readColor(e->value, child(at, *e));
    if (const YamlEntry* e = root.find("landmarks")) {
      forEachItem(e->value, child(at, *e), [&](const YamlValue& item, const Location& where) {
        scene.landmarks.push_back(readLandmark(item, where, landmark_color));
      });
    }
    if (const YamlEntry* e = root.find("quads")) {
      forEachItem(e->value, child(at, *e),
                  [&](const YamlValue& item, const Location& where) { scene.quads.push_back(readQuad(item, where)); });
    }
    if (const YamlEntry* e = root.find("boxes")) {
      forEachItem(e->value, child(at, *e),
                  [&](const YamlValue& item, const Location& where) { scene.boxes.push_back(readBox(item, where)); });
    }
    return scene;
  }

private:
  static Location child(const Location& parent, const YamlEntry& entry) {
    return parent.child(entry.key, entry.key_line);
  }

  template <class Function>
  static void forEachItem(const YamlValue& list, const Location& at, Function function) {
    if (list.kind == YamlValue::Kind::Null) return;  // `quads:` with nothing: an empty list
    expectList(list, at);
    for (std::size_t i = 0; i < list.items.size(); ++i) function(list.items[i], at.item(i, list.items[i].line));
  }

  static Vec3 readVec3(const YamlValue& value, const Location& at, const std::string& shape = "[x, y, z]") {
    const std::vector<double> v = readNumbers(value, at, 3, shape);
    return {v[0], v[1], v[2]};
  }

  static vision::Color readColor(const YamlValue& value, const Location& at) {
    const Vec3 color = readVec3(value, at, "[r, g, b]");
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(color[i] >= 0.0 && color[i] <= 1.0)) {
        fail(at.item(i, value.items[i].line), "expected a colour component in [0, 1], got " + formatNumber(color[i]));
      }
    }
    return color;
  }

  static double readPositive(const YamlValue& value, const Location& at) {
    const double x = readNumber(value, at);
    if (!(x > 0.0)) fail(at, "expected a number > 0, got " + formatNumber(x));
    return x;
  }

  vision::Texture readTexture(const YamlValue& value, const Location& at, vision::Texture texture) const {
    expectMap(value, at);
    checkKeys(value, at, {"image", "pattern", "color_a", "color_b", "cell_m"});
    if (const YamlEntry* image = value.find("image")) {
      for (const auto& entry : value.entries) {
        if (entry.key != "image")
          fail(child(at, entry), "not allowed with `image` (a texture is an image or a pattern)");
      }
      const Location where = child(at, *image);
      fs::path file(readString(image->value, where));
      if (file.empty()) fail(where, "expected the path of an image file, got an empty string");
      if (file.is_relative()) file = directory_ / file;
      std::error_code ec;
      const fs::path absolute = fs::absolute(file, ec);
      file = (ec ? file : absolute).lexically_normal();
      if (!fs::is_regular_file(file, ec)) fail(where, "texture image not found: " + file.string());
      texture.kind = vision::Texture::Kind::Image;
      texture.image_path = file.string();
      return texture;
    }
    const YamlEntry* pattern = value.find("pattern");
    if (pattern == nullptr) fail(at, "expected `image: PATH` or `pattern: solid|checker|stripes`");
    const std::size_t kind = readChoice(pattern->value, child(at, *pattern), {"solid", "checker", "stripes"});
    texture.kind = kind == 0 ? vision::Texture::Kind::Solid
                             : (kind == 1 ? vision::Texture::Kind::Checker : vision::Texture::Kind::Stripes);
    texture.image_path.clear();
    if (const YamlEntry* e = value.find("color_a")) texture.color_a = readColor(e->value, child(at, *e));
    if (const YamlEntry* e = value.find("color_b")) texture.color_b = readColor(e->value, child(at, *e));
    if (const YamlEntry* e = value.find("cell_m")) texture.cell_m = readPositive(e->value, child(at, *e));
    return texture;
  }

  vision::Ground readGround(const YamlValue& value, const Location& at) const {
    expectMap(value, at);
    checkKeys(value, at, {"enabled", "height_m", "half_extent_m", "texture"});
    vision::Ground ground;
    if (const YamlEntry* e = value.find("enabled")) ground.enabled = readBool(e->value, child(at, *e));
    if (const YamlEntry* e = value.find("height_m")) ground.height = readNumber(e->value, child(at, *e));
    if (const YamlEntry* e = value.find("half_extent_m")) ground.half_extent = readPositive(e->value, child(at, *e));
    if (const YamlEntry* e = value.find("texture"))
      ground.texture = readTexture(e->value, child(at, *e), ground.texture);
    return ground;
  }

  static vision::Landmark readLandmark(const YamlValue& value, const Location& at, const vision::Color& color) {
    vision::Landmark landmark;
    landmark.color = color;
    if (value.kind == YamlValue::Kind::Sequence) {
      landmark.position = readVec3(value, at, "[x_m, y_m, z_m]");
      return landmark;
    }
    if (value.kind != YamlValue::Kind::Map) {
      fail(at, "expected [x_m, y_m, z_m] or {position_m: [x, y, z], color: [r, g, b]}, got " + describe(value));
    }
    checkKeys(value, at, {"position_m", "color"});
    requireKey(value, at, "position_m");
    const YamlEntry* position = value.find("position_m");
    landmark.position = readVec3(position->value, child(at, *position), "[x_m, y_m, z_m]");
    if (const YamlEntry* e = value.find("color")) landmark.color = readColor(e->value, child(at, *e));
    return landmark;
  }

  vision::Quad readQuad(const YamlValue& value, const Location& at) const {
    if (value.kind != YamlValue::Kind::Map)
      fail(at, "expected a map {corner_m, u_edge_m, v_edge_m, texture}, got " + describe(value));
    checkKeys(value, at, {"corner_m", "u_edge_m", "v_edge_m", "texture"});
    for (const char* name : {"corner_m", "u_edge_m", "v_edge_m"}) requireKey(value, at, name);
    vision::Quad quad;
    const YamlEntry* corner = value.find("corner_m");
    const YamlEntry* u = value.find("u_edge_m");
    const YamlEntry* v = value.find("v_edge_m");
    quad.corner = readVec3(corner->value, child(at, *corner));
    quad.u_edge = readVec3(u->value, child(at, *u));
    quad.v_edge = readVec3(v->value, child(at, *v));
    if (!(norm(quad.u_edge) > 0.0)) fail(child(at, *u), "expected a non-zero edge, got " + show(quad.u_edge));
    if (!(norm(quad.v_edge) > 0.0)) fail(child(at, *v), "expected a non-zero edge, got " + show(quad.v_edge));
    if (!(norm(cross(quad.u_edge, quad.v_edge)) > 1e-9 * norm(quad.u_edge) * norm(quad.v_edge))) {
      fail(child(at, *v),
           "expected an edge not parallel to u_edge_m " + show(quad.u_edge) + ", got " + show(quad.v_edge));
    }
    if (const YamlEntry* e = value.find("texture")) quad.texture = readTexture(e->value, child(at, *e), quad.texture);
    return quad;
  }

  vision::Box readBox(const YamlValue& value, const Location& at) const {
    if (value.kind != YamlValue::Kind::Map)
      fail(at, "expected a map {center_m, size_m, yaw_deg, texture}, got " + describe(value));
    checkKeys(value, at, {"center_m", "size_m", "yaw_deg", "texture"});
    for (const char* name : {"center_m", "size_m"}) requireKey(value, at, name);
    vision::Box box;
    const YamlEntry* center = value.find("center_m");
    const YamlEntry* size = value.find("size_m");
    box.center = readVec3(center->value, child(at, *center));
    const Location size_at = child(at, *size);
    box.size = readVec3(size->value, size_at, "[x_m, y_m, z_m]");
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(box.size[i] > 0.0)) {
        fail(size_at.item(i, size->value.items[i].line), "expected a size > 0, got " + formatNumber(box.size[i]));
      }
    }
    if (const YamlEntry* e = value.find("yaw_deg")) box.yaw = readNumber(e->value, child(at, *e)) * common::kDegToRad;
    if (const YamlEntry* e = value.find("texture")) box.texture = readTexture(e->value, child(at, *e), box.texture);
    return box;
  }

  std::string path_;
  fs::path directory_;
};

/// The dotted key and line, in \p scene_file, of the texture whose image is \p path
/// (`quads[3].texture.image`, `boxes[0].texture.image`, `ground.texture.image`).
void locateTexture(const vision::Scene& scene, const std::string& scene_file, const std::string& path,
                   std::string& key, int& line) {
  std::string list;
  std::size_t index = 0;
  for (std::size_t i = 0; i < scene.quads.size() && list.empty(); ++i) {
    if (scene.quads[i].texture.image_path == path) list = "quads", index = i;
  }
  for (std::size_t i = 0; i < scene.boxes.size() && list.empty(); ++i) {
    if (scene.boxes[i].texture.image_path == path) list = "boxes", index = i;
  }
  const bool ground = list.empty() && scene.ground.texture.image_path == path;
  if (list.empty() && !ground) return;
  key = ground ? std::string("ground.texture.image") : list + "[" + std::to_string(index) + "].texture.image";
  if (scene_file.empty()) return;
  try {  // the line of the `image` key, when the file still parses
    const YamlValue root = parseYamlFile(scene_file);
    const YamlValue* owner = nullptr;
    if (ground) {
      if (const YamlEntry* g = root.find("ground")) owner = &g->value;
    } else if (const YamlEntry* l = root.find(list)) {
      if (index < l->value.items.size()) owner = &l->value.items[index];
    }
    if (owner == nullptr) return;
    const YamlEntry* texture = owner->find("texture");
    if (texture == nullptr) return;
    const YamlEntry* image = texture->value.find("image");
    line = image != nullptr ? image->key_line : texture->key_line;
  } catch (const std::exception&) {
    // keep line 0
  }
}

}  // namespace

vision::Scene loadScene(const std::string& path) { return SceneReader(path).read(); }

vision::Scene loadScenarioScene(const sim::Scenario& scenario, const KeyOrigins& origins,
                                const std::string& scenario_path) {
  const bool estimated = scenario.epipoles.source == sim::EpipolesConfig::Source::Estimated;
  if (scenario.scene.empty()) {
    if (!scenario.estimatedEpipoles()) return vision::Scene{};
    const auto it = origins.find("epipoles.source");
    throw InputError(
        it != origins.end() ? it->second.file : scenario_path, it != origins.end() ? it->second.line : 0, "scene",
        std::string("epipoles.source: ") + (estimated ? "estimated" : "images") + " needs a scene file (key `scene`)");
  }
  vision::Scene scene = loadScene(scenario.scene);
  if (estimated) validateSceneForEstimation(scene, scenario.scene);
  return scene;
}

InputError textureError(const vision::Scene& scene, const std::string& scene_file, const std::string& image_path,
                        const std::string& message) {
  std::string key = "scene";
  int line = 0;
  locateTexture(scene, scene_file, image_path, key, line);
  return InputError(scene_file.empty() ? std::string("scene") : scene_file, line, key, message);
}

void validateSceneForEstimation(const vision::Scene& scene, const std::string& path) {
  const auto fail_here = [&](const std::string& message) {
    int line = 0;
    try {
      const YamlValue root = parseYamlFile(path);
      if (const YamlEntry* e = root.find("landmarks")) line = e->key_line;
    } catch (const InputError&) {
      // The line is a courtesy; the error below stands on its own.
    }
    throw InputError(path, line, "landmarks", message);
  };
  const std::size_t n = scene.landmarks.size();
  if (n < 8) {
    fail_here("expected at least 8 landmarks for estimated epipoles, got " + std::to_string(n));
  }
  Eigen::MatrixXd points(static_cast<Eigen::Index>(n), 3);
  for (std::size_t i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j)
      points(static_cast<Eigen::Index>(i), j) = scene.landmarks[i].position[static_cast<std::size_t>(j)];
  }
  const Eigen::MatrixXd centred = points.rowwise() - points.colwise().mean();
  // Eigen's JacobiSVD leaves the singular values uninitialised for a non-finite matrix.
  if (!centred.allFinite()) {
    fail_here("expected landmark coordinates small enough for their centroid and spread to be finite "
              "(they overflow)");
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
  const Eigen::VectorXd s = svd.singularValues();
  if (!(s(0) > 0.0) || s(2) < 1e-6 * s(0)) {
    fail_here("expected landmarks not all coplanar (epipole estimation from a planar scene is degenerate); " +
              std::to_string(n) + " landmarks lie in one plane");
  }
}

}  // namespace io
}  // namespace episervo
