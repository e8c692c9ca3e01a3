/// \file scenario_yaml.cpp
/// \brief The scenario key table and the strict scenario loader/writer.
///
/// keyTable() is the single list of scenario keys. Adding a field to sim::Scenario
/// means adding one line there: name, accessor, unit, description. Reading,
/// writing, unknown-key detection and the documentation all follow from it.

#include "episervo/io/scenario_yaml.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "episervo/io/files.h"

namespace episervo {
namespace io {

namespace {

namespace fs = std::filesystem;
using sim::Scenario;

// ---------------------------------------------------------------------------
// Codecs: how a field type is read from and written to YAML.

std::vector<std::pair<std::string, sim::EpipolesConfig::Source>> enumNames(sim::EpipolesConfig::Source) {
  using S = sim::EpipolesConfig::Source;
  return {{"analytic", S::Analytic}, {"estimated", S::Estimated}, {"images", S::Images}};
}

std::vector<std::pair<std::string, vision::FeatureDetector>> enumNames(vision::FeatureDetector) {
  using D = vision::FeatureDetector;
  std::vector<std::pair<std::string, vision::FeatureDetector>> names;
  for (const D d : {D::Orb, D::Akaze, D::Sift}) names.emplace_back(vision::toString(d), d);
  return names;
}

std::vector<std::pair<std::string, control::Switching>> enumNames(control::Switching) {
  using W = control::Switching;
  std::vector<std::pair<std::string, control::Switching>> names;
  for (const W w : {W::Sign, W::Saturation, W::SuperTwisting}) names.emplace_back(control::toString(w), w);
  return names;
}

std::vector<std::pair<std::string, sim::EpipolesConfig::Handover>> enumNames(sim::EpipolesConfig::Handover) {
  using H = sim::EpipolesConfig::Handover;
  return {{"off", H::Off}, {"resection", H::Resection}};
}

std::vector<std::pair<std::string, sim::OutputConfig::Images>> enumNames(sim::OutputConfig::Images) {
  using I = sim::OutputConfig::Images;
  return {{"off", I::Off}, {"every_n", I::EveryN}, {"camera_rate", I::CameraRate}};
}

std::vector<std::pair<std::string, sim::OutputConfig::ImageFormat>> enumNames(sim::OutputConfig::ImageFormat) {
  using F = sim::OutputConfig::ImageFormat;
  return {{"png", F::Png}, {"jpg", F::Jpg}};
}

template <class T, class Enable = void>
struct Codec;

template <>
struct Codec<double> {
  static double read(const YamlValue& v, const Location& at) { return readNumber(v, at); }
  static std::string write(double x) { return formatNumber(x); }
};

template <>
struct Codec<int> {
  static int read(const YamlValue& v, const Location& at) { return readInt(v, at); }
  static std::string write(int x) { return std::to_string(x); }
};

template <>
struct Codec<std::uint64_t> {
  static std::uint64_t read(const YamlValue& v, const Location& at) { return readUnsigned(v, at); }
  static std::string write(std::uint64_t x) { return std::to_string(x); }
};

template <>
struct Codec<bool> {
  static bool read(const YamlValue& v, const Location& at) { return readBool(v, at); }
  static std::string write(bool x) { return x ? "true" : "false"; }
};

template <>
struct Codec<std::string> {
  static std::string read(const YamlValue& v, const Location& at) { return readString(v, at); }
  static std::string write(const std::string& x) { return quoteString(x); }
};

template <>
struct Codec<std::array<int, 2>> {
  static std::array<int, 2> read(const YamlValue& v, const Location& at) {
    const std::vector<int> values = readInts(v, at, 2, "[width, height]");
    return {values[0], values[1]};
  }
  static std::string write(const std::array<int, 2>& x) {
    return "[" + std::to_string(x[0]) + ", " + std::to_string(x[1]) + "]";
  }
};

/// phi in degrees such that `degrees * kDegToRad == phi` exactly, with the shortest text.
std::string degreesText(double phi) {
  if (phi == 0.0) return "0";  // nextafter() steps from -0 straight to the smallest denormal
  const double guess = phi / common::kDegToRad;
  std::string best;
  double candidate = guess;
  for (int step = 0; step < 4; ++step) candidate = std::nextafter(candidate, -HUGE_VAL);
  for (int step = 0; step < 9; ++step, candidate = std::nextafter(candidate, HUGE_VAL)) {
    if (candidate * common::kDegToRad != phi) continue;
    const std::string text = formatNumber(candidate);
    if (best.empty() || text.size() < best.size()) best = text;
  }
  return best.empty() ? formatNumber(guess) : best;
}

/// `robot.initial_pose`: [x_m, z_m, phi_deg] in YAML, radians in the struct.
template <>
struct Codec<geometry::Pose2> {
  static geometry::Pose2 read(const YamlValue& v, const Location& at) {
    const std::vector<double> values = readNumbers(v, at, 3, "[x_m, z_m, phi_deg]");
    return geometry::Pose2{values[0], values[1], values[2] * common::kDegToRad};
  }
  static std::string write(const geometry::Pose2& p) {
    return "[" + formatNumber(p.x) + ", " + formatNumber(p.z) + ", " + degreesText(p.phi) + "]";
  }
};

template <class E>
struct Codec<E, std::enable_if_t<std::is_enum_v<E>>> {
  static E read(const YamlValue& v, const Location& at) {
    const auto names = enumNames(E{});
    std::vector<std::string> texts;
    for (const auto& entry : names) texts.push_back(entry.first);
    return names[readChoice(v, at, texts)].second;
  }
  static std::string write(E e) {
    for (const auto& entry : enumNames(E{})) {
      if (entry.second == e) return entry.first;
    }
    return "invalid";
  }
};

/// `a|b|c` of \p names, for descriptions.
std::string choices(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : "|") + name;
  return text;
}

/// `a|b|c` of the names of enum E, for descriptions.
template <class E>
std::string choices() {
  std::vector<std::string> names;
  for (const auto& entry : enumNames(E{})) names.push_back(entry.first);
  return choices(names);
}

// ---------------------------------------------------------------------------
// The key table.

struct KeyDef {
  std::string name;
  std::string unit;
  std::string description;
  std::function<void(Scenario&, const YamlValue&, const Location&)> read;
  std::function<std::string(const Scenario&)> write;
  std::string default_doc;  ///< overrides the written default in the docs, if not empty
  /// Whether \p member (an address inside \p s, ConfigError::member()) lies in this key's member.
  std::function<bool(const Scenario& s, const void* member)> holds;
};

/// One key. \p access maps a (const or not) Scenario to a reference to the field,
/// e.g. `[](auto& s) -> auto& { return s.controller.smc.kc; }`; the field's type picks the codec.
template <class Access>
KeyDef key(std::string name, Access access, std::string unit, std::string description,
           std::string default_doc = "") {
  using T = std::decay_t<decltype(access(std::declval<Scenario&>()))>;
  KeyDef def;
  def.name = std::move(name);
  def.unit = std::move(unit);
  def.description = std::move(description);
  def.read = [access](Scenario& s, const YamlValue& v, const Location& at) { access(s) = Codec<T>::read(v, at); };
  def.write = [access](const Scenario& s) { return Codec<T>::write(access(s)); };
  def.default_doc = std::move(default_doc);
  def.holds = [access](const Scenario& s, const void* member) {
    const char* first = reinterpret_cast<const char*>(&access(s));
    const char* at = static_cast<const char*>(member);
    return std::less_equal<const char*>()(first, at) && std::less<const char*>()(at, first + sizeof(T));
  };
  return def;
}

/// A key in degrees whose member holds radians (e.g. `controller.fov_reverse_bearing_deg`).
template <class Access>
KeyDef degreesKey(std::string name, Access access, std::string description) {
  KeyDef def = key(std::move(name), access, "deg", std::move(description));
  def.read = [access](Scenario& s, const YamlValue& v, const Location& at) {
    access(s) = readNumber(v, at) * common::kDegToRad;
  };
  def.write = [access](const Scenario& s) { return degreesText(access(s)); };
  return def;
}

using Source = sim::EpipolesConfig::Source;

/// `epipoles.estimator`: a std::string member (vision::EstimatorOptions::method) read as a choice among
/// the estimator registry's names (vision::estimatorNames()), so that an unknown name is refused where
/// it is written, like an enum's; written unquoted, like an enum.
template <class Access>
KeyDef estimatorKey(std::string name, Access access, std::string unit, std::string description) {
  std::string names;
  for (const std::string& n : vision::estimatorNames()) names += (names.empty() ? "" : "|") + n;
  KeyDef def = key(std::move(name), access, std::move(unit), std::move(description) + names);
  def.read = [access](Scenario& s, const YamlValue& v, const Location& at) {
    const std::vector<std::string> known = vision::estimatorNames();
    access(s) = known[readChoice(v, at, known)];
  };
  def.write = [access](const Scenario& s) { return access(s); };
  return def;
}
using Images = sim::OutputConfig::Images;
using Switching = control::Switching;
using Handover = sim::EpipolesConfig::Handover;
using ImageFormat = sim::OutputConfig::ImageFormat;
using Detector = vision::FeatureDetector;

/// Every scenario key, grouped by section (a section's keys must be contiguous).
std::vector<KeyDef> keyTable() {
  // clang-format off
  return {
    key("name", [](auto& s) -> auto& { return s.name; }, "-", "free text, for logs and the summary", "(the file's stem)"),
    key("scene", [](auto& s) -> auto& { return s.scene; }, "-", "scene file (landmarks, textured geometry), relative to the scenario file; empty: none"),

    key("robot.initial_pose", [](auto& s) -> auto& { return s.robot.initial_pose; }, "[m, m, deg]", "initial pose [x_m, z_m, phi_deg]; z < 0 (behind the target), |phi| < 90"),
    key("robot.max_v_mps", [](auto& s) -> auto& { return s.robot.limits.max_v; }, "m/s", "|v| saturation (actuator limit), > 0"),
    key("robot.max_w_radps", [](auto& s) -> auto& { return s.robot.limits.max_w; }, "rad/s", "|w| saturation (actuator limit), > 0"),
    key("robot.max_a_mps2", [](auto& s) -> auto& { return s.robot.limits.max_a; }, "m/s^2", "|dv/dt| limit of the drive, applied after the velocity saturation (README, Actuators); 0 = none, >= 0"),
    key("robot.max_alpha_radps2", [](auto& s) -> auto& { return s.robot.limits.max_alpha; }, "rad/s^2", "|dw/dt| limit of the drive, after the velocity saturation; 0 = none, >= 0"),
    key("robot.actuator_tau_s", [](auto& s) -> auto& { return s.robot.limits.tau; }, "s", "time constant of the drive's first-order lag, after the acceleration limit (exact discretisation); 0 = none, >= 0"),

    key("camera.focal_mm", [](auto& s) -> auto& { return s.camera.focal_mm; }, "mm", "true focal length; alpha_x = focal_mm / pixel_mm"),
    key("camera.pixel_mm", [](auto& s) -> auto& { return s.camera.pixel_mm; }, "mm", "true pixel size (square pixels)"),
    key("camera.image_size_px", [](auto& s) -> auto& { return s.camera.image_size_px; }, "[px, px]", "image [width, height]; principal point at the centre"),
    key("camera.noise_px", [](auto& s) -> auto& { return s.camera.noise.sigma_px; }, "px", "std. dev. of Gaussian noise on image points, >= 0"),
    key("camera.outlier_ratio", [](auto& s) -> auto& { return s.camera.noise.outlier_ratio; }, "1", "fraction of correspondences replaced by random image points, in [0, 1)"),
    key("camera.rate_hz", [](auto& s) -> auto& { return s.camera.rate_hz; }, "Hz", "camera frame rate; estimated epipoles are refreshed at this rate"),

    key("epipoles.source", [](auto& s) -> auto& { return s.epipoles.source; }, "-", "where the epipoles come from: " + choices<Source>() + " (analytic: eq. 5; estimated, the landmarks projected and matched by id; images, features detected in the rendered images and matched: README, Pixels in the loop)"),
    estimatorKey("epipoles.estimator", [](auto& s) -> auto& { return s.epipoles.estimator.method; }, "-", "estimator of estimated epipoles: "),
    key("epipoles.ransac_threshold_px", [](auto& s) -> auto& { return s.epipoles.estimator.ransac_threshold_px; }, "px", "inlier threshold of robust estimators (planar_ransac: Sampson distance), ~3 sigma, > 0"),
    key("epipoles.confidence", [](auto& s) -> auto& { return s.epipoles.estimator.confidence; }, "1", "RANSAC confidence, in (0, 1)"),
    key("epipoles.min_points", [](auto& s) -> auto& { return s.epipoles.estimator.min_points; }, "1", "fewer visible correspondences: the estimate is refused, >= 8"),
    key("epipoles.degenerate_frames_to_stop", [](auto& s) -> auto& { return s.epipoles.degenerate_frames_to_stop; }, "1", "this many consecutive degenerate frames (no parallax: goal reached) end the servo, law `stop`, >= 1"),
    key("epipoles.min_parallax_ratio", [](auto& s) -> auto& { return s.epipoles.estimator.min_parallax_ratio; }, "1", "an estimate is degenerate (refused) when a homography fits within this factor of F's residual, >= 1"),
    key("epipoles.min_parallax_px", [](auto& s) -> auto& { return s.epipoles.estimator.min_parallax_px; }, "px", "an estimate is degenerate (refused) when a homography fits within this RMS, >= 0"),
    key("epipoles.rotation_tolerance", [](auto& s) -> auto& { return s.epipoles.rotation_tolerance; }, "1", "a degenerate frame whose homography is within this of a rotation measures the heading (terminal rotation), > 0"),
    key("epipoles.max_sampson_rms_px", [](auto& s) -> auto& { return s.epipoles.estimator.max_sampson_rms_px; }, "px", "refuse an estimate whose inliers' RMS Sampson distance to F exceeds this (high_residual: outliers taken as inliers); noise sigma gives ~1.3 sigma; > 0"),
    key("epipoles.refit_threshold_px", [](auto& s) -> auto& { return s.epipoles.estimator.refit_threshold_px; }, "px", "robust F estimators (not planar_ransac): re-classify all points by Sampson distance (4x, 2x, 1x this), drop those behind a camera, re-fit F; ~3 sigma; 0 = off, >= 0"),
    key("epipoles.handover", [](auto& s) -> auto& { return s.epipoles.handover; }, "-", "near-goal hand-over of the measurement: " + choices<Handover>() + " (resection: epipoles from the current camera resected against the scene triangulated from the pair (initial, target); README, Near the goal)"),
    key("epipoles.handover_distance", [](auto& s) -> auto& { return s.epipoles.handover_distance; }, "1", "hand over when the resected distance to the target is below this many initial distances (or the epipolar estimate has no parallax); back above twice it; in (0, 1]"),
    key("epipoles.resection_threshold_px", [](auto& s) -> auto& { return s.epipoles.resection_threshold_px; }, "px", "resection inlier threshold on the reprojection error (3/4 of it: the reconstruction's Sampson distance); ~2-3 x 2 sigma at the goal; > 0"),
    key("epipoles.resection_growth_views", [](auto& s) -> auto& { return s.epipoles.resection_growth_views; }, "1", "grow the hand-over's scene: a landmark the pair (initial, target) did not reconstruct is triangulated from the target ray and this many rays of resected frames (each at least 0.02 rad from the target's), and added if it reprojects within epipoles.resection_threshold_px in every view; 0 = off; in [0, 16]"),
    key("epipoles.resection_refine_keyframes", [](auto& s) -> auto& { return s.epipoles.resection_refine_keyframes; }, "1", "bundle-adjust the hand-over's scene: a resected frame whose centre is farther than 0.2 x its distance to the target from C0 and every keyframe becomes one, and the keyframes, C0 and the points are refined together on the reprojection errors in every view (README, Near the goal); this many keyframes at most; 0 = off; in [0, 16]"),
    key("epipoles.resection_max_rms_px", [](auto& s) -> auto& { return s.epipoles.resection_max_rms_px; }, "px", "refuse a resection whose inliers' RMS reprojection error exceeds this (sigma gives ~2 sigma at the goal), > 0"),
    key("epipoles.filter_tau_s", [](auto& s) -> auto& { return s.epipoles.filter_tau_s; }, "s", "time constant of the first-order low-pass filter of the measured epipoles' bearings atan(e / alpha_x), at each accepted frame (README, Filtering the epipoles); 0: off; >= 0"),

    key("controller.type", [](auto& s) -> auto& { return s.controller.type; }, "-", "the controller, by its name in the registry (sim/controllers.cpp): epipolar_smc, the commuted sliding-mode servo of the paper; pbvs, the position-based baseline (polar law on the relative pose); ibvs, the image-based baseline (vpServo on the matched points; needs a scene); two_step, the two-step epipolar servo of Mariottini et al. 2007 (needs a scene)"),
    key("controller.focal_mm", [](auto& s) -> auto& { return s.controller.focal_mm; }, "mm", "focal length the controller believes; alpha_x,e = focal_mm / camera.pixel_mm"),
    key("controller.d_m", [](auto& s) -> auto& { return s.controller.smc.d; }, "m", "distance to the target the controller believes (d_e in (9)), > 0"),
    key("controller.T_s", [](auto& s) -> auto& { return s.controller.smc.T; }, "s", "time to drive the epipoles to zero, T in (18), > 0"),
    key("controller.Th_rad", [](auto& s) -> auto& { return s.controller.smc.Th; }, "rad", "switching threshold T_h of Proposition 1, in (0, pi/2)"),
    key("controller.kc", [](auto& s) -> auto& { return s.controller.smc.kc; }, "1/s", "pole-placement gain k_c of (13), > 0"),
    key("controller.kt", [](auto& s) -> auto& { return s.controller.smc.kt; }, "1/s", "pole-placement gain k_t of (13), > 0"),
    key("controller.kc_sm", [](auto& s) -> auto& { return s.controller.smc.kc_sm; }, "px/s", "switching gain k_c^sm of (12), > 0"),
    key("controller.kt_sm", [](auto& s) -> auto& { return s.controller.smc.kt_sm; }, "px/s", "switching gain k_t^sm of (12), > 0"),
    key("controller.M", [](auto& s) -> auto& { return s.controller.smc.M; }, "m/s", "bounded-law translational gain M of (15), > 0"),
    key("controller.N", [](auto& s) -> auto& { return s.controller.smc.N; }, "rad/s", "bounded-law angular gain N of (15), > 0"),
    key("controller.singular_ecx_px", [](auto& s) -> auto& { return s.controller.smc.singular_amplitude; }, "px", "amplitude of e_cx^d(0) when starting within T_h of the singularity, >= 0"),
    key("controller.boundary_layer_px", [](auto& s) -> auto& { return s.controller.smc.boundary_layer; }, "px", "minimum boundary-layer width Phi_0 of the terminal phase's rotation, >= 0"),
    key("controller.depth_correction", [](auto& s) -> auto& { return s.controller.smc.depth_correction; }, "-", "step 2: after step 1, correct the depth with the epipole of the pair (initial, current) (README, The method)"),
    key("controller.depth_M_mps", [](auto& s) -> auto& { return s.controller.smc.Mz; }, "m/s", "step-2 translational gain M_z, > 0"),
    key("controller.depth_boundary_layer_m", [](auto& s) -> auto& { return s.controller.smc.depth_boundary_layer; }, "m", "step 2's boundary layer delta_z, as a depth error (at the believed d): Phi_z = |b_z| delta_z, > 0"),
    key("controller.depth_min_bearing_rad", [](auto& s) -> auto& { return s.controller.smc.depth_min_bearing; }, "rad", "depth unobservable (step 2 not started) when |atan(e_tx(0)/alpha_x)| is below this, in (0, pi/2)"),
    key("controller.switching", [](auto& s) -> auto& { return s.controller.smc.switching; }, "-", "function replacing sign() in (12), (15) and the terminal phase: " + choices<Switching>() + " (sign: the paper's laws; README, The method)"),
    key("controller.layer_margin", [](auto& s) -> auto& { return s.controller.smc.layer_margin; }, "1", "saturation, super_twisting: mismatch of the loop gain (true / believed) the boundary layers are sized for, >= 1"),
    key("controller.sta_L_pxps2", [](auto& s) -> auto& { return s.controller.smc.sta_L; }, "px/s^2", "super_twisting: bound L on the derivative of each channel's disturbance; lambda = 1.5 sqrt(L), W = 1.1 L, > 0"),
    key("controller.arrival_distance_m", [](auto& s) -> auto& { return s.controller.smc.arrival_distance; }, "m", "saturation, super_twisting: the terminal phase starts when the distance scheduled along the references (README, The method) falls below this, > 0"),
    key("controller.fov_aware", [](auto& s) -> auto& { return s.controller.smc.fov_aware; }, "-", "keep the scene in view: FOV-aware references and the FOV guard bound |e_cx| by camera.image_size_px[0] / 2 - fov_margin_px and the target's axis point by camera.image_size_px[0] / 2 - fov_axis_margin_px (README, Keeping the scene in view); false: the paper's references (18)"),
    key("controller.fov_margin_px", [](auto& s) -> auto& { return s.controller.smc.fov_margin; }, "px", "margin of the bound on |e_cx| from the image border, in [0, camera.image_size_px[0] / 2)"),
    key("controller.fov_ratio", [](auto& s) -> auto& { return s.controller.smc.fov_ratio; }, "1", "FOV-aware references: |e^d_cx| ~ fov_ratio |e^d_tx| below the cap, > 0"),
    key("controller.fov_reference_fraction", [](auto& s) -> auto& { return s.controller.smc.fov_reference_fraction; }, "1", "FOV-aware references stay within this fraction of both bounds (|e_cx| and the axis point), in (0, 1]"),
    key("controller.fov_axis_margin_px", [](auto& s) -> auto& { return s.controller.smc.fov_axis_margin; }, "px", "margin of the bound on the image of the target's axis point at the robot's distance (the scene's direction), in [0, camera.image_size_px[0] / 2)"),
    degreesKey("controller.fov_reverse_bearing_deg", [](auto& s) -> auto& { return s.controller.smc.fov_reverse_bearing; }, "FOV-aware: a start whose bearing |atan(e_tx(0)/alpha_x)| exceeds this first drives backwards, scene centred, in (0, 90)"),
    degreesKey("controller.fov_switch_bearing_deg", [](auto& s) -> auto& { return s.controller.smc.fov_switch_bearing; }, "FOV-aware: ... until the bearing of the reference e^d_tx reaches this, in (0, fov_reverse_bearing_deg)"),
    key("controller.pbvs_k_rho", [](auto& s) -> auto& { return s.controller.pbvs.k_rho; }, "1/s", "pbvs: distance gain k_rho of v = k_rho rho, > 0"),
    key("controller.pbvs_k_alpha", [](auto& s) -> auto& { return s.controller.pbvs.k_alpha; }, "1/s", "pbvs: bearing gain k_alpha of w = k_alpha alpha + k_beta beta, > pbvs_k_rho"),
    key("controller.pbvs_k_beta", [](auto& s) -> auto& { return s.controller.pbvs.k_beta; }, "1/s", "pbvs: goal-orientation gain k_beta of w = k_alpha alpha + k_beta beta, < 0"),
    key("controller.ibvs_lambda_0", [](auto& s) -> auto& { return s.controller.ibvs.lambda_0; }, "1/s", "ibvs: adaptive gain lambda at zero error (vpAdaptiveGain), >= ibvs_lambda_inf"),
    key("controller.ibvs_lambda_inf", [](auto& s) -> auto& { return s.controller.ibvs.lambda_inf; }, "1/s", "ibvs: adaptive gain lambda at infinite error, > 0"),
    key("controller.ibvs_lambda_slope", [](auto& s) -> auto& { return s.controller.ibvs.lambda_slope; }, "1/s", "ibvs: slope of the adaptive gain at zero error, >= 0"),
    key("controller.ibvs_min_points", [](auto& s) -> auto& { return s.controller.ibvs.min_points; }, "1", "ibvs: fewer matched points with a target depth: hold (zero command), >= 3"),
    key("controller.two_step_v_mps", [](auto& s) -> auto& { return s.controller.two_step.v; }, "m/s", "two_step: |v| of step 1 (towards the target), > 0"),
    key("controller.two_step_lambda_t", [](auto& s) -> auto& { return s.controller.two_step.lambda_t; }, "1", "two_step: step 1's output reference e^r_cx = -lambda_t e_tx, > 0"),
    key("controller.two_step_kc", [](auto& s) -> auto& { return s.controller.two_step.kc; }, "1/s", "two_step: step 1's tracking gain of e_cx, > 0"),
    key("controller.two_step_tol_px", [](auto& s) -> auto& { return s.controller.two_step.tol_px; }, "px", "two_step: step 1 ends when |e_cx| and |e_tx| are within this, > 0"),
    key("controller.two_step_lambda_z", [](auto& s) -> auto& { return s.controller.two_step.lambda_z; }, "1/s", "two_step: step 2's gain of the translation on the image-point error, > 0"),
    key("controller.depth_lateral_distance_m", [](auto& s) -> auto& { return s.controller.smc.depth_lateral_distance; }, "m", "step 2 on the resected pose (epipoles.handover: resection): the heading aims at a point this far beyond the target on its axis, so the lateral error shrinks with the depth (README, Near the goal); >= 0, 0 = off"),

    key("sim.dt_s", [](auto& s) -> auto& { return s.sim.dt_s; }, "s", "control period, > 0 and <= sim.duration_s"),
    key("sim.duration_s", [](auto& s) -> auto& { return s.sim.duration_s; }, "s", "run length, > 0"),
    key("sim.seed", [](auto& s) -> auto& { return s.sim.seed; }, "-", "seed of all randomness in the run, a non-negative integer"),
    key("sim.converged_x_m", [](auto& s) -> auto& { return s.sim.converged_x_m; }, "m", "summary: converged if |x_final| <= this (and the phi and target conditions), > 0"),
    key("sim.converged_phi_deg", [](auto& s) -> auto& { return s.sim.converged_phi_deg; }, "deg", "summary: converged if |phi_final| <= this, > 0"),
    key("sim.passed_target_m", [](auto& s) -> auto& { return s.sim.passed_target_m; }, "m", "summary: passed_target if z ever exceeds this, >= 0"),
    key("sim.converged_z_m", [](auto& s) -> auto& { return s.sim.converged_z_m; }, "m", "summary outcome: `converged` if also |z_final| <= this, else `lateral_only` (README, summary.json keys), > 0"),
    key("sim.lost_after_s", [](auto& s) -> auto& { return s.sim.lost_after_s; }, "s", "summary outcome: `lost` if no valid measurement in the last this many seconds, > 0"),

    key("output.images", [](auto& s) -> auto& { return s.output.images; }, "-", "camera images to write: " + choices<Images>()),
    key("output.images_every_n", [](auto& s) -> auto& { return s.output.images_every_n; }, "1", "with every_n: one frame every N control periods, >= 1"),
    key("output.image_format", [](auto& s) -> auto& { return s.output.image_format; }, "-", "file format of images/*: " + choices<ImageFormat>() + " (png: lossless; jpg: JPEG quality 90, about 35 % smaller)"),
    key("output.video", [](auto& s) -> auto& { return s.output.video; }, "-", "with images on: also write video.mp4"),
    key("output.plots", [](auto& s) -> auto& { return s.output.plots; }, "-", "write per-run plots (gnuplot)"),

    key("faults.drop_probability", [](auto& s) -> auto& { return s.faults.drop_probability; }, "1", "probability that a camera frame is lost (the last measurement is kept), in [0, 1)"),
    key("faults.freeze_start_s", [](auto& s) -> auto& { return s.faults.freeze_start_s; }, "s", "the camera delivers the same image from this time, >= 0"),
    key("faults.freeze_duration_s", [](auto& s) -> auto& { return s.faults.freeze_duration_s; }, "s", "... for this long (0: never), >= 0"),
    key("faults.feature_loss_start_s", [](auto& s) -> auto& { return s.faults.feature_loss_start_s; }, "s", "most features vanish from this time (estimated source), >= 0"),
    key("faults.feature_loss_duration_s", [](auto& s) -> auto& { return s.faults.feature_loss_duration_s; }, "s", "... for this long (0: never), >= 0"),
    key("faults.feature_loss_fraction", [](auto& s) -> auto& { return s.faults.feature_loss_fraction; }, "1", "fraction of the correspondences that vanish during the loss, in [0, 1]"),
    key("faults.outlier_burst_start_s", [](auto& s) -> auto& { return s.faults.outlier_burst_start_s; }, "s", "a burst of outliers from this time (estimated source), >= 0"),
    key("faults.outlier_burst_duration_s", [](auto& s) -> auto& { return s.faults.outlier_burst_duration_s; }, "s", "... for this long (0: never), >= 0"),
    key("faults.outlier_burst_ratio", [](auto& s) -> auto& { return s.faults.outlier_burst_ratio; }, "1", "fraction of the correspondences replaced by random points during the burst, in [0, 1)"),
    key("faults.nan_at_s", [](auto& s) -> auto& { return s.faults.nan_at_s; }, "s", "the first frame at or after this time has e_cx = NaN; negative: never"),
    key("faults.period_jitter_s", [](auto& s) -> auto& { return s.faults.period_jitter_s; }, "s", "uniform jitter [-J, J) of each frame's due time; in [0, 0.5 / camera.rate_hz)"),

    key("features.detector", [](auto& s) -> auto& { return s.features.detector; }, "-", "epipoles.source: images: feature detector and descriptor (OpenCV): " + choices<Detector>() + " (README, Pixels in the loop)"),
    key("features.max_features", [](auto& s) -> auto& { return s.features.max_features; }, "1", "at most this many features per image, the strongest, >= 8"),
    key("features.ratio", [](auto& s) -> auto& { return s.features.ratio; }, "1", "Lowe's ratio test of the matches: nearest descriptor distance < ratio x the second nearest (then cross-checked), in (0, 1]"),
  };
  // clang-format on
}

// ---------------------------------------------------------------------------
// Loading.


/// Where a key got its value.
struct Origin {
  std::string file;
  int line = 0;
};

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.size() >= prefix.size() && text.compare(0, prefix.size(), prefix) == 0;
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

void forgetLines(YamlValue& value) {
  value.line = 0;
  for (auto& item : value.items) forgetLines(item);
  for (auto& entry : value.entries) {
    entry.key_line = 0;
    forgetLines(entry.value);
  }
}

/// Applies YAML maps to a Scenario through the key table, remembering where each key was set.
class ScenarioBuilder {
public:
  explicit ScenarioBuilder(std::vector<KeyDef> table) : table_(std::move(table)) {
    for (const auto& def : table_) {
      names_.push_back(def.name);
      for (auto dot = def.name.find('.'); dot != std::string::npos; dot = def.name.find('.', dot + 1)) {
        const std::string section = def.name.substr(0, dot);
        if (std::find(sections_.begin(), sections_.end(), section) == sections_.end()) sections_.push_back(section);
      }
    }
  }

  Scenario& scenario() { return scenario_; }
  const std::map<std::string, Origin>& origins() const { return origins_; }
  /// The key back at its default's provenance (absent from origins()), after the caller reset its value.
  void forget(const std::string& name) { origins_.erase(name); }

  /// Applies the map \p value found at \p where (the document root has an empty key).
  void apply(const YamlValue& value, const Location& where) {
    if (value.kind == YamlValue::Kind::Null) return;
    if (value.kind != YamlValue::Kind::Map) {
      fail(where, where.key.empty() ? "expected a map of scenario keys, got " + describe(value)
                                    : "expected a map of `" + where.key + ".*` keys, got " + describe(value));
    }
    for (const auto& entry : value.entries) {
      const Location at = where.child(entry.key, entry.key_line);
      if (const KeyDef* def = find(at.key)) {
        const auto previous = origins_.find(at.key);
        if (previous != origins_.end() && previous->second.file == at.file && !isOverrideOrigin(at.file)) {
          fail(at, "duplicate key (first given on line " + std::to_string(previous->second.line) + ")");
        }
        def->read(scenario_, entry.value, at);
        origins_[at.key] = Origin{at.file, at.line};
      } else if (isSection(at.key)) {
        apply(entry.value, at);
      } else {
        std::vector<std::string> candidates = names_;
        candidates.insert(candidates.end(), sections_.begin(), sections_.end());
        fail(at, unknownKeyMessage(at.key, candidates, childrenOf(where.key)));
      }
    }
  }

  /// Applies one `KEY=VALUE` override; its errors, and the keys it sets, are
  /// located at
  /// `--set KEY=VALUE` (overrideOrigin()).
  void applyOverride(const std::string& text) {
    const std::string origin = overrideOrigin(text);
    const auto equals = text.find('=');
    if (equals == std::string::npos) throw InputError(origin, 0, "", "expected KEY=VALUE");
    const std::string name = trim(text.substr(0, equals));
    if (name.empty()) throw InputError(origin, 0, "", "expected KEY=VALUE with a dotted key");
    try {
      YamlValue value = parseYamlString(text.substr(equals + 1), origin);
      forgetLines(value);
      YamlValue root;
      root.kind = YamlValue::Kind::Map;
      root.entries.push_back(YamlEntry{name, 0, std::move(value)});
      apply(root, Location{origin, "", 0});
    } catch (const InputError& e) {
      throw InputError(origin, 0, e.key().empty() ? name : e.key(), e.message());
    }
  }

private:
  const KeyDef* find(const std::string& name) const {
    for (const auto& def : table_) {
      if (def.name == name) return &def;
    }
    return nullptr;
  }

  bool isSection(const std::string& name) const {
    return std::find(sections_.begin(), sections_.end(), name) != sections_.end();
  }

  /// The names directly below \p parent, for "expected one of" messages.
  std::vector<std::string> childrenOf(const std::string& parent) const {
    std::vector<std::string> children;
    const std::string prefix = parent.empty() ? "" : parent + ".";
    for (const auto& def : table_) {
      if (!startsWith(def.name, prefix)) continue;
      const std::string rest = def.name.substr(prefix.size());
      const std::string child = rest.substr(0, rest.find('.'));
      if (std::find(children.begin(), children.end(), child) == children.end()) children.push_back(child);
    }
    return children;
  }

  std::vector<KeyDef> table_;
  std::vector<std::string> names_;
  std::vector<std::string> sections_;
  Scenario scenario_;
  std::map<std::string, Origin> origins_;
};

/// `--set epipoles.source=analytic` (or `images`) on a file that gives its estimated epipoles pixel
/// noise or outliers: the override chooses the measurement, and the file's noise, which that source
/// does not apply, is set to 0 with a note naming where the file gave it. Where the file alone, or
/// the overrides alone, set both (\p file_source: the source after the file), the contradiction stays
/// validate()'s error.
void dropNoiseOverriddenBySource(ScenarioBuilder& builder, sim::EpipolesConfig::Source file_source,
                                 std::vector<std::string>& notes) {
  Scenario& sc = builder.scenario();
  const auto source = builder.origins().find("epipoles.source");
  if (source == builder.origins().end() || !isOverrideOrigin(source->second.file)) return;
  if (sc.epipoles.source == sim::EpipolesConfig::Source::Estimated || sc.epipoles.source == file_source) return;
  const std::string source_name = Codec<sim::EpipolesConfig::Source>::write(sc.epipoles.source);
  const auto drop = [&](const char* key, double& value, const char* what) {
    const auto it = builder.origins().find(key);
    if (value == 0.0 || it == builder.origins().end() || isOverrideOrigin(it->second.file)) return;
    notes.push_back(it->second.file + ":" + std::to_string(it->second.line) + ": " + key + ": " + what + " " +
                    common::show(value) + " not applied: " + source->second.file + " (" + source_name +
                    " epipoles take no added image noise)");
    value = 0.0;
    builder.forget(key);
  };
  drop("camera.noise_px", sc.camera.noise.sigma_px, "pixel noise");
  drop("camera.outlier_ratio", sc.camera.noise.outlier_ratio, "outlier ratio");
}

}  // namespace

sim::Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  KeyOrigins origins;
  return loadScenario(path, overrides, origins);
}

sim::Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides, KeyOrigins& origins) {
  std::vector<std::string> notes;
  return loadScenario(path, overrides, origins, notes);
}

std::string scenarioKeyOf(const sim::Scenario& scenario, const ConfigError& error) {
  if (!error.key().empty() || error.member() == nullptr) return error.key().empty() ? error.name() : error.key();
  for (const auto& def : keyTable()) {
    if (def.holds(scenario, error.member())) return def.name;
  }
  return error.name();
}

InputError locateConfigError(const ConfigError& e, const std::string& path, const KeyOrigins& origins) {
  const auto it = origins.find(e.key());
  if (it != origins.end()) return InputError(it->second.file, it->second.line, e.key(), e.message());
  return InputError(path, 0, e.key(), e.message() + " (the default value; set `" + e.key() +
                                          "` in the file or with --set)");
}

sim::Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides, KeyOrigins& origins,
                           std::vector<std::string>& notes) {
  notes.clear();
  ScenarioBuilder builder(keyTable());
  Scenario& scenario = builder.scenario();
  scenario.name = fs::path(path).stem().string();

  const YamlValue document = parseYamlFile(path);
  builder.apply(document, Location{path, "", document.line});
  const auto sceneSetBy = [&]() -> const Origin* {
    const auto it = builder.origins().find("scene");
    return it == builder.origins().end() ? nullptr : &it->second;
  };
  if (sceneSetBy() != nullptr && !scenario.scene.empty()) {
    scenario.scene = resolvePath(scenario.scene, fs::path(path).parent_path().string());
  }

  const sim::EpipolesConfig::Source file_source = scenario.epipoles.source;
  for (const auto& text : overrides) builder.applyOverride(text);
  dropNoiseOverriddenBySource(builder, file_source, notes);
  const Origin* scene_origin = sceneSetBy();
  if (scene_origin != nullptr && isOverrideOrigin(scene_origin->file) && !scenario.scene.empty()) {
    scenario.scene = resolvePath(scenario.scene, fs::current_path().string());
  }
  if (!scenario.scene.empty()) {
    std::error_code ec;
    if (!fs::is_regular_file(scenario.scene, ec)) {
      const Origin where = scene_origin != nullptr ? *scene_origin : Origin{path, 0};
      throw InputError(where.file, where.line, "scene", "scene file not found: " + scenario.scene);
    }
  }

  origins.clear();
  for (const auto& [key, origin] : builder.origins()) origins[key] = KeyOrigin{origin.file, origin.line};
  try {
    scenario.validate();
  } catch (const ConfigError& e) {
    throw locateConfigError(ConfigError(scenarioKeyOf(scenario, e), e.message()), path, origins);
  }
  return scenario;
}

std::string resolvedScenarioYaml(const sim::Scenario& scenario) {
  std::string out =
      "# episervo scenario, resolved: every key with the value used, defaults included.\n"
      "# Units are in the key names and in the comments.\n";
  std::string section;
  for (const auto& def : keyTable()) {
    const auto dot = def.name.find('.');
    const std::string key_section = dot == std::string::npos ? "" : def.name.substr(0, dot);
    const std::string leaf = dot == std::string::npos ? def.name : def.name.substr(dot + 1);
    if (key_section != section) {
      section = key_section;
      if (!section.empty()) out += section + ":\n";
    }
    std::string line = (section.empty() ? "" : "  ") + leaf + ": " + def.write(scenario);
    if (line.size() < 38) line.resize(38, ' ');
    line += "  # ";
    if (def.unit != "-") line += (def.unit.front() == '[' ? def.unit : "[" + def.unit + "]") + " ";
    out += line + def.description + "\n";
  }
  return out;
}

void saveScenario(const sim::Scenario& scenario, const std::string& path) {
  writeTextFileAtomically(path, resolvedScenarioYaml(scenario));
}

std::vector<KeyDoc> scenarioKeyDocs() {
  const Scenario defaults;
  std::vector<KeyDoc> docs;
  for (const auto& def : keyTable()) {
    docs.push_back(KeyDoc{def.name, def.default_doc.empty() ? def.write(defaults) : def.default_doc, def.unit,
                          def.description});
  }
  return docs;
}

std::string scenarioKeysMarkdown() {
  std::string out = "| key | default | unit | meaning |\n|---|---|---|---|\n";
  for (const auto& doc : scenarioKeyDocs()) {
    std::string description = doc.description;
    for (std::size_t i = description.find('|'); i != std::string::npos; i = description.find('|', i + 2)) {
      description.replace(i, 1, "\\|");
    }
    const bool literal = doc.default_value.empty() || doc.default_value.front() != '(';
    const std::string value = literal ? "`" + doc.default_value + "`" : doc.default_value;
    out += "| `" + doc.name + "` | " + value + " | " + doc.unit + " | " + description + " |\n";
  }
  return out;
}

}  // namespace io
}  // namespace episervo
