// Bad input at the command line (README "Running a scenario": exit status; "Limits and failure behaviour"): every case
// runs the real `episervo run` and expects
//   - exit status 2,
//   - nothing on stdout and exactly one line on stderr, `episervo: FILE:LINE: KEY: MESSAGE`
//     naming the file (scenario, scene, the override `--set KEY=VALUE` or
//     `--out`), the 1-based line (`FILE: ` alone when there is none) and the
//     dotted key (left out with the `KEY: ` when there is none), MESSAGE saying
//     what was expected,
//   - no output directory (and no `.tmp-*` sibling left behind).
// The cases: every fixture of tests/data/bad/ (scenario files; scene files through a scenario
// that points at them), the `--set` cases of tests/data/bad_set.txt, and a few special ones
// (missing files, output directories that cannot be written).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "episervo/io/yaml_strict.h"
#include "read_file.h"

namespace {

namespace fs = std::filesystem;

const std::string kSource = EPISERVO_SOURCE_DIR;
const std::string kBad = kSource + "/tests/data/bad/";
const std::string kGood = kSource + "/tests/data/good/";

struct RunResult {
  int status = -1;  ///< exit status; -1: killed by a signal or by the watchdog
  std::string out;
  std::string err;
};

using episervo::test::readFile;

/// Runs the episervo binary with \p args (no shell), stdout and stderr into files of \p dir.
/// A watchdog kills it after 120 s (a loader that hangs must fail the test, not the CI).
RunResult runEpiservo(const std::vector<std::string>& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt";
  const fs::path err = dir / "stderr.txt";
  std::vector<std::string> argv_text{EPISERVO_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) ::_exit(127);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  RunResult run;
  if (pid < 0) return run;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ADD_FAILURE() << "episervo did not finish within 120 s";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (WIFSIGNALED(status)) run.err = "(killed by signal " + std::to_string(WTERMSIG(status)) + ") ";
  run.out = readFile(out);
  run.err += readFile(err);
  return run;
}

/// One bad input. In args, file, out and scenario_text, `{tmp}` stands for the test's directory.
struct Case {
  std::string name;
  std::vector<std::string> args;  ///< after `run` (the scenario, --set ...); --out is added
  std::string file;               ///< FILE of the message
  int line = 0;                   ///< LINE of the message
  std::string key;                ///< KEY of the message, empty: none
  std::string expect;             ///< a fragment of MESSAGE: what was expected
  std::string scenario_text;      ///< if set: written to {tmp}/scenario.yaml, which
                                  ///< goes first in args
  std::string out = "{tmp}/out";  ///< the --out argument
  bool plain_file = false;        ///< create {tmp}/plainfile (a regular file) first
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.name; }

std::string substitute(std::string text, const std::string& tmp) {
  for (auto at = text.find("{tmp}"); at != std::string::npos; at = text.find("{tmp}", at + tmp.size())) {
    text.replace(at, 5, tmp);
  }
  return text;
}

std::string stem(const std::string& file) { return file.substr(0, file.rfind('.')); }

// ---------------------------------------------------------------------------
// The table.

struct FileCase {
  const char* fixture;  ///< in tests/data/bad/
  int line;
  const char* key;
  const char* expect;
  const char* reported_file = nullptr;  ///< the file the message names, if not the fixture (relative to
                                        ///< tests/data/)
};

// Scenario files: given to `episervo run` as they are.
// clang-format off
const FileCase kScenarioFiles[] = {
  // unknown keys, with "did you mean" for near misses
  {"unknown_key.yaml",                  4, "robot.max_v",             "unknown key; did you mean `robot.max_v_mps`?"},
  {"unknown_key_typo.yaml",             4, "controller.kcc_sm",       "unknown key; did you mean `controller.kc_sm`?"},
  {"unknown_key_case.yaml",             3, "controller.th_rad",       "unknown key; did you mean `controller.Th_rad`?"},
  {"unknown_key_flat.yaml",             2, "sim.dt",                  "unknown key; did you mean `sim.dt_s`?"},
  {"unknown_key_prefix.yaml",           3, "camera.focal",            "unknown key; did you mean `camera.focal_mm`?"},
  {"unknown_key_wrong_section.yaml",    4, "camera.max_w_radps",      "unknown key; did you mean `robot.max_w_radps`?"},
  {"unknown_section.yaml",              2, "controler",               "unknown key; did you mean `controller`?"},
  {"unknown_top_key.yaml",              4, "frobnicate",              "unknown key; expected one of: name, scene, robot, camera, epipoles, controller, sim, output, faults"},
  {"unknown_key_merge.yaml",            3, "controller.<<",           "unknown key; expected one of: type, focal_mm, d_m, T_s"},
  {"unknown_key_newline.yaml",          3, "controller.kc\\nkt",      "unknown key"},
  // wrong types
  {"wrong_type_string.yaml",            3, "controller.kc",           "expected a number, got \"fast\""},
  {"wrong_type_quoted_number.yaml",     3, "camera.noise_px",         "expected a number, got the string \"1\""},
  {"wrong_type_tagged_number.yaml",     2, "controller.kc",           "expected a number, got the string \"1\""},
  {"wrong_type_hex.yaml",               3, "controller.kc",           "expected a number, got \"0x10\""},
  {"wrong_type_bool_for_number.yaml",   3, "camera.noise_px",         "expected a number"},
  {"wrong_type_map_for_number.yaml",    3, "sim.dt_s",                "expected a number, got a map"},
  {"wrong_type_null.yaml",              3, "controller.kc",           "expected a number, got nothing"},
  {"wrong_type_scalar_for_list.yaml",   3, "camera.image_size_px",    "expected a list of 2 integers [width, height], got 640"},
  {"wrong_type_float_for_int.yaml",     3, "epipoles.min_points",     "expected an integer, got 8.5"},
  {"wrong_type_image_size_float.yaml",  3, "camera.image_size_px[1]", "expected an integer, got 480.5"},
  {"wrong_type_negative_seed.yaml",     3, "sim.seed",                "expected a non-negative integer, got -1"},
  {"wrong_type_bool.yaml",              3, "output.video",            "expected true or false, got \"yes\""},
  {"wrong_type_section.yaml",           2, "robot",                   "expected a map of `robot.*` keys, got 3"},
  {"wrong_type_list_item.yaml",         3, "robot.initial_pose[1]",   "expected a number, got \"minus eight\""},
  {"wrong_type_map_key.yaml",           2, "",                        "expected a plain scalar as a map key"},
  {"list_wrong_length.yaml",            3, "robot.initial_pose",      "expected a list of 3 numbers [x_m, z_m, phi_deg], got a list of 2 items"},
  {"bad_enum.yaml",                     3, "epipoles.source",         "expected one of analytic|estimated|images, got \"estimate\"; did you mean `estimated`?"},
  {"bad_enum_estimator.yaml",           3, "epipoles.estimator",      "expected one of fm_8point|fm_ransac|usac_magsac|usac_accurate|essential|planar|planar_ransac, got \"ransac\"; did you mean `fm_ransac`?"},
  {"bad_enum_handover.yaml",            3, "epipoles.handover",       "expected one of off|resection, got \"resect\"; did you mean `resection`?"},
  {"seed_overflow.yaml",                3, "sim.seed",                "expected a non-negative integer, got 18446744073709551616 (out of range)"},
  {"image_size_overflow.yaml",          3, "camera.image_size_px[1]", "expected an integer, got 4294967296 (out of range)"},
  {"number_out_of_range.yaml",          3, "controller.d_m",          "expected a finite number, got 1e999 (out of range)"},
  // duplicate keys
  {"duplicate_key.yaml",                5, "controller.kc",           "duplicate key (first given on line 3)"},
  {"duplicate_section.yaml",            6, "camera",                  "duplicate key (first given on line 2)"},
  {"duplicate_flat_nested.yaml",        4, "controller.kc",           "duplicate key (first given on line 3)"},
  // NaN and infinity
  {"nan.yaml",                          4, "controller.kt",           "expected a finite number, got .nan (NaN is not allowed)"},
  {"nan_in_pose.yaml",                  3, "robot.initial_pose[0]",   "expected a finite number, got .NaN (NaN is not allowed)"},
  {"inf.yaml",                          3, "robot.max_v_mps",         "expected a finite number, got .inf (infinity is not allowed)"},
  {"inf_negative.yaml",                 2, "controller.kc",           "expected a finite number, got -.Inf (infinity is not allowed)"},
  {"inf_in_list.yaml",                  5, "robot.initial_pose[1]",   "expected a finite number, got -.inf (infinity is not allowed)"},
  // YAML syntax and structure
  {"syntax_error.yaml",                 4, "",                        "invalid YAML: end of sequence flow not found"},
  {"syntax_lone_comma.yaml",            2, "",                        "invalid YAML: unexpected `,`"},
  {"tab_indent.yaml",                   3, "",                        "invalid YAML"},
  {"two_documents.yaml",                4, "",                        "expected one YAML document, got 2"},
  {"not_a_map.yaml",                    2, "",                        "expected a map of scenario keys, got a list of 2 items"},
  {"alias_recursive.yaml",              3, "robot.initial_pose[2]",   "an alias refers to a node that contains it (`robot.initial_pose`)"},
  {"alias_billion_laughs.yaml",         2, "e[7][8][8][8][9]",        "expected at most 100000 values in the document"},
  // zero or negative where positive is needed
  {"T_zero.yaml",                       3, "controller.T_s",          "expected a number > 0, got 0"},
  {"controller_d_zero.yaml",            3, "controller.d_m",          "expected a number > 0, got 0"},
  {"controller_focal_zero.yaml",        3, "controller.focal_mm",     "expected a number > 0, got 0"},
  {"negative_gain.yaml",                4, "controller.kc_sm",        "expected a number > 0, got -10"},
  {"negative_bounded_gain.yaml",        2, "controller.M",            "expected a number > 0, got -0.5"},
  {"depth_M_zero.yaml",                 2, "controller.depth_M_mps",  "expected a number > 0, got 0"},
  {"depth_boundary_layer_negative.yaml", 3, "controller.depth_boundary_layer_m", "expected a number > 0, got -0.2"},
  {"depth_min_bearing_too_large.yaml",  4, "controller.depth_min_bearing_rad", "expected a number in (0, pi/2), got 1.6"},
  {"dt_zero.yaml",                      4, "sim.dt_s",                "expected a number > 0, got 0"},
  {"dt_negative.yaml",                  3, "sim.dt_s",                "expected a number > 0, got -0.01"},
  {"duration_zero.yaml",                3, "sim.duration_s",          "expected a number > 0, got 0"},
  {"dt_above_duration.yaml",            4, "sim.dt_s",                "expected at most sim.duration_s = 2 s, got 5"},
  {"default_dt_above_duration.yaml",    0, "sim.dt_s",                "got 0.01 (the default value; set `sim.dt_s` in the file or with --set)"},
  {"max_w_zero.yaml",                   3, "robot.max_w_radps",       "expected a number > 0, got 0"},
  {"focal_negative.yaml",               3, "camera.focal_mm",         "expected a number > 0, got -6"},
  {"rate_zero.yaml",                    3, "camera.rate_hz",          "expected a number > 0, got 0"},
  {"noise_negative.yaml",               3, "camera.noise_px",         "expected a number >= 0, got -1"},
  {"ransac_threshold_zero.yaml",        3, "epipoles.ransac_threshold_px", "expected a number > 0, got 0"},
  {"converged_x_negative.yaml",         3, "sim.converged_x_m",       "expected a number > 0, got -0.01"},
  {"images_every_n_zero.yaml",          4, "output.images_every_n",   "expected an integer >= 1, got 0"},
  {"min_points_low.yaml",               3, "epipoles.min_points",     "expected an integer >= 8"},
  {"outlier_ratio_one.yaml",            3, "camera.outlier_ratio",    "expected a number in [0, 1), got 1"},
  {"faults_drop_probability_one.yaml",  3, "faults.drop_probability", "expected a number in [0, 1), got 1"},
  {"faults_jitter_half_period.yaml",    3, "faults.period_jitter_s",  "expected less than half the camera period"},
  {"faults_feature_loss_analytic.yaml", 4, "faults.feature_loss_duration_s", "feature loss needs `epipoles.source: estimated`"},
  {"faults_freeze_negative.yaml",       3, "faults.freeze_start_s",   "expected a number >= 0, got -1"},
  {"faults_outlier_burst_ratio_one.yaml", 5, "faults.outlier_burst_ratio", "expected a number in [0, 1), got 1"},
  {"confidence_one.yaml",               3, "epipoles.confidence",     "expected a number in (0, 1), got 1"},
  {"refit_threshold_negative.yaml",     3, "epipoles.refit_threshold_px", "expected a number >= 0, got -1"},
  {"max_sampson_rms_negative.yaml",     3, "epipoles.max_sampson_rms_px", "expected a number > 0, got -1"},
  {"handover_distance_zero.yaml",       3, "epipoles.handover_distance", "expected a number in (0, 1], got 0"},
  {"resection_threshold_zero.yaml",     3, "epipoles.resection_threshold_px", "expected a number > 0, got 0"},
  {"resection_growth_views_too_many.yaml", 3, "epipoles.resection_growth_views", "expected an integer in [0, 16], got 17"},
  {"resection_refine_keyframes_too_many.yaml", 3, "epipoles.resection_refine_keyframes", "expected an integer in [0, 16], got 17"},
  {"filter_tau_negative.yaml",          3, "epipoles.filter_tau_s",   "expected a number >= 0, got -0.3"},
  // image size and pixel size
  {"image_size_zero.yaml",              3, "camera.image_size_px",    "expected [width, height] both > 0, got [640, 0]"},
  {"image_width_negative.yaml",         3, "camera.image_size_px",    "expected [width, height] both > 0, got [-640, 480]"},
  {"pixel_zero.yaml",                   4, "camera.pixel_mm",         "expected a number > 0, got 0"},
  // angles out of range, T_h >= pi/2
  {"Th_zero.yaml",                      3, "controller.Th_rad",       "expected a number in (0, pi/2), got 0"},
  {"Th_negative.yaml",                  3, "controller.Th_rad",       "expected a number in (0, pi/2), got -0.03"},
  {"Th_too_large.yaml",                 3, "controller.Th_rad",       "expected a number in (0, pi/2), got 2"},
  {"Th_half_pi.yaml",                   3, "controller.Th_rad",       "expected a number in (0, pi/2)"},
  {"pose_phi_90.yaml",                  3, "robot.initial_pose",      "expected |phi| < 90 deg (the target would be out of view), got phi = 90 deg"},
  {"pose_phi_out_of_range.yaml",        3, "robot.initial_pose",      "expected |phi| < 90 deg (the target would be out of view), got phi = -120 deg"},
  // initial pose at or in front of the target
  {"pose_at_target.yaml",               4, "robot.initial_pose",      "the robot must start behind the target camera (z < 0), got z = 0 m"},
  {"pose_z_zero.yaml",                  3, "robot.initial_pose",      "the robot must start behind the target camera (z < 0), got z = 0 m"},
  {"pose_in_front.yaml",                3, "robot.initial_pose",      "the robot must start behind the target camera (z < 0), got z = 5 m"},
  // the scene: missing, not a file, needed for estimation, too poor for estimation
  {"missing_scene.yaml",                2, "scene",                   "scene file not found: "},
  {"scenario_scene_directory.yaml",     2, "scene",                   "scene file not found: "},
  {"estimated_without_scene.yaml",      3, "scene",                   "epipoles.source: estimated needs a scene file"},
  {"estimated_few_landmarks.yaml",      1, "landmarks",               "expected at least 8 landmarks for estimated epipoles, got 1", "good/scene_minimal.yaml"},
  {"estimated_coplanar.yaml",           2, "landmarks",               "expected landmarks not all coplanar", "good/scene_planar.yaml"},
  {"estimated_landmarks_overflow.yaml", 2, "landmarks",               "expected landmark coordinates small enough for their centroid and spread to be finite", "bad/scene_landmarks_overflow.yaml"},
  // a scenario whose scene is bad: the message names the scene file
  {"scenario_scene_bad_color.yaml",     4, "landmarks[1].color[0]",   "expected a colour component in [0, 1], got 1.5", "bad/scene_bad_color.yaml"},
  {"scenario_scene_missing_texture.yaml", 8, "quads[1].texture.image", "texture image not found: ", "bad/scene_missing_texture.yaml"},
  {"scenario_scene_syntax_error.yaml",  4, "",                        "invalid YAML", "bad/scene_syntax_error.yaml"},
};

// Scene files: run through a scenario `{tmp}/scenario.yaml` holding `scene: <the fixture>`.
const FileCase kSceneFiles[] = {
  {"scene_unknown_key.yaml",            2, "landmark",                "unknown key; did you mean `landmarks`?"},
  {"scene_unknown_nested_key.yaml",     6, "quads[0].texture.imag",   "unknown key; did you mean `quads[0].texture.image`?"},
  {"scene_unknown_box_key.yaml",        3, "boxes[0].yaw_rad",        "unknown key; did you mean `boxes[0].yaw_deg`?"},
  {"scene_duplicate_key.yaml",          4, "background",              "duplicate key (first given on line 2)"},
  {"scene_syntax_error.yaml",           4, "",                        "invalid YAML"},
  {"scene_not_a_map.yaml",              2, "",                        "expected a map of scene keys, got a list of 1 item"},
  {"scene_nan.yaml",                    4, "landmarks[1][0]",         "expected a finite number, got .nan (NaN is not allowed)"},
  {"scene_inf_color.yaml",              2, "landmark_color[1]",       "expected a finite number, got .inf (infinity is not allowed)"},
  {"scene_bad_color.yaml",              4, "landmarks[1].color[0]",   "expected a colour component in [0, 1], got 1.5"},
  {"scene_bad_background.yaml",         2, "background[1]",           "expected a colour component in [0, 1], got -0.1"},
  {"scene_bad_pattern.yaml",            3, "ground.texture.pattern",  "expected one of solid|checker|stripes, got \"checkers\"; did you mean `checker`?"},
  {"scene_cell_zero.yaml",              3, "ground.texture.cell_m",   "expected a number > 0, got 0"},
  {"scene_ground_extent_zero.yaml",     2, "ground.half_extent_m",    "expected a number > 0, got 0"},
  {"scene_negative_box.yaml",           4, "boxes[0].size_m[1]",      "expected a size > 0, got -1"},
  {"scene_box_zero_size.yaml",          3, "boxes[0].size_m[0]",      "expected a size > 0, got 0"},
  {"scene_zero_edge.yaml",              3, "quads[0].u_edge_m",       "expected a non-zero edge, got [0, 0, 0]"},
  {"scene_parallel_edges.yaml",         3, "quads[0].v_edge_m",       "expected an edge not parallel to u_edge_m [1, 0, 0], got [2, 0, 0]"},
  {"scene_missing_required.yaml",       3, "quads[0]",                "missing required key `v_edge_m`"},
  {"scene_landmark_missing_position.yaml", 3, "landmarks[0]",         "missing required key `position_m`"},
  {"scene_landmark_wrong_length.yaml",  3, "landmarks[0]",            "expected a list of 3 numbers [x_m, y_m, z_m], got a list of 2 items"},
  {"scene_landmarks_not_list.yaml",     2, "landmarks",               "expected a list, got 3"},
  {"scene_quad_not_map.yaml",           3, "quads[0]",                "expected a map {corner_m, u_edge_m, v_edge_m, texture}, got 3"},
  {"scene_missing_texture.yaml",        8, "quads[1].texture.image",  "texture image not found: " },
  {"scene_texture_empty_image.yaml",    3, "quads[0].texture.image",  "expected the path of an image file, got an empty string"},
  {"scene_texture_no_kind.yaml",        3, "ground.texture",          "expected `image: PATH` or `pattern: solid|checker|stripes`"},
  {"scene_image_and_pattern.yaml",      5, "boxes[0].texture.cell_m", "not allowed with `image`"},
};
// clang-format on

/// tests/data/bad_set.txt: `--set` argument, key (`-`: none), fragment, TAB-separated.
std::vector<Case> setCases() {
  std::vector<Case> cases;
  std::ifstream in(kSource + "/tests/data/bad_set.txt");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    ++number;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, '\t');) fields.push_back(field);
    Case c;
    c.name = "set_" + std::to_string(number);
    if (fields.size() != 3) {
      c.expect = "tests/data/bad_set.txt: a line with " + std::to_string(fields.size()) + " fields: " + line;
      cases.push_back(c);
      continue;
    }
    c.args = {kGood + "scenario_minimal.yaml", "--set", fields[0]};
    c.file = "--set " + fields[0];
    c.line = 0;
    c.key = fields[1] == "-" ? "" : fields[1];
    c.expect = fields[2];
    cases.push_back(c);
  }
  return cases;
}

std::vector<Case> allCases() {
  std::vector<Case> cases;
  for (const FileCase& f : kScenarioFiles) {
    Case c;
    c.name = stem(f.fixture);
    c.args = {kBad + f.fixture};
    c.file = f.reported_file ? kSource + "/tests/data/" + f.reported_file : kBad + f.fixture;
    c.line = f.line;
    c.key = f.key;
    c.expect = f.expect;
    cases.push_back(c);
  }
  for (const FileCase& f : kSceneFiles) {
    Case c;
    c.name = stem(f.fixture);
    c.scenario_text = std::string("# a scenario pointing at a bad scene\nscene: ") + kBad + f.fixture + "\n";
    c.file = kBad + f.fixture;
    c.line = f.line;
    c.key = f.key;
    c.expect = f.expect;
    cases.push_back(c);
  }
  for (Case& c : setCases()) cases.push_back(c);

  const auto special = [&](std::string name, std::vector<std::string> args, std::string file, int line,
                           std::string key, std::string expect) {
    Case c;
    c.name = std::move(name);
    c.args = std::move(args);
    c.file = std::move(file);
    c.line = line;
    c.key = std::move(key);
    c.expect = std::move(expect);
    cases.push_back(c);
    return &cases.back();
  };
  const std::string minimal = kGood + "scenario_minimal.yaml";
  // missing or unreadable scenario file
  special("scenario_missing", {"{tmp}/no_such_scenario.yaml"}, "{tmp}/no_such_scenario.yaml", 0, "", "no such file");
  special("scenario_is_directory", {kSource + "/tests/data/good"}, kSource + "/tests/data/good", 0, "",
          "expected a file, got a directory");
  // estimated epipoles chosen with --set: the scene is checked
  special("set_estimated_coplanar_scene",
          {minimal, "--set", "epipoles.source=estimated", "--set", "scene=" + kGood + "scene_planar.yaml"},
          kGood + "scene_planar.yaml", 2, "landmarks", "expected landmarks not all coplanar");
  special("set_estimated_few_landmarks",
          {minimal, "--set", "scene=" + kGood + "scene_minimal.yaml", "--set", "epipoles.source=estimated"},
          kGood + "scene_minimal.yaml", 1, "landmarks", "expected at least 8 landmarks");
  special("set_scene_bad", {minimal, "--set", "scene=" + kBad + "scene_nan.yaml"}, kBad + "scene_nan.yaml", 4,
          "landmarks[1][0]", "NaN is not allowed");
  // a --set value holding a newline: still one line on stderr
  special("set_value_with_newline", {minimal, "--set", "sim.dt_s=0.01\nsim.x=3"}, "--set sim.dt_s=0.01\nsim.x=3", 0,
          "sim.dt_s", "expected a number, got \"0.01 sim.x=3\"");
  // an override that makes a default value invalid: the default is blamed, in the scenario file
  special("set_makes_default_invalid", {minimal, "--set", "sim.duration_s=0.001"}, minimal, 0, "sim.dt_s",
          "expected at most sim.duration_s = 0.001 s, got 0.01 (the default value");
  // a later --set cannot repair an earlier bad one: the first error is reported
  special("set_first_error_wins", {minimal, "--set", "sim.dt_s=-1", "--set", "controller.kk=1"},
          "--set controller.kk=1", 0, "controller.kk", "unknown key; did you mean `controller.kc`?");
  // output directories that cannot be written
  Case* c = special("out_parent_is_a_file", {minimal}, "--out", 0, "", "cannot create '{tmp}/plainfile': ");
  c->out = "{tmp}/plainfile/run";
  c->plain_file = true;
  c = special("out_is_a_file", {minimal}, "--out", 0, "", "'{tmp}/plainfile' exists and is not a folder");
  c->out = "{tmp}/plainfile";
  c->plain_file = true;
  // /proc refuses new directories, even to root (CI runs as root, so a chmod 0555 directory would not do)
  c = special("out_in_proc", {minimal}, "--out", 0, "", "cannot write in '/proc': ");
  c->out = "/proc/episervo-bad-inputs-run";
  c = special("out_below_proc", {minimal}, "--out", 0, "", "cannot create '/proc/episervo-bad-inputs': ");
  c->out = "/proc/episervo-bad-inputs/run";
  return cases;
}

// ---------------------------------------------------------------------------

class BadInput : public testing::TestWithParam<Case> {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("episervo_bad_inputs_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  static int counter_;
};
int BadInput::counter_ = 0;

TEST_P(BadInput, ExitsWith2AndOneLineNamingFileLineAndKey) {
  const Case& c = GetParam();
  ASSERT_FALSE(c.args.empty() && c.scenario_text.empty()) << c.expect;  // a malformed table line
  const std::string tmp = dir_.string();
  if ((c.out.rfind("/proc/", 0) == 0) && !fs::exists("/proc/self")) GTEST_SKIP() << "no /proc";

  std::vector<std::string> args{"run"};
  if (!c.scenario_text.empty()) {
    std::ofstream(dir_ / "scenario.yaml") << c.scenario_text;
    args.push_back((dir_ / "scenario.yaml").string());
  }
  for (const auto& a : c.args) args.push_back(substitute(a, tmp));
  const fs::path out = substitute(c.out, tmp);
  if (c.plain_file) std::ofstream(dir_ / "plainfile") << "not a directory\n";
  args.insert(args.end(), {"--out", out.string(), "--no-progress"});

  const RunResult r = runEpiservo(args, dir_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line on stderr: " << r.err;
  EXPECT_EQ(r.err.back(), '\n') << r.err;
  const std::string prefix = "episervo: " + episervo::io::locationPrefix(substitute(c.file, tmp), c.line) +
                             (c.key.empty() ? "" : c.key + ": ");
  ASSERT_EQ(r.err.compare(0, prefix.size(), prefix), 0) << "expected `" << prefix << "...`, got: " << r.err;
  const std::string message = r.err.substr(prefix.size());
  EXPECT_NE(message.find(substitute(c.expect, tmp)), std::string::npos) << "expected ..." << c.expect << "..., got: " << r.err;

  // Nothing written: no output directory, no temporary sibling.
  std::error_code ec;
  if (c.plain_file && out == dir_ / "plainfile") {
    EXPECT_EQ(readFile(out), "not a directory\n") << "the file given as --out must be left alone";
  } else {
    EXPECT_FALSE(fs::exists(out, ec)) << out;
  }
  if (fs::is_directory(out.parent_path(), ec) && out.parent_path() != "/proc") {
    for (const auto& entry : fs::directory_iterator(out.parent_path(), ec)) {
      EXPECT_EQ(entry.path().filename().string().find(out.filename().string() + ".tmp-"), std::string::npos)
          << "left behind: " << entry.path();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(allCases()),
                         [](const testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.name;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

TEST(BadInputCorpus, CoversEveryFixtureAndEnoughCases) {
  const auto cases = allCases();
  EXPECT_GE(cases.size(), 40u);
  std::set<std::string> names;
  for (const auto& c : cases) EXPECT_TRUE(names.insert(c.name).second) << "duplicate case name " << c.name;
  // Every file of tests/data/bad/ is a case (scenario files by name, scene files through a scenario).
  std::set<std::string> used;
  for (const FileCase& f : kScenarioFiles) {
    used.insert(f.fixture);
    // a scene fixture reached through a scenario (scene_landmarks_overflow.yaml is only bad for estimation)
    if (f.reported_file && std::string(f.reported_file).rfind("bad/", 0) == 0) {
      used.insert(std::string(f.reported_file).substr(4));
    }
  }
  for (const FileCase& f : kSceneFiles) used.insert(f.fixture);
  for (const auto& entry : fs::directory_iterator(kBad)) {
    EXPECT_EQ(used.count(entry.path().filename().string()), 1u)
        << entry.path().filename() << " is not in the table of test_bad_inputs.cpp";
  }
}

}  // namespace
