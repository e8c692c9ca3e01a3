#pragma once
/// \file scene_yaml.h
/// \brief Strict loading of scene files (vision::Scene as YAML, scenes/*.yaml).
///
/// Format (every key optional unless marked; world frame = target camera frame,
/// x right, y down, z forward, metres; colours RGB in [0, 1]; paths relative to
/// the scene file):
/// \code{.yaml}
/// name: default                          # defaults to the file's stem
/// background: [0.8, 0.85, 0.9]
/// ground: {enabled: true, height_m: 0.5, half_extent_m: 40,
///          texture: {pattern: checker, color_a: [0.55, 0.55, 0.55], color_b: [0.35, 0.35, 0.35], cell_m: 1.0}}
/// landmark_color: [1, 0.1, 0.1]          # colour of landmarks that give none
/// landmarks:
///   - [1.0, -0.5, 6.0]
///   - {position_m: [2.0, 0.0, 8.0], color: [0, 1, 0]}      # position_m required
/// quads:                                 # corner_m, u_edge_m, v_edge_m required
///   - {corner_m: [-4, -2, 12], u_edge_m: [8, 0, 0], v_edge_m: [0, 2.5, 0], texture: {image: textures/poster.png}}
/// boxes:                                 # center_m, size_m required
///   - {center_m: [2, 0, 6], size_m: [1, 1, 1], yaw_deg: 20, texture: {pattern: stripes, cell_m: 0.25}}
/// \endcode
/// A texture is either `{image: PATH}` (the file must exist) or
/// `{pattern: solid|checker|stripes, color_a, color_b, cell_m}`.

#include <string>

#include "episervo/io/scenario_yaml.h"
#include "episervo/io/yaml_strict.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace io {

/// Loads the scene file \p path. Image texture paths are resolved against the
/// scene file's directory and stored absolute.
/// \throws InputError (file, line, key such as `quads[0].texture.image`) for a
///         missing file, invalid YAML, an unknown, duplicate or mistyped key,
///         NaN or infinity, a missing texture image, a colour outside [0, 1], a
///         non-positive box size, cell size or ground extent, or a quad whose
///         edges are zero or parallel.
vision::Scene loadScene(const std::string& path);

/// Checks that \p scene can support epipole estimation: at least 8 landmarks,
/// not all coplanar (smallest singular value of the centred points below 1e-6
/// of the largest). \p path names the scene file in the error (the line of its
/// `landmarks` key is looked up when the file can be read).
/// \throws InputError with key `landmarks`.
void validateSceneForEstimation(const vision::Scene& scene, const std::string& path);

/// The InputError for a texture image of \p scene that cannot be read (\p message): at the file
/// \p scene_file ("scene" when empty) and the line of its `image` key, with the key
/// `quads[3].texture.image`, `boxes[0].texture.image` or `ground.texture.image` (`scene` when
/// no texture of the scene has that image).
InputError textureError(const vision::Scene& scene, const std::string& scene_file, const std::string& image_path,
                        const std::string& message);

/// The scene \p scenario names (`scene` key; an empty Scene when there is none), loaded and,
/// with estimated epipoles, validated for estimation (validateSceneForEstimation).
/// \throws InputError as loadScene() does, and, with estimated epipoles and no `scene`, at the
///         file and line where `epipoles.source` was set (\p origins; \p scenario_path if unknown).
vision::Scene loadScenarioScene(const sim::Scenario& scenario, const KeyOrigins& origins,
                                const std::string& scenario_path);

}  // namespace io
}  // namespace episervo
