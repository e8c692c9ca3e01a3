#include "episervo/app/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace episervo {
namespace app {

Progress::Progress(bool enabled, std::string label, std::size_t total, bool lines_otherwise, std::size_t done_before)
    : terminal_(enabled && isatty(STDERR_FILENO)),
      lines_(enabled && !terminal_ && lines_otherwise),
      label_(std::move(label)),
      total_(total),
      done_before_(done_before),
      start_(std::chrono::steady_clock::now()) {
  last_tenth_ = total_ ? static_cast<int>(10 * done_before_ / total_) : 10;
}

Progress::~Progress() { finish(); }

bool Progress::due(std::size_t done) {
  if (total_ == 0) return false;
  if (lines_) {
    const int tenth = static_cast<int>(10 * done / total_);
    if (tenth <= last_tenth_) return false;
    last_tenth_ = tenth;
    return true;
  }
  if (!terminal_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return false;
  last_draw_ = now;
  return true;
}

void Progress::draw(std::size_t done, const std::string& detail) {
  if (lines_) {
    std::fprintf(stderr, "%s: %s\n", label_.c_str(), detail.c_str());
    std::fflush(stderr);
    return;
  }
  const int width = 30;
  const int filled = static_cast<int>(width * std::min(done, total_) / total_);
  const std::string bar = std::string(static_cast<std::size_t>(filled), '#') + std::string(width - filled, ' ');
  const std::string text = (label_.empty() ? "" : label_ + " ") + "[" + bar + "] " + detail;
  std::fprintf(stderr, "\r%s%*s", text.c_str(),
               static_cast<int>(drawn_width_ > text.size() ? drawn_width_ - text.size() : 0), "");
  std::fflush(stderr);
  drawn_width_ = std::max(drawn_width_, text.size());
}

double Progress::rate(std::size_t done) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return elapsed > 0 && done >= done_before_ ? static_cast<double>(done - done_before_) / elapsed : 0.0;
}

double Progress::secondsLeft(std::size_t done) const {
  const double r = rate(done);
  return r > 0 && done <= total_ ? static_cast<double>(total_ - done) / r : -1.0;
}

void Progress::finish() {
  if (drawn_width_ == 0) return;
  std::fprintf(stderr, "\r%*s\r", static_cast<int>(drawn_width_), "");
  std::fflush(stderr);
  drawn_width_ = 0;
}

std::string durationText(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

}  // namespace app
}  // namespace episervo
