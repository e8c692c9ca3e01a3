// Scenario loader: bad fixtures (key and line), overrides, round trip, key table, validate().

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "episervo/io/scenario_yaml.h"

namespace {

namespace fs = std::filesystem;
namespace io = episervo::io;
namespace sim = episervo::sim;
namespace vision = episervo::vision;
using io::InputError;

std::string dataPath(const std::string& relative) {
  return std::string(EPISERVO_SOURCE_DIR) + "/tests/data/" + relative;
}

/// The InputError thrown by \p function; fails the test if none is thrown.
template <class Function>
InputError errorOf(Function function) {
  try {
    function();
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return InputError("", -1, "", "");
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", -1, "", "");
}

/// Field-by-field equality (exact: a round trip must not lose a bit).
void expectSameScenario(const sim::Scenario& a, const sim::Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.scene, b.scene);
  EXPECT_EQ(a.robot.initial_pose.x, b.robot.initial_pose.x);
  EXPECT_EQ(a.robot.initial_pose.z, b.robot.initial_pose.z);
  EXPECT_EQ(a.robot.initial_pose.phi, b.robot.initial_pose.phi);
  EXPECT_EQ(a.robot.limits.max_v, b.robot.limits.max_v);
  EXPECT_EQ(a.robot.limits.max_w, b.robot.limits.max_w);
  EXPECT_EQ(a.robot.limits.max_a, b.robot.limits.max_a);
  EXPECT_EQ(a.robot.limits.max_alpha, b.robot.limits.max_alpha);
  EXPECT_EQ(a.robot.limits.tau, b.robot.limits.tau);
  EXPECT_EQ(a.camera.focal_mm, b.camera.focal_mm);
  EXPECT_EQ(a.camera.pixel_mm, b.camera.pixel_mm);
  EXPECT_EQ(a.camera.image_size_px, b.camera.image_size_px);
  EXPECT_EQ(a.camera.noise.sigma_px, b.camera.noise.sigma_px);
  EXPECT_EQ(a.camera.noise.outlier_ratio, b.camera.noise.outlier_ratio);
  EXPECT_EQ(a.camera.rate_hz, b.camera.rate_hz);
  EXPECT_EQ(a.epipoles.source, b.epipoles.source);
  EXPECT_EQ(a.epipoles.estimator.method, b.epipoles.estimator.method);
  EXPECT_EQ(a.epipoles.estimator.ransac_threshold_px, b.epipoles.estimator.ransac_threshold_px);
  EXPECT_EQ(a.epipoles.estimator.confidence, b.epipoles.estimator.confidence);
  EXPECT_EQ(a.epipoles.estimator.min_points, b.epipoles.estimator.min_points);
  EXPECT_EQ(a.controller.focal_mm, b.controller.focal_mm);
  EXPECT_EQ(a.controller.smc.d, b.controller.smc.d);
  EXPECT_EQ(a.controller.smc.T, b.controller.smc.T);
  EXPECT_EQ(a.controller.smc.Th, b.controller.smc.Th);
  EXPECT_EQ(a.controller.smc.kc, b.controller.smc.kc);
  EXPECT_EQ(a.controller.smc.kt, b.controller.smc.kt);
  EXPECT_EQ(a.controller.smc.kc_sm, b.controller.smc.kc_sm);
  EXPECT_EQ(a.controller.smc.kt_sm, b.controller.smc.kt_sm);
  EXPECT_EQ(a.controller.smc.M, b.controller.smc.M);
  EXPECT_EQ(a.controller.smc.N, b.controller.smc.N);
  EXPECT_EQ(a.controller.smc.singular_amplitude, b.controller.smc.singular_amplitude);
  EXPECT_EQ(a.controller.smc.boundary_layer, b.controller.smc.boundary_layer);
  EXPECT_EQ(a.controller.smc.depth_correction, b.controller.smc.depth_correction);
  EXPECT_EQ(a.controller.smc.Mz, b.controller.smc.Mz);
  EXPECT_EQ(a.controller.smc.depth_boundary_layer, b.controller.smc.depth_boundary_layer);
  EXPECT_EQ(a.controller.smc.depth_min_bearing, b.controller.smc.depth_min_bearing);
  EXPECT_EQ(a.controller.smc.switching, b.controller.smc.switching);
  EXPECT_EQ(a.controller.smc.layer_margin, b.controller.smc.layer_margin);
  EXPECT_EQ(a.controller.smc.sta_L, b.controller.smc.sta_L);
  EXPECT_EQ(a.controller.smc.arrival_distance, b.controller.smc.arrival_distance);
  EXPECT_EQ(a.controller.smc.fov_aware, b.controller.smc.fov_aware);
  EXPECT_EQ(a.controller.smc.fov_margin, b.controller.smc.fov_margin);
  EXPECT_EQ(a.controller.smc.fov_ratio, b.controller.smc.fov_ratio);
  EXPECT_EQ(a.controller.smc.fov_reference_fraction, b.controller.smc.fov_reference_fraction);
  EXPECT_EQ(a.controller.smc.fov_axis_margin, b.controller.smc.fov_axis_margin);
  EXPECT_EQ(a.controller.smc.fov_reverse_bearing, b.controller.smc.fov_reverse_bearing);
  EXPECT_EQ(a.controller.smc.fov_switch_bearing, b.controller.smc.fov_switch_bearing);
  EXPECT_EQ(a.controller.type, b.controller.type);
  EXPECT_EQ(a.controller.pbvs.k_rho, b.controller.pbvs.k_rho);
  EXPECT_EQ(a.controller.pbvs.k_alpha, b.controller.pbvs.k_alpha);
  EXPECT_EQ(a.controller.pbvs.k_beta, b.controller.pbvs.k_beta);
  EXPECT_EQ(a.controller.ibvs.lambda_0, b.controller.ibvs.lambda_0);
  EXPECT_EQ(a.controller.ibvs.lambda_inf, b.controller.ibvs.lambda_inf);
  EXPECT_EQ(a.controller.ibvs.lambda_slope, b.controller.ibvs.lambda_slope);
  EXPECT_EQ(a.controller.ibvs.min_points, b.controller.ibvs.min_points);
  EXPECT_EQ(a.controller.two_step.v, b.controller.two_step.v);
  EXPECT_EQ(a.controller.two_step.lambda_t, b.controller.two_step.lambda_t);
  EXPECT_EQ(a.controller.two_step.kc, b.controller.two_step.kc);
  EXPECT_EQ(a.controller.two_step.tol_px, b.controller.two_step.tol_px);
  EXPECT_EQ(a.controller.two_step.lambda_z, b.controller.two_step.lambda_z);
  EXPECT_EQ(a.controller.smc.depth_lateral_distance, b.controller.smc.depth_lateral_distance);
  EXPECT_EQ(a.epipoles.degenerate_frames_to_stop, b.epipoles.degenerate_frames_to_stop);
  EXPECT_EQ(a.epipoles.estimator.min_parallax_ratio, b.epipoles.estimator.min_parallax_ratio);
  EXPECT_EQ(a.epipoles.estimator.min_parallax_px, b.epipoles.estimator.min_parallax_px);
  EXPECT_EQ(a.epipoles.rotation_tolerance, b.epipoles.rotation_tolerance);
  EXPECT_EQ(a.epipoles.estimator.refit_threshold_px, b.epipoles.estimator.refit_threshold_px);
  EXPECT_EQ(a.epipoles.estimator.max_sampson_rms_px, b.epipoles.estimator.max_sampson_rms_px);
  EXPECT_EQ(a.epipoles.handover, b.epipoles.handover);
  EXPECT_EQ(a.epipoles.handover_distance, b.epipoles.handover_distance);
  EXPECT_EQ(a.epipoles.resection_threshold_px, b.epipoles.resection_threshold_px);
  EXPECT_EQ(a.epipoles.resection_growth_views, b.epipoles.resection_growth_views);
  EXPECT_EQ(a.epipoles.resection_refine_keyframes, b.epipoles.resection_refine_keyframes);
  EXPECT_EQ(a.epipoles.resection_max_rms_px, b.epipoles.resection_max_rms_px);
  EXPECT_EQ(a.epipoles.filter_tau_s, b.epipoles.filter_tau_s);
  EXPECT_EQ(a.sim.converged_x_m, b.sim.converged_x_m);
  EXPECT_EQ(a.sim.converged_phi_deg, b.sim.converged_phi_deg);
  EXPECT_EQ(a.sim.passed_target_m, b.sim.passed_target_m);
  EXPECT_EQ(a.sim.dt_s, b.sim.dt_s);
  EXPECT_EQ(a.sim.duration_s, b.sim.duration_s);
  EXPECT_EQ(a.sim.seed, b.sim.seed);
  EXPECT_EQ(a.output.images, b.output.images);
  EXPECT_EQ(a.output.images_every_n, b.output.images_every_n);
  EXPECT_EQ(a.output.image_format, b.output.image_format);
  EXPECT_EQ(a.output.video, b.output.video);
  EXPECT_EQ(a.output.plots, b.output.plots);
  EXPECT_EQ(a.faults.drop_probability, b.faults.drop_probability);
  EXPECT_EQ(a.faults.freeze_start_s, b.faults.freeze_start_s);
  EXPECT_EQ(a.faults.freeze_duration_s, b.faults.freeze_duration_s);
  EXPECT_EQ(a.faults.feature_loss_start_s, b.faults.feature_loss_start_s);
  EXPECT_EQ(a.faults.feature_loss_duration_s, b.faults.feature_loss_duration_s);
  EXPECT_EQ(a.faults.feature_loss_fraction, b.faults.feature_loss_fraction);
  EXPECT_EQ(a.faults.outlier_burst_start_s, b.faults.outlier_burst_start_s);
  EXPECT_EQ(a.faults.outlier_burst_duration_s, b.faults.outlier_burst_duration_s);
  EXPECT_EQ(a.faults.outlier_burst_ratio, b.faults.outlier_burst_ratio);
  EXPECT_EQ(a.faults.nan_at_s, b.faults.nan_at_s);
  EXPECT_EQ(a.faults.period_jitter_s, b.faults.period_jitter_s);
  // Also catches fields added later to the key table but not to this list.
  EXPECT_EQ(io::resolvedScenarioYaml(a), io::resolvedScenarioYaml(b));
}

/// A scratch file in the test's temporary directory.
std::string scratchFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(testing::TempDir()) / "episervo_io_tests";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// ---------------------------------------------------------------------------
// Bad scenario files: each is refused with the right key and line.

struct BadCase {
  const char* fixture;   ///< file in tests/data/bad/
  const char* key;       ///< expected InputError::key()
  int line;              ///< expected InputError::line()
  const char* contains;  ///< a fragment of the message
};

std::ostream& operator<<(std::ostream& out, const BadCase& c) { return out << c.fixture; }

class BadScenario : public testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, IsRefusedWithKeyAndLine) {
  const BadCase& c = GetParam();
  const std::string path = dataPath(std::string("bad/") + c.fixture);
  const InputError e = errorOf([&] { io::loadScenario(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.key(), c.key);
  EXPECT_EQ(e.line(), c.line);
  EXPECT_NE(e.message().find(c.contains), std::string::npos) << e.what();
  // `FILE:LINE: `, or `FILE: ` when there is no line (a default value's error).
  const std::string location = io::locationPrefix(path, c.line) + (e.key().empty() ? "" : e.key() + ": ");
  EXPECT_EQ(std::string(e.what()), location + e.message());
}

// clang-format off
const BadCase kBadScenarios[] = {
  // strict parsing
  {"unknown_key.yaml",                 "robot.max_v",           4, "unknown key; did you mean `robot.max_v_mps`?"},
  {"unknown_section.yaml",             "controler",             2, "did you mean `controller`?"},
  {"unknown_key_wrong_section.yaml",   "camera.max_w_radps",    4, "did you mean `robot.max_w_radps`?"},
  {"unknown_top_key.yaml",             "frobnicate",            4, "expected one of: name, scene, robot"},
  {"wrong_type_string.yaml",           "controller.kc",         3, "expected a number, got \"fast\""},
  {"wrong_type_quoted_number.yaml",    "camera.noise_px",       3, "expected a number, got the string \"1\""},
  {"wrong_type_scalar_for_list.yaml",  "camera.image_size_px",  3, "expected a list of 2 integers [width, height], got 640"},
  {"wrong_type_float_for_int.yaml",    "epipoles.min_points",   3, "expected an integer, got 8.5"},
  {"wrong_type_negative_seed.yaml",    "sim.seed",              3, "expected a non-negative integer, got -1"},
  {"wrong_type_bool.yaml",             "output.video",          3, "expected true or false"},
  {"wrong_type_section.yaml",          "robot",                 2, "expected a map of `robot.*` keys"},
  {"wrong_type_list_item.yaml",        "robot.initial_pose[1]", 3, "expected a number"},
  {"duplicate_key.yaml",               "controller.kc",         5, "duplicate key (first given on line 3)"},
  {"duplicate_section.yaml",           "camera",                6, "duplicate key (first given on line 2)"},
  {"duplicate_flat_nested.yaml",       "controller.kc",         4, "duplicate key (first given on line 3)"},
  {"nan.yaml",                         "controller.kt",         4, "NaN is not allowed"},
  {"inf.yaml",                         "robot.max_v_mps",       3, "infinity is not allowed"},
  {"inf_in_list.yaml",                 "robot.initial_pose[1]", 5, "infinity is not allowed"},
  {"list_wrong_length.yaml",           "robot.initial_pose",    3, "expected a list of 3 numbers [x_m, z_m, phi_deg], got a list of 2 items"},
  {"bad_enum.yaml",                    "epipoles.source",       3, "expected one of analytic|estimated|images, got \"estimate\"; did you mean `estimated`?"},
  {"bad_enum_estimator.yaml",          "epipoles.estimator",    3, "expected one of fm_8point|fm_ransac|usac_magsac|usac_accurate|essential|planar|planar_ransac"},
  {"syntax_error.yaml",                "",                      4, "invalid YAML"},
  {"not_a_map.yaml",                   "",                      2, "expected a map of scenario keys"},
  {"two_documents.yaml",               "",                      4, "expected one YAML document"},
  {"seed_overflow.yaml",               "sim.seed",              3, "out of range"},
  {"missing_scene.yaml",               "scene",                 2, "scene file not found"},
  // validate()
  {"negative_gain.yaml",               "controller.kc_sm",      4, "expected a number > 0, got -10"},
  {"negative_bounded_gain.yaml",       "controller.M",          2, "expected a number > 0, got -0.5"},
  {"T_zero.yaml",                      "controller.T_s",        3, "expected a number > 0, got 0"},
  {"dt_zero.yaml",                     "sim.dt_s",              4, "expected a number > 0, got 0"},
  {"dt_negative.yaml",                 "sim.dt_s",              3, "expected a number > 0, got -0.01"},
  {"dt_above_duration.yaml",           "sim.dt_s",              4, "expected at most sim.duration_s = 2 s, got 5"},
  {"default_dt_above_duration.yaml",   "sim.dt_s",              0, "(the default value"},
  {"Th_too_large.yaml",                "controller.Th_rad",     3, "expected a number in (0, pi/2), got 2"},
  {"Th_zero.yaml",                     "controller.Th_rad",     3, "expected a number in (0, pi/2), got 0"},
  {"image_size_zero.yaml",             "camera.image_size_px",  3, "got [640, 0]"},
  {"pixel_zero.yaml",                  "camera.pixel_mm",       4, "expected a number > 0, got 0"},
  {"focal_negative.yaml",              "camera.focal_mm",       3, "expected a number > 0, got -6"},
  {"pose_at_target.yaml",              "robot.initial_pose",    4, "the robot must start behind the target camera (z < 0)"},
  {"pose_in_front.yaml",               "robot.initial_pose",    3, "the robot must start behind the target camera (z < 0), got z = 5 m"},
  {"pose_phi_90.yaml",                 "robot.initial_pose",    3, "the target would be out of view"},
  {"noise_negative.yaml",              "camera.noise_px",       3, "expected a number >= 0, got -1"},
  {"outlier_ratio_one.yaml",           "camera.outlier_ratio",  3, "expected a number in [0, 1), got 1"},
  {"confidence_one.yaml",              "epipoles.confidence",   3, "expected a number in (0, 1), got 1"},
  {"min_points_low.yaml",              "epipoles.min_points",   3, "expected an integer >= 8"},
  {"images_every_n_zero.yaml",         "output.images_every_n", 4, "expected an integer >= 1, got 0"},
  {"max_w_zero.yaml",                  "robot.max_w_radps",     3, "expected a number > 0, got 0"},
  {"controller_d_zero.yaml",           "controller.d_m",        3, "expected a number > 0, got 0"},
};
// clang-format on

std::string caseName(const testing::TestParamInfo<BadCase>& info) {
  std::string name = info.param.fixture;
  name = name.substr(0, name.find('.'));
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, BadScenario, testing::ValuesIn(kBadScenarios), caseName);

TEST(LoadScenario, MissingFileIsAnInputError) {
  const std::string path = dataPath("bad/this_file_does_not_exist.yaml");
  const InputError e = errorOf([&] { io::loadScenario(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.key(), "");
  EXPECT_NE(e.message().find("no such file"), std::string::npos);
}

TEST(LoadScenario, DirectoryIsAnInputError) {
  EXPECT_THROW(io::loadScenario(dataPath("good")), InputError);
}

// ---------------------------------------------------------------------------
// Good files.

TEST(LoadScenario, EmptyFileGivesTheDefaultsAndTheStemAsName) {
  const sim::Scenario s = io::loadScenario(dataPath("good/scenario_empty.yaml"));
  sim::Scenario expected;
  expected.name = "scenario_empty";
  expectSameScenario(s, expected);
}

TEST(LoadScenario, MinimalFileKeepsOtherDefaults) {
  const sim::Scenario s = io::loadScenario(dataPath("good/scenario_minimal.yaml"));
  EXPECT_EQ(s.name, "scenario_minimal");
  EXPECT_EQ(s.sim.duration_s, 10.0);
  EXPECT_EQ(s.robot.initial_pose.phi, -30.0 * episervo::common::kDegToRad);
  EXPECT_EQ(s.controller.smc.kc, sim::ControllerConfig{}.smc.kc);
  EXPECT_TRUE(s.scene.empty());
}

TEST(LoadScenario, FlatDottedKeys) {
  const sim::Scenario s = io::loadScenario(dataPath("good/scenario_flat.yaml"));
  EXPECT_EQ(s.controller.smc.kc, 0.45);
  EXPECT_EQ(s.camera.noise.sigma_px, 0.5);
  EXPECT_EQ(s.robot.limits.max_v, 1.0);
}

TEST(LoadScenario, FullFileSetsEveryKey) {
  const sim::Scenario s = io::loadScenario(dataPath("good/scenario_full.yaml"));
  EXPECT_EQ(s.name, "full fixture");
  EXPECT_TRUE(fs::path(s.scene).is_absolute());
  EXPECT_EQ(fs::path(s.scene), fs::path(dataPath("good/scene_full.yaml")).lexically_normal());
  EXPECT_EQ(s.robot.initial_pose.x, 7.0);
  EXPECT_EQ(s.robot.initial_pose.z, -18.0);
  EXPECT_EQ(s.robot.initial_pose.phi, 9.0 * episervo::common::kDegToRad);
  EXPECT_EQ(s.camera.image_size_px, (std::array<int, 2>{800, 600}));
  EXPECT_EQ(s.epipoles.source, sim::EpipolesConfig::Source::Estimated);
  EXPECT_EQ(s.epipoles.estimator.method, "usac_magsac");
  EXPECT_EQ(s.epipoles.estimator.min_points, 12);
  EXPECT_EQ(s.epipoles.filter_tau_s, 0.25);
  EXPECT_EQ(s.sim.converged_x_m, 0.02);
  EXPECT_EQ(s.sim.seed, 18446744073709551615ull);
  EXPECT_EQ(s.output.images, sim::OutputConfig::Images::EveryN);
  EXPECT_EQ(s.output.images_every_n, 5);
  EXPECT_EQ(s.output.image_format, sim::OutputConfig::ImageFormat::Jpg);
  EXPECT_FALSE(s.output.video);
  EXPECT_TRUE(s.output.plots);
  EXPECT_EQ(s.faults.drop_probability, 0.05);
  EXPECT_EQ(s.faults.period_jitter_s, 0.005);
  EXPECT_EQ(s.features.detector, vision::FeatureDetector::Sift);
  EXPECT_EQ(s.features.max_features, 500);
  EXPECT_EQ(s.features.ratio, 0.7);

  // Every key differs from its default in this fixture: resetting any one of them
  // to its documented default changes the resolved YAML.
  const std::string full = io::resolvedScenarioYaml(s);
  for (const auto& doc : io::scenarioKeyDocs()) {
    if (doc.name == "name") continue;  // documented as the file's stem
    // Analytic epipoles refuse image noise and outliers (they act on image points): this
    // fixture sets both, so the default of epipoles.source is checked on its own below.
    if (doc.name == "epipoles.source") continue;
    const sim::Scenario reset =
        io::loadScenario(dataPath("good/scenario_full.yaml"), {doc.name + "=" + doc.default_value});
    EXPECT_NE(io::resolvedScenarioYaml(reset), full) << doc.name;
  }
}

// ---------------------------------------------------------------------------
// Round trip of the resolved YAML.

TEST(ResolvedYaml, RoundTripOfDefaults) {
  sim::Scenario defaults;
  const std::string path = scratchFile("defaults.resolved.yaml", io::resolvedScenarioYaml(defaults));
  expectSameScenario(io::loadScenario(path), defaults);
}

TEST(ResolvedYaml, RoundTripOfTheFullFixture) {
  const sim::Scenario original = io::loadScenario(dataPath("good/scenario_full.yaml"));
  const std::string path = scratchFile("full.resolved.yaml", io::resolvedScenarioYaml(original));
  expectSameScenario(io::loadScenario(path), original);
}

TEST(ResolvedYaml, RoundTripOfAwkwardValues) {
  sim::Scenario s;
  s.name = "quotes \" backslash \\ colon: # hash";
  s.robot.initial_pose = {-0.1, -1.0 / 3.0, 0.1234567890123 * episervo::common::kDegToRad};
  s.controller.smc.kc = 0.1 + 0.2;
  s.controller.smc.Th = 1e-7;
  s.camera.noise.sigma_px = 1.0 / 7.0;
  s.epipoles.source = sim::EpipolesConfig::Source::Estimated;
  s.sim.seed = 0;
  const std::string path = scratchFile("awkward.resolved.yaml", io::resolvedScenarioYaml(s));
  expectSameScenario(io::loadScenario(path), s);
}

TEST(ResolvedYaml, InitialPoseInDegreesRoundTripsExactly) {
  for (int tenth = -899; tenth <= 899; tenth += 7) {
    sim::Scenario s;
    s.robot.initial_pose.phi = (tenth / 10.0) * episervo::common::kDegToRad;
    const std::string path = scratchFile("phi.resolved.yaml", io::resolvedScenarioYaml(s));
    EXPECT_EQ(io::loadScenario(path).robot.initial_pose.phi, s.robot.initial_pose.phi) << tenth;
  }
  const std::string text = io::resolvedScenarioYaml(sim::Scenario{});
  EXPECT_NE(text.find("initial_pose: [-3, -8, -30]"), std::string::npos) << text;
}

TEST(ResolvedYaml, SaveScenarioWritesALoadableFile) {
  const sim::Scenario original = io::loadScenario(dataPath("good/scenario_full.yaml"));
  const fs::path dir = fs::path(testing::TempDir()) / "episervo_io_tests";
  fs::create_directories(dir);
  const std::string path = (dir / "saved.yaml").string();
  io::saveScenario(original, path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  expectSameScenario(io::loadScenario(path), original);
  EXPECT_THROW(io::saveScenario(original, "/nonexistent/dir/x.yaml"), std::runtime_error);
}

TEST(ResolvedYaml, HasEveryKeyWithAComment) {
  const std::string text = io::resolvedScenarioYaml(sim::Scenario{});
  for (const auto& doc : io::scenarioKeyDocs()) {
    const std::string leaf = doc.name.substr(doc.name.rfind('.') + 1);
    const auto at = text.find(leaf + ": ");
    ASSERT_NE(at, std::string::npos) << doc.name;
    const std::string line = text.substr(at, text.find('\n', at) - at);
    EXPECT_NE(line.find("# "), std::string::npos) << line;
  }
}

// ---------------------------------------------------------------------------
// The key table.

TEST(KeyDocs, EveryFieldHasOneDocumentedKey) {
  const std::vector<io::KeyDoc> docs = io::scenarioKeyDocs();
  // name, scene + robot 6 + camera 6 + epipoles 17 + controller 41 (3 of them pbvs, 4 ibvs, 5 two_step) + sim 8 +
  // output 5 + faults 11 + features 3
  EXPECT_EQ(docs.size(), 100u);
  std::set<std::string> names;
  for (const auto& doc : docs) {
    EXPECT_TRUE(names.insert(doc.name).second) << "duplicate " << doc.name;
    EXPECT_FALSE(doc.default_value.empty()) << doc.name;
    EXPECT_FALSE(doc.unit.empty()) << doc.name;
    EXPECT_FALSE(doc.description.empty()) << doc.name;
  }
  for (const char* name : {"robot.initial_pose", "robot.max_v_mps", "robot.max_w_radps", "camera.focal_mm",
                           "camera.pixel_mm", "camera.image_size_px", "camera.noise_px", "scene", "epipoles.source",
                           "epipoles.estimator", "controller.focal_mm", "controller.d_m", "controller.T_s",
                           "controller.Th_rad", "controller.kc", "controller.kt", "controller.kc_sm",
                           "controller.kt_sm", "controller.M", "controller.N", "sim.dt_s", "sim.duration_s",
                           "sim.seed", "output.images", "controller.switching", "robot.max_a_mps2",
                           "robot.max_alpha_radps2", "robot.actuator_tau_s"}) {
    EXPECT_EQ(names.count(name), 1u) << name;
  }
}

TEST(KeyDocs, DefaultsMatchThePaper) {
  std::map<std::string, std::string> defaults;
  for (const auto& doc : io::scenarioKeyDocs()) defaults[doc.name] = doc.default_value;
  EXPECT_EQ(defaults["robot.initial_pose"], "[-3, -8, -30]");
  EXPECT_EQ(defaults["camera.image_size_px"], "[640, 480]");
  EXPECT_EQ(defaults["controller.T_s"], "100");
  EXPECT_EQ(defaults["controller.Th_rad"], "0.03");
  EXPECT_EQ(defaults["epipoles.source"], "analytic");
  EXPECT_EQ(defaults["output.images"], "off");
  // Issue 13: the chattering-free default; the drive's limits off (the paper's runs unchanged).
  EXPECT_EQ(defaults["controller.switching"], "saturation");
  EXPECT_EQ(defaults["robot.max_a_mps2"], "0");
  EXPECT_EQ(defaults["robot.max_alpha_radps2"], "0");
  EXPECT_EQ(defaults["robot.actuator_tau_s"], "0");
}

TEST(KeyDocs, EachDocumentedDefaultIsAcceptedByItsKey) {
  // --set KEY=<documented default> must leave the defaults unchanged.
  const std::string base = dataPath("good/scenario_empty.yaml");
  const sim::Scenario defaults = io::loadScenario(base);
  for (const auto& doc : io::scenarioKeyDocs()) {
    if (doc.name == "name") continue;  // documented as the file's stem
    const sim::Scenario s = io::loadScenario(base, {doc.name + "=" + doc.default_value});
    EXPECT_EQ(io::resolvedScenarioYaml(s), io::resolvedScenarioYaml(defaults)) << doc.name;
  }
}

TEST(KeyDocs, MarkdownTableListsEveryKey) {
  const std::string table = io::scenarioKeysMarkdown();
  EXPECT_EQ(table.rfind("| key | default | unit | meaning |", 0), 0u);
  for (const auto& doc : io::scenarioKeyDocs()) EXPECT_NE(table.find("| `" + doc.name + "` |"), std::string::npos);
  EXPECT_NE(table.find("analytic\\|estimated"), std::string::npos);
}

// ---------------------------------------------------------------------------
// Overrides.

TEST(Overrides, ApplyAfterTheFile) {
  const sim::Scenario s = io::loadScenario(
      dataPath("good/scenario_full.yaml"),
      {"robot.initial_pose=[7,-18,9.5]", "camera.noise_px=1.5", "epipoles.estimator=essential", "sim.seed=42",
       "output.video=true", "camera.image_size_px=[320, 240]", "name=renamed"});
  EXPECT_EQ(s.robot.initial_pose.x, 7.0);
  EXPECT_EQ(s.robot.initial_pose.z, -18.0);
  EXPECT_EQ(s.robot.initial_pose.phi, 9.5 * episervo::common::kDegToRad);
  EXPECT_EQ(s.camera.noise.sigma_px, 1.5);
  EXPECT_EQ(s.epipoles.estimator.method, "essential");
  EXPECT_EQ(s.sim.seed, 42u);
  EXPECT_TRUE(s.output.video);
  EXPECT_EQ(s.camera.image_size_px, (std::array<int, 2>{320, 240}));
  EXPECT_EQ(s.name, "renamed");
  EXPECT_EQ(s.controller.smc.kc, 0.5);  // from the file
}

TEST(Validate, NoiseAndOutliersNeedTheEstimatedSource) {
  sim::Scenario s;
  s.camera.noise.sigma_px = 1.0;
  EXPECT_THROW(s.validate(), episervo::ConfigError);
  s.epipoles.source = sim::EpipolesConfig::Source::Estimated;
  EXPECT_NO_THROW(s.validate());
  s.camera.noise.outlier_ratio = 0.2;
  EXPECT_NO_THROW(s.validate());
  s.epipoles.source = sim::EpipolesConfig::Source::Analytic;
  s.camera.noise.sigma_px = 0.0;
  EXPECT_THROW(s.validate(), episervo::ConfigError);
}

// `--set epipoles.source=analytic` on a noisy estimated scenario (the default scenario's analytic path,
// README "The two commands"): the file's noise and outliers are not applied, each with a note that
// names the file, line and key; the contradiction set in one place stays refused.
TEST(Overrides, AnalyticSourceOverrideDropsTheFilesNoiseWithANote) {
  const std::string path = scratchFile("noisy_estimated.yaml",
                                       "scene: scene.yaml\n"
                                       "camera:\n"
                                       "  noise_px: 0.5\n"
                                       "  outlier_ratio: 0.2\n"
                                       "epipoles:\n"
                                       "  source: estimated\n");
  std::ofstream(fs::path(path).parent_path() / "scene.yaml") << "landmarks: [[0, 0, 5], [1, 0, 6]]\n";
  for (const char* source : {"analytic", "images"}) {
    io::KeyOrigins origins;
    std::vector<std::string> notes;
    const sim::Scenario s = io::loadScenario(path, {std::string("epipoles.source=") + source}, origins, notes);
    EXPECT_EQ(s.camera.noise.sigma_px, 0.0) << source;
    EXPECT_EQ(s.camera.noise.outlier_ratio, 0.0) << source;
    ASSERT_EQ(notes.size(), 2u) << source;
    EXPECT_EQ(notes[0].rfind(path + ":3: camera.noise_px: pixel noise 0.5 not applied: --set epipoles.source=", 0), 0u)
        << notes[0];
    EXPECT_EQ(notes[1].rfind(path + ":4: camera.outlier_ratio: outlier ratio 0.2 not applied", 0), 0u) << notes[1];
    EXPECT_EQ(origins.count("camera.noise_px"), 0u) << "the dropped key is back at its default";
  }
  // An estimated override keeps the noise, with no note.
  io::KeyOrigins origins;
  std::vector<std::string> notes;
  const sim::Scenario estimated = io::loadScenario(path, {"epipoles.source=estimated"}, origins, notes);
  EXPECT_EQ(estimated.camera.noise.sigma_px, 0.5);
  EXPECT_TRUE(notes.empty());
  // Noise set by an override too: the two overrides contradict each other, refused at the noise's --set.
  try {
    io::loadScenario(path, {"epipoles.source=analytic", "camera.noise_px=1"});
    FAIL() << "noise and analytic epipoles, both from overrides, were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "camera.noise_px");
    EXPECT_EQ(e.file(), "--set camera.noise_px=1");
  }
}

TEST(Overrides, AFileThatSetsNoiseAndAnalyticEpipolesIsStillRefused) {
  const std::string path =
      scratchFile("noisy_analytic.yaml", "camera:\n  noise_px: 0.5\nepipoles:\n  source: analytic\n");
  try {
    io::loadScenario(path, {"epipoles.source=analytic"});  // restating the file's source changes nothing
    FAIL() << "a file with noise and analytic epipoles was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "camera.noise_px");
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(Overrides, LaterOverridesWin) {
  const sim::Scenario s =
      io::loadScenario(dataPath("good/scenario_empty.yaml"), {"controller.kc=1", "controller.kc=2"});
  EXPECT_EQ(s.controller.smc.kc, 2.0);
}

TEST(Overrides, WholeSectionAsAMap) {
  const sim::Scenario s =
      io::loadScenario(dataPath("good/scenario_empty.yaml"), {"controller={kc: 0.3, kt: 0.9}", " sim.dt_s = 0.05"});
  EXPECT_EQ(s.controller.smc.kc, 0.3);
  EXPECT_EQ(s.controller.smc.kt, 0.9);
  EXPECT_EQ(s.sim.dt_s, 0.05);
}

TEST(Overrides, SceneIsResolvedAgainstTheCurrentDirectory) {
  const fs::path scene = fs::path(dataPath("good/scene_minimal.yaml")).lexically_normal();
  const fs::path relative = fs::relative(scene, fs::current_path());
  const sim::Scenario s = io::loadScenario(dataPath("good/scenario_empty.yaml"), {"scene=" + relative.string()});
  EXPECT_EQ(fs::path(s.scene), scene);
}

TEST(Overrides, AnInvalidValueFromTheFileIsFixedByAnOverride) {
  const sim::Scenario s = io::loadScenario(dataPath("bad/negative_gain.yaml"), {"controller.kc_sm=10"});
  EXPECT_EQ(s.controller.smc.kc_sm, 10.0);
}

struct BadOverride {
  const char* text;      ///< the --set argument
  const char* key;       ///< expected InputError::key()
  const char* contains;  ///< a fragment of the message
};

std::ostream& operator<<(std::ostream& out, const BadOverride& c) { return out << c.text; }

class BadOverrides : public testing::TestWithParam<BadOverride> {};

TEST_P(BadOverrides, AreRefusedAtSet) {
  const BadOverride& c = GetParam();
  const InputError e = errorOf([&] { io::loadScenario(dataPath("good/scenario_minimal.yaml"), {c.text}); });
  // Located at the override itself: `--set TEXT: KEY: MESSAGE` (no line).
  EXPECT_EQ(e.file(), std::string("--set ") + c.text);
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.key(), c.key);
  EXPECT_NE(e.message().find(c.contains), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind(io::locationPrefix(std::string("--set ") + c.text, 0), 0), 0u) << e.what();
}

// clang-format off
const BadOverride kBadOverrides[] = {
  {"robot.max_v=1",                "robot.max_v",           "unknown key; did you mean `robot.max_v_mps`?"},
  {"nosuchkey=1",                  "nosuchkey",             "unknown key"},
  {"camera.noise_px",              "",                      "expected KEY=VALUE"},
  {"=5",                           "",                      "expected KEY=VALUE"},
  {"camera.noise_px=abc",          "camera.noise_px",       "expected a number, got \"abc\""},
  {"camera.noise_px=",             "camera.noise_px",       "expected a number, got nothing"},
  {"camera.noise_px=.nan",         "camera.noise_px",       "NaN is not allowed"},
  {"robot.initial_pose=[1,2]",     "robot.initial_pose",    "expected a list of 3 numbers"},
  {"robot.initial_pose=7",         "robot.initial_pose",    "expected a list of 3 numbers"},
  {"robot.initial_pose=[1, 2",     "robot.initial_pose",    "invalid YAML"},
  {"epipoles.source=estimate",     "epipoles.source",       "did you mean `estimated`?"},
  {"sim.seed=-3",                  "sim.seed",              "expected a non-negative integer"},
  {"epipoles.min_points=9.5",      "epipoles.min_points",   "expected an integer"},
  {"robot=3",                      "robot",                 "expected a map of `robot.*` keys"},
  {"robot={max_v_mps: .inf}",      "robot.max_v_mps",       "infinity is not allowed"},
  {"controller.kc=-1",             "controller.kc",         "expected a number > 0, got -1"},
  {"robot.initial_pose=[0, 3, 0]", "robot.initial_pose",    "the robot must start behind the target camera (z < 0)"},
  {"scene=no_such_scene.yaml",     "scene",                 "scene file not found"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Set, BadOverrides, testing::ValuesIn(kBadOverrides));

TEST(Overrides, MessageQuotesTheOverride) {
  const InputError e = errorOf([] { io::loadScenario(dataPath("good/scenario_minimal.yaml"), {"robot.max_v=1"}); });
  // The override is the error's origin: what() starts with it, whole.
  EXPECT_EQ(e.file(), "--set robot.max_v=1");
  EXPECT_EQ(std::string(e.what()).rfind("--set robot.max_v=1: robot.max_v: ", 0), 0u) << e.what();
}

// ---------------------------------------------------------------------------
// validate() directly (core, no YAML): a component's error names its member, which the key table maps to the key.

TEST(Validate, DefaultsAreValid) { EXPECT_NO_THROW(sim::Scenario{}.validate()); }

TEST(Validate, NamesTheKey) {
  const auto keyOf = [](sim::Scenario s) -> std::string {
    try {
      s.validate();
    } catch (const episervo::ConfigError& e) {
      return io::scenarioKeyOf(s, e);
    }
    return "";
  };
  sim::Scenario s;
  s.controller.smc.N = 0;
  EXPECT_EQ(keyOf(s), "controller.N");
  s = {};
  s.controller.smc.boundary_layer = -1;
  EXPECT_EQ(keyOf(s), "controller.boundary_layer_px");
  s = {};
  s.controller.smc.Mz = 0;
  EXPECT_EQ(keyOf(s), "controller.depth_M_mps");
  s = {};
  s.controller.smc.depth_min_bearing = 0;
  EXPECT_EQ(keyOf(s), "controller.depth_min_bearing_rad");
  s = {};
  s.controller.smc.singular_amplitude = std::nan("");
  EXPECT_EQ(keyOf(s), "controller.singular_ecx_px");
  s = {};
  s.controller.smc.fov_margin = 320;  // half of the default 640 px image: no bound left
  EXPECT_EQ(keyOf(s), "controller.fov_margin_px");
  s = {};
  s.camera.image_size_px = {200, 150};
  s.controller.smc.fov_axis_margin = 100;
  s.controller.smc.fov_margin = 10;
  EXPECT_EQ(keyOf(s), "controller.fov_axis_margin_px");
  s = {};
  s.controller.smc.fov_ratio = 0;
  EXPECT_EQ(keyOf(s), "controller.fov_ratio");
  s = {};
  s.controller.smc.fov_reference_fraction = 1.5;
  EXPECT_EQ(keyOf(s), "controller.fov_reference_fraction");
  s = {};
  s.controller.smc.fov_reverse_bearing = M_PI / 2;
  EXPECT_EQ(keyOf(s), "controller.fov_reverse_bearing_deg");
  s = {};
  s.controller.smc.fov_switch_bearing = s.controller.smc.fov_reverse_bearing;  // not below it
  EXPECT_EQ(keyOf(s), "controller.fov_switch_bearing_deg");
  s = {};
  s.sim.converged_x_m = 0;
  EXPECT_EQ(keyOf(s), "sim.converged_x_m");
  s = {};
  s.robot.initial_pose.phi = -95 * episervo::common::kDegToRad;
  EXPECT_EQ(keyOf(s), "robot.initial_pose");
  s = {};
  s.camera.rate_hz = 0;
  EXPECT_EQ(keyOf(s), "camera.rate_hz");
  s = {};
  s.epipoles.estimator.ransac_threshold_px = 0;
  EXPECT_EQ(keyOf(s), "epipoles.ransac_threshold_px");
  s = {};
  s.controller.focal_mm = 0;
  EXPECT_EQ(keyOf(s), "controller.focal_mm");
  s = {};
  s.sim.duration_s = INFINITY;
  EXPECT_EQ(keyOf(s), "sim.duration_s");
  s = {};
  s.robot.limits.max_w = -1;  // robot::ActuatorLimits' own validate()
  EXPECT_EQ(keyOf(s), "robot.max_w_radps");
  s = {};
  s.epipoles.source = sim::EpipolesConfig::Source::Estimated;
  s.camera.noise.outlier_ratio = 1.0;  // the scenario's range: [0, 1)
  EXPECT_EQ(keyOf(s), "camera.outlier_ratio");
  s = {};
  s.epipoles.estimator.max_iterations = 0;  // a member no key maps to: its name in its struct
  EXPECT_EQ(keyOf(s), "EstimatorOptions::max_iterations");
  s = {};
  s.robot.initial_pose.phi = 89.9 * episervo::common::kDegToRad;
  EXPECT_EQ(keyOf(s), "");
}

}  // namespace
