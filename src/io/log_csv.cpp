#include "episervo/io/log_csv.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "episervo/io/csv.h"
#include "episervo/sim/faults.h"

namespace episervo {
namespace io {

const std::vector<std::string>& logColumns() {
  static const std::vector<std::string> columns = {"step",
                                                   "t_s",
                                                   "x_m",
                                                   "z_m",
                                                   "phi_rad",
                                                   "ecx_px",
                                                   "etx_px",
                                                   "ecx_ref_px",
                                                   "etx_ref_px",
                                                   "v_mps",
                                                   "w_radps",
                                                   "law",
                                                   "valid",
                                                   "ecx_true_px",
                                                   "etx_true_px",
                                                   "ecx_ref_dot_pxps",
                                                   "etx_ref_dot_pxps",
                                                   "sc_px",
                                                   "st_px",
                                                   "psi_rad",
                                                   "phi_minus_psi_rad",
                                                   "v_cmd_mps",
                                                   "w_cmd_radps",
                                                   "frame",
                                                   "points",
                                                   "inliers",
                                                   "sampson_rms_px",
                                                   "parallax_ratio",
                                                   "flags",
                                                   "refusal",
                                                   "faults",
                                                   "fault",
                                                   "servo_step",
                                                   "ei_px",
                                                   "eip_px",
                                                   "ei_true_px",
                                                   "eip_true_px",
                                                   "sz_depth_px",
                                                   "phi_hat_rad",
                                                   "initial_valid",
                                                   "initial_inliers",
                                                   "initial_refusal",
                                                   "v_drive_mps",
                                                   "w_drive_radps",
                                                   "visible",
                                                   "handover",
                                                   "resection_inliers",
                                                   "resection_rms_px",
                                                   "resection_x",
                                                   "resection_z",
                                                   "resection_phi_rad",
                                                   "resection_refusal",
                                                   "held_s",
                                                   "true_inlier_share",
                                                   "features",
                                                   "matches",
                                                   "render_ms",
                                                   "detect_ms",
                                                   "match_ms",
                                                   "estimate_ms"};
  return columns;
}

LogWriter::LogWriter(const std::string& path) : path_(path), buffer_(1 << 16) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot open '" + path + "' for writing");
  std::setvbuf(file_, buffer_.data(), _IOFBF, buffer_.size());
  const auto& cols = logColumns();
  numbers_.reserve(cols.size());  // no allocation once the rows start
  for (std::size_t i = 0; i < cols.size(); ++i) {
    std::fputs(cols[i].c_str(), file_);
    std::fputc(i + 1 < cols.size() ? ',' : '\n', file_);
  }
}

LogWriter::~LogWriter() {
  if (file_) std::fclose(file_);
}

namespace {
/// The end of the row's buffer and the number columns' cached texts, the next one first.
struct Cursor {
  char* end;
  std::vector<LogWriter::CachedNumber>& numbers;
  std::size_t next = 0;
};
// Shortest decimal text that reads back to the same double; the column's last text again when
// its value has the same bits (to_chars is most of a row's cost: README, "Performance").
inline char* put(char* p, Cursor& out, double v) {
  if (out.next == out.numbers.size()) out.numbers.emplace_back();
  LogWriter::CachedNumber& c = out.numbers[out.next++];
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if (!c.set || c.bits != bits) {
    char* q = c.text;
    if (!std::isfinite(v)) {
      const char* s = std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
      while (*s) *q++ = *s++;
    } else {
      q = std::to_chars(q, c.text + sizeof c.text, v).ptr;
    }
    c.length = static_cast<unsigned char>(q - c.text);
    c.bits = bits;
    c.set = true;
  }
  std::memcpy(p, c.text, c.length);
  p += c.length;
  *p++ = ',';
  return p;
}
inline char* put(char* p, Cursor& out, long v) {
  p = std::to_chars(p, out.end, v).ptr;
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
  Cursor end{line + sizeof(line) - 32, numbers_};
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
  p = put(p, end, static_cast<long>(r.visible));
  const sim::HandoverRecord& h = r.handover;
  p = put(p, end, static_cast<long>(h.used ? 1 : 0));
  p = put(p, end, static_cast<long>(h.inliers));
  p = put(p, end, h.rms_px);
  p = put(p, end, h.pose.x);
  p = put(p, end, h.pose.z);
  p = put(p, end, h.pose.phi);
  p = put(p, h.refusal ? h.refusal : "");
  p = put(p, end, r.held_s);
  p = put(p, end, r.estimate.true_inlier_share);
  p = put(p, end, static_cast<long>(r.estimate.features));
  p = put(p, end, static_cast<long>(r.estimate.matches));
  p = put(p, end, r.estimate.render_ms);
  p = put(p, end, r.estimate.detect_ms);
  p = put(p, end, r.estimate.match_ms);
  p = put(p, end, r.estimate.estimate_ms);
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

LogTable::LogTable(const std::string& path) : path_(path) {
  std::vector<std::string> lines;
  if (!readCompleteLines(path, lines)) throw std::runtime_error("cannot read '" + path + "'");
  if (lines.empty()) throw std::runtime_error("'" + path + "' is empty");
  std::vector<std::string> header;
  parseCsvLine(lines[0], header);
  for (std::size_t i = 0; i < header.size(); ++i) index_[header[i]] = i;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    cells_.emplace_back();
    parseCsvLine(lines[i], cells_.back());
  }
  rows_ = cells_.size();
  if (rows_ == 0) throw std::runtime_error("'" + path + "' has a header but no rows");
}

std::size_t LogTable::column(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) throw std::runtime_error("'" + path_ + "' has no column '" + name + "'");
  for (std::size_t r = 0; r < rows_; ++r) {
    if (cells_[r].size() <= it->second)
      throw std::runtime_error("'" + path_ + "' row " + std::to_string(r + 1) + ": " +
                               std::to_string(cells_[r].size()) + " fields, expected at least " +
                               std::to_string(it->second + 1));
  }
  return it->second;
}

std::vector<double> LogTable::numbers(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> out;
  out.reserve(rows_);
  for (const auto& row : cells_) {
    const std::string& s = row[c];
    char* end = nullptr;
    const double v = s.empty() ? std::nan("") : std::strtod(s.c_str(), &end);
    out.push_back(!s.empty() && end == s.c_str() ? std::nan("") : v);
  }
  return out;
}

std::vector<std::string> LogTable::texts(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<std::string> out;
  out.reserve(rows_);
  for (const auto& row : cells_) out.push_back(row[c]);
  return out;
}

}  // namespace io
}  // namespace episervo
