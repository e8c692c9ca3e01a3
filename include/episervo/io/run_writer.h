#pragma once
/// \file run_writer.h
/// \brief The files of a run: log.csv, summary.json, and the atomic output directory.

#include <cstdio>
#include <string>
#include <vector>

#include "episervo/sim/run_summary.h"
#include "episervo/sim/step_record.h"

namespace episervo {
namespace io {

/// A directory written atomically: everything goes into a temporary sibling
/// (`DIR.tmp-XXXXXX`), and commit() renames it to DIR (replacing an older DIR).
/// If commit() is never called, the destructor removes the temporary directory,
/// so a failed run leaves nothing half-written in DIR.
class AtomicOutputDir {
public:
  /// Creates the temporary directory; throws io::InputError (key `--out`) if the
  /// parent of `final_dir` cannot be created or written.
  explicit AtomicOutputDir(std::string final_dir);
  ~AtomicOutputDir();
  AtomicOutputDir(const AtomicOutputDir&) = delete;
  AtomicOutputDir& operator=(const AtomicOutputDir&) = delete;

  /// Path of a file inside the temporary directory.
  std::string file(const std::string& name) const;
  const std::string& tempPath() const { return temp_; }
  const std::string& finalPath() const { return final_; }
  /// Moves the temporary directory into place.
  void commit();

private:
  std::string final_;
  std::string temp_;
  bool committed_ = false;
};

/// The CSV columns of log.csv, in order (README, "Outputs").
const std::vector<std::string>& logColumns();

/// Writes log.csv, one row per StepRecord, header first.
class LogWriter {
public:
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;
  void write(const sim::StepRecord& r);
  /// Flushes and closes; throws std::runtime_error on a write error.
  void close();

private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<char> buffer_;
};

/// summary.json: the RunSummary plus the wall time of the run [s].
std::string summaryJson(const sim::RunSummary& s, double wall_time_s);
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace io
}  // namespace episervo
