#pragma once
/// \file log_csv.h
/// \brief log.csv: one row per control period (README, "Outputs"), written and read back.

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "episervo/sim/step_record.h"

namespace episervo {
namespace io {

/// The CSV columns of log.csv, in order (README, "Outputs").
const std::vector<std::string>& logColumns();

/// Writes log.csv, one row per StepRecord, header first. Numbers in the shortest text that
/// reads back exactly.
class LogWriter {
public:
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;
  void write(const sim::StepRecord& r);
  /// Flushes and closes; throws std::runtime_error on a write error.
  void close();

  /// The text of one number column's last value (write() formats a value only when it changed:
  /// the measurement's columns hold between camera frames, many others are constant).
  struct CachedNumber {
    std::uint64_t bits = 0;  ///< the double's bits (-0 and 0 differ, as their texts do)
    bool set = false;
    unsigned char length = 0;
    char text[32];
  };

private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<char> buffer_;
  std::vector<CachedNumber> numbers_;  ///< one per number column, in order (grown on the first row)
};

/// A log.csv read back, column by column.
class LogTable {
public:
  /// Reads \p path. \throws std::runtime_error naming the file when it cannot be read, has no
  /// header or no rows, or a row has fewer cells than the header.
  explicit LogTable(const std::string& path);

  std::size_t rows() const { return rows_; }
  bool has(const std::string& column) const { return index_.count(column) > 0; }
  /// The column as numbers (NaN for an empty or non-numeric cell; `inf`, `-inf`, `nan` as written).
  /// \throws std::runtime_error naming the file and the column when there is no such column.
  std::vector<double> numbers(const std::string& column) const;
  /// The column as text. \throws std::runtime_error as numbers() does.
  std::vector<std::string> texts(const std::string& column) const;

private:
  std::size_t column(const std::string& name) const;
  std::string path_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::vector<std::string>> cells_;  ///< per row
  std::size_t rows_ = 0;
};

}  // namespace io
}  // namespace episervo
