/// \file fuzz_harness.cpp
/// \brief The checks behind the fuzz targets (see fuzz_harness.h).

#include "fuzz_harness.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/io/yaml_strict.h"

namespace episervo {
namespace fuzz {

namespace {

namespace fs = std::filesystem;

constexpr const char* kScene =
    "# eight landmarks, not coplanar\n"
    "landmarks:\n"
    "  - [-2, -1, 10]\n  - [-1, 1, 11]\n  - [0, -1, 12]\n  - [1, 1, 9]\n"
    "  - [2, -1, 13]\n  - [-2, 1, 8]\n  - [0, 1, 14]\n  - [2, 1, 10.5]\n"
    "quads:\n"
    "  - {corner_m: [-4, -2, 15], u_edge_m: [8, 0, 0], v_edge_m: [0, 2.5, 0], texture: {image: textures/poster.png}}\n";

constexpr const char* kBaseScenario =
    "name: base\n"
    "scene: scene.yaml\n"
    "robot:\n"
    "  initial_pose: [-3, -8, -30]\n"
    "sim:\n"
    "  duration_s: 10\n";

void writeFile(const fs::path& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    std::perror(path.c_str());
    std::abort();
  }
  if (!text.empty() && std::fwrite(text.data(), 1, text.size(), f) != text.size()) {
    std::perror(path.c_str());
    std::abort();
  }
  std::fclose(f);
}

fs::path g_work;

void removeWorkDirectory() {
  std::error_code ec;
  if (!g_work.empty()) fs::remove_all(g_work, ec);
}

fs::path createWorkDirectory() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/episervo-fuzz-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (::mkdtemp(buffer.data()) == nullptr) {
    std::perror("mkdtemp");
    std::abort();
  }
  const fs::path dir(buffer.data());
  fs::create_directories(dir / "textures");
  writeFile(dir / "textures" / "poster.png", "not really a PNG: the loader only checks that the file exists\n");
  writeFile(dir / "textures" / "bricks.png", "not really a PNG\n");
  writeFile(dir / "scene.yaml", kScene);
  writeFile(dir / "base.yaml", kBaseScenario);
  g_work = dir;
  std::atexit(removeWorkDirectory);
  return dir;
}

/// One-line, located message: `FILE:LINE: ...`, FILE one of \p files, LINE at most \p max_line.
std::string checkMessage(const io::InputError& e, const std::vector<std::string>& files, int max_line) {
  const std::string what = e.what();
  for (const char ch : what) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) return "the message is not one printable line: " + io::quoteString(what);
  }
  const bool override_origin =
      io::isOverrideOrigin(e.file()) && std::find(files.begin(), files.end(), "--set") != files.end();
  if (!override_origin && std::find(files.begin(), files.end(), e.file()) == files.end()) {
    return "the message names the file " + io::quoteString(e.file()) + ": " + what;
  }
  const std::string prefix = io::locationPrefix(e.file(), e.line());
  if (what.compare(0, prefix.size(), prefix) != 0) return "the message does not start with FILE:LINE: " + what;
  if (e.line() < 0 || e.line() > max_line) {
    return "the message names line " + std::to_string(e.line()) + " of a " + std::to_string(max_line) +
           "-line input: " + what;
  }
  if (e.message().empty()) return "empty message: " + what;
  return "";
}

int lineCount(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1; }

/// A scenario that loaded: validate() holds and the resolved YAML reproduces it.
std::string checkLoadedScenario(const sim::Scenario& scenario) {
  try {
    scenario.validate();
  } catch (const std::exception& e) {
    return std::string("a loaded scenario fails validate(): ") + e.what();
  }
  const std::string resolved = io::resolvedScenarioYaml(scenario);
  const fs::path path = fs::path(workDirectory()) / "resolved.yaml";
  writeFile(path, resolved);
  try {
    const sim::Scenario again = io::loadScenario(path.string());
    const std::string twice = io::resolvedScenarioYaml(again);
    if (twice != resolved) {
      return "the resolved YAML does not reproduce the scenario:\n--- first\n" + resolved + "--- reloaded\n" + twice;
    }
  } catch (const std::exception& e) {
    return std::string("the resolved YAML does not load: ") + e.what() + "\n--- resolved\n" + resolved;
  }
  return "";
}

bool finite3(const std::array<double, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

bool colour(const vision::Color& c) {
  return std::all_of(c.begin(), c.end(), [](double x) { return x >= 0.0 && x <= 1.0; });
}

std::string checkTexture(const vision::Texture& t, const std::string& what) {
  if (!colour(t.color_a) || !colour(t.color_b)) return what + ": a colour outside [0, 1]";
  if (!(t.cell_m > 0.0) || !std::isfinite(t.cell_m)) return what + ": cell_m not > 0";
  if (t.kind == vision::Texture::Kind::Image) {
    std::error_code ec;
    if (!fs::path(t.image_path).is_absolute()) return what + ": image path not absolute: " + t.image_path;
    if (!fs::is_regular_file(t.image_path, ec)) return what + ": image file missing: " + t.image_path;
  }
  return "";
}

/// A scene that loaded holds what scene_yaml.h promises.
std::string checkLoadedScene(const vision::Scene& scene) {
  if (!colour(scene.background)) return "background outside [0, 1]";
  for (const auto& l : scene.landmarks) {
    if (!finite3(l.position)) return "a landmark with a non-finite coordinate";
    if (!colour(l.color)) return "a landmark colour outside [0, 1]";
  }
  for (const auto& q : scene.quads) {
    if (!finite3(q.corner) || !finite3(q.u_edge) || !finite3(q.v_edge)) return "a quad with a non-finite vector";
    const auto& u = q.u_edge;
    const auto& v = q.v_edge;
    const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2], cz = u[0] * v[1] - u[1] * v[0];
    if (!(cx * cx + cy * cy + cz * cz > 0.0)) return "a quad with zero or parallel edges";
    const std::string t = checkTexture(q.texture, "quad texture");
    if (!t.empty()) return t;
  }
  for (const auto& b : scene.boxes) {
    if (!finite3(b.center) || !std::isfinite(b.yaw)) return "a box with a non-finite centre or yaw";
    if (!finite3(b.size) || !(b.size[0] > 0.0 && b.size[1] > 0.0 && b.size[2] > 0.0)) return "a box size not > 0";
    const std::string t = checkTexture(b.texture, "box texture");
    if (!t.empty()) return t;
  }
  if (!std::isfinite(scene.ground.height) || !(scene.ground.half_extent > 0.0) ||
      !std::isfinite(scene.ground.half_extent)) {
    return "a ground with a non-finite height or an extent not > 0";
  }
  return checkTexture(scene.ground.texture, "ground texture");
}

}  // namespace

const std::string& workDirectory() {
  static const std::string dir = createWorkDirectory().string();
  return dir;
}

Result checkScenario(const std::string& text) {
  Result result;
  const std::string path = (fs::path(workDirectory()) / "scenario.yaml").string();
  writeFile(path, text);
  try {
    const sim::Scenario scenario = io::loadScenario(path);
    result.loaded = true;
    result.violation = checkLoadedScenario(scenario);
  } catch (const io::InputError& e) {
    result.message = e.what();
    result.violation = checkMessage(e, {path}, lineCount(text) + 1);
  } catch (const std::exception& e) {
    result.violation = std::string("not an InputError: ") + e.what();
  } catch (...) {
    result.violation = "a non-standard exception";
  }
  return result;
}

Result checkScene(const std::string& text) {
  Result result;
  const std::string path = (fs::path(workDirectory()) / "scene_input.yaml").string();
  writeFile(path, text);
  try {
    const vision::Scene scene = io::loadScene(path);
    result.loaded = true;
    result.violation = checkLoadedScene(scene);
    if (!result.violation.empty()) return result;
    try {
      io::validateSceneForEstimation(scene, path);
    } catch (const io::InputError& e) {
      result.loaded = false;  // a scene, but not one for estimated epipoles
      result.message = e.what();
      result.violation = checkMessage(e, {path}, lineCount(text) + 1);
      if (result.violation.empty() && e.key() != "landmarks") {
        result.violation = "validateSceneForEstimation() names the key " + e.key();
      }
    }
  } catch (const io::InputError& e) {
    result.message = e.what();
    result.violation = checkMessage(e, {path}, lineCount(text) + 1);
  } catch (const std::exception& e) {
    result.violation = std::string("not an InputError: ") + e.what();
  } catch (...) {
    result.violation = "a non-standard exception";
  }
  return result;
}

Result checkOverrides(const std::string& text) {
  Result result;
  std::vector<std::string> overrides;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\0', start), text.size());
    overrides.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  const std::string path = (fs::path(workDirectory()) / "base.yaml").string();
  try {
    const sim::Scenario scenario = io::loadScenario(path, overrides);
    result.loaded = true;
    result.violation = checkLoadedScenario(scenario);
  } catch (const io::InputError& e) {
    result.message = e.what();
    // Errors in an override are reported at the override (`--set KEY=VALUE`),
    // line 0; validate() errors of keys the base file set are reported at the
    // base file.
    result.violation = checkMessage(e, {"--set", path}, io::isOverrideOrigin(e.file()) ? 0 : lineCount(kBaseScenario));
  } catch (const std::exception& e) {
    result.violation = std::string("not an InputError: ") + e.what();
  } catch (...) {
    result.violation = "a non-standard exception";
  }
  return result;
}

}  // namespace fuzz
}  // namespace episervo
