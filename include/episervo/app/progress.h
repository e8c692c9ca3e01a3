#pragma once
/// \file progress.h
/// \brief The progress display of `episervo run` and `episervo sweep`, on stderr.

#include <chrono>
#include <cstddef>
#include <string>

namespace episervo {
namespace app {

/// On a terminal, one bar redrawn in place, at most 10 times a second (and always at the end),
/// cleared by finish(). When stderr is not a terminal: nothing, or (\p lines_otherwise) one line
/// per tenth of the work, `LABEL: DETAIL`.
class Progress {
public:
  /// \param enabled     false: nothing is ever printed
  /// \param label       printed before the bar and the lines ("" for none)
  /// \param total       units of work (steps, trials)
  /// \param done_before units already done when the display starts (a resumed sweep)
  Progress(bool enabled, std::string label, std::size_t total, bool lines_otherwise, std::size_t done_before = 0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// \p done units of \p total are done. \p detail(done) gives the text after the bar (or of
  /// the line); it is called only when something is printed.
  template <class Detail>
  void update(std::size_t done, Detail&& detail) {
    if (due(done)) draw(done, detail(done));
  }

  /// Units per second since the display started (those done before excluded).
  double rate(std::size_t done) const;
  /// Seconds left at that rate (negative when unknown).
  double secondsLeft(std::size_t done) const;

  /// Clears the bar (idempotent; the destructor calls it).
  void finish();

private:
  bool due(std::size_t done);
  void draw(std::size_t done, const std::string& detail);

  bool terminal_ = false, lines_ = false;
  std::string label_;
  std::size_t total_ = 0, done_before_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_{};
  int last_tenth_ = 0;
  std::size_t drawn_width_ = 0;
};

/// h:mm:ss or m:ss ("?" for a negative or non-finite time).
std::string durationText(double seconds);

}  // namespace app
}  // namespace episervo
