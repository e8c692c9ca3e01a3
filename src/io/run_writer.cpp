#include "episervo/io/run_writer.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include "episervo/io/yaml_strict.h"
#include "episervo/sim/faults.h"

namespace fs = std::filesystem;

namespace episervo {
namespace io {

namespace {
std::string randomSuffix() {
  std::random_device rd;
  static const char* digits = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string s;
  for (int i = 0; i < 8; ++i) s += digits[rd() % 36];
  return s;
}
}  // namespace

AtomicOutputDir::AtomicOutputDir(std::string final_dir) : final_(std::move(final_dir)) {
  std::error_code ec;
  fs::path final_path = fs::absolute(fs::path(final_)).lexically_normal();
  if (final_path.filename().empty()) final_path = final_path.parent_path();
  final_ = final_path.string();
  if (fs::exists(final_path, ec) && !fs::is_directory(final_path, ec))
    throw InputError("--out", 0, "--out", "'" + final_ + "' exists and is not a directory");
  fs::create_directories(final_path.parent_path(), ec);
  if (ec) throw InputError("--out", 0, "--out", "cannot create '" + final_path.parent_path().string() + "': " + ec.message());
  for (int attempt = 0; attempt < 16; ++attempt) {
    fs::path candidate = final_path.string() + ".tmp-" + randomSuffix();
    if (fs::create_directory(candidate, ec)) {
      temp_ = candidate.string();
      return;
    }
    if (ec) throw InputError("--out", 0, "--out", "cannot write in '" + final_path.parent_path().string() + "': " + ec.message());
  }
  throw InputError("--out", 0, "--out", "cannot create a temporary directory beside '" + final_ + "'");
}

AtomicOutputDir::~AtomicOutputDir() {
  if (!committed_ && !temp_.empty()) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

std::string AtomicOutputDir::file(const std::string& name) const { return (fs::path(temp_) / name).string(); }

void AtomicOutputDir::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(final_, ec)) {
    old = final_ + ".old-" + randomSuffix();
    fs::rename(final_, old, ec);
    if (ec) throw std::runtime_error("cannot replace '" + final_ + "': " + ec.message());
  }
  fs::rename(temp_, final_, ec);
  if (ec) throw std::runtime_error("cannot move '" + temp_ + "' to '" + final_ + "': " + ec.message());
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

const std::vector<std::string>& logColumns() {
  static const std::vector<std::string> columns = {
      "step", "t_s", "x_m", "z_m", "phi_rad", "ecx_px", "etx_px", "ecx_ref_px", "etx_ref_px",
      "v_mps", "w_radps", "law", "valid", "ecx_true_px", "etx_true_px", "ecx_ref_dot_pxps",
      "etx_ref_dot_pxps", "sc_px", "st_px", "psi_rad", "phi_minus_psi_rad", "v_cmd_mps", "w_cmd_radps",
      "frame", "points", "inliers", "sampson_rms_px", "parallax_ratio", "flags", "refusal",
      "faults", "fault",
      "servo_step", "ei_px", "eip_px", "ei_true_px", "eip_true_px", "sz_depth_px", "phi_hat_rad",
      "initial_valid", "initial_inliers", "initial_refusal", "v_drive_mps", "w_drive_radps"};
  return columns;
}

LogWriter::LogWriter(const std::string& path) : path_(path), buffer_(1 << 16) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot open '" + path + "' for writing");
  std::setvbuf(file_, buffer_.data(), _IOFBF, buffer_.size());
  const auto& cols = logColumns();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    std::fputs(cols[i].c_str(), file_);
    std::fputc(i + 1 < cols.size() ? ',' : '\n', file_);
  }
}

LogWriter::~LogWriter() {
  if (file_) std::fclose(file_);
}

namespace {
// Shortest decimal text that reads back to the same double.
inline char* put(char* p, char* end, double v) {
  if (!std::isfinite(v)) {
    const char* s = std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    while (*s) *p++ = *s++;
  } else {
    p = std::to_chars(p, end, v).ptr;
  }
  *p++ = ',';
  return p;
}
inline char* put(char* p, char* end, long v) {
  p = std::to_chars(p, end, v).ptr;
  *p++ = ',';
  return p;
}
inline char* put(char* p, const char* s) {
  while (*s) *p++ = *s++;
  *p++ = ',';
  return p;
}
}  // namespace

void LogWriter::write(const sim::StepRecord& r) {
  char line[2048];
  char* end = line + sizeof(line) - 32;
  char* p = line;
  p = put(p, end, r.step);
  p = put(p, end, r.t);
  p = put(p, end, r.pose.x);
  p = put(p, end, r.pose.z);
  p = put(p, end, r.pose.phi);
  p = put(p, end, r.measured.ecx);
  p = put(p, end, r.measured.etx);
  p = put(p, end, r.reference.ecx);
  p = put(p, end, r.reference.etx);
  p = put(p, end, r.applied.v);
  p = put(p, end, r.applied.w);
  p = put(p, control::toString(r.law));
  p = put(p, end, static_cast<long>(r.measurement_valid ? 1 : 0));
  p = put(p, end, r.analytic.ecx);
  p = put(p, end, r.analytic.etx);
  p = put(p, end, r.reference.ecx_dot);
  p = put(p, end, r.reference.etx_dot);
  p = put(p, end, r.sc);
  p = put(p, end, r.st);
  p = put(p, end, r.psi);
  p = put(p, end, r.phi_minus_psi);
  p = put(p, end, r.commanded.v);
  p = put(p, end, r.commanded.w);
  p = put(p, end, static_cast<long>(r.estimate.frame ? 1 : 0));
  p = put(p, end, static_cast<long>(r.estimate.points));
  p = put(p, end, static_cast<long>(r.estimate.inliers));
  p = put(p, end, r.estimate.sampson_rms_px);
  p = put(p, end, r.estimate.parallax_ratio);
  p = put(p, end, static_cast<long>(r.estimate.flags));
  p = put(p, r.estimate.refusal ? r.estimate.refusal : "");
  p = put(p, end, static_cast<long>(r.faults));
  p = put(p, sim::faultName(r.faults));
  const sim::ThirdViewRecord& tv = r.third_view;
  p = put(p, control::toString(tv.step));
  p = put(p, end, tv.measured.ei);
  p = put(p, end, tv.measured.eip);
  p = put(p, end, tv.analytic.ei);
  p = put(p, end, tv.analytic.eip);
  p = put(p, end, tv.sz);
  p = put(p, end, tv.phi_hat);
  p = put(p, end, static_cast<long>(tv.valid ? 1 : 0));
  p = put(p, end, static_cast<long>(tv.inliers));
  p = put(p, tv.refusal ? tv.refusal : "");
  p = put(p, end, r.drive.v);
  p = put(p, end, r.drive.w);
  p[-1] = '\n';
  std::fwrite(line, 1, static_cast<std::size_t>(p - line), file_);
}

void LogWriter::close() {
  if (!file_) return;
  const bool bad = std::ferror(file_) != 0;
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (bad || rc != 0) throw std::runtime_error("write error on '" + path_ + "'");
}

std::string summaryJson(const sim::RunSummary& s, double wall_time_s) {
  constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["converged"] = s.converged;
  j["final"] = {{"x_m", s.final_pose.x}, {"z_m", s.final_pose.z}, {"phi_deg", s.final_pose.phi * kRadToDeg}};
  j["mse_xi_c_px2"] = s.mse_xi_c_px2;
  j["mse_xi_t_px2"] = s.mse_xi_t_px2;
  j["max_abs_v_mps"] = s.max_abs_v_mps;
  j["max_abs_w_radps"] = s.max_abs_w_radps;
  j["max_abs_v_cmd_mps"] = s.max_abs_v_cmd_mps;
  j["max_abs_w_cmd_radps"] = s.max_abs_w_cmd_radps;
  j["reversals_v"] = s.applied_chattering.v.reversals;
  j["reversals_w"] = s.applied_chattering.w.reversals;
  j["total_variation_v_mps"] = s.applied_chattering.v.total_variation;
  j["total_variation_w_radps"] = s.applied_chattering.w.total_variation;
  j["reversals_v_cmd"] = s.commanded_chattering.v.reversals;
  j["reversals_w_cmd"] = s.commanded_chattering.w.reversals;
  j["total_variation_v_cmd_mps"] = s.commanded_chattering.v.total_variation;
  j["total_variation_w_cmd_radps"] = s.commanded_chattering.w.total_variation;
  j["bounded_law_fraction"] = s.bounded_law_fraction;
  j["law_switches"] = s.law_switches;
  j["hold_steps"] = s.hold_steps;
  j["crossed_singularity"] = s.crossed_singularity;
  j["passed_target"] = s.passed_target;
  j["max_z_m"] = s.max_z_m;
  j["steps"] = s.steps;
  j["simulated_time_s"] = s.simulated_time_s;
  j["depth_correction"] = s.depth_correction;
  j["depth_step_start_s"] = s.depth_step_start_s >= 0.0 ? nlohmann::ordered_json(s.depth_step_start_s) : nlohmann::ordered_json();
  j["wall_time_s"] = wall_time_s;
  j["real_time_factor"] = wall_time_s > 0.0 ? s.simulated_time_s / wall_time_s : 0.0;
  nlohmann::ordered_json faults;
  for (int i = 0; i < sim::kFaultKinds; ++i) faults[sim::faultKindName(i)] = s.faults.by_kind[i];
  faults["frozen_image_refused"] = s.faults.frozen_image_refused;
  j["faults"] = faults;
  return j.dump(2) + "\n";
}

void writeTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace io
}  // namespace episervo
