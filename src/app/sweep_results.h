#pragma once
/// \file sweep_results.h
/// \brief A sweep's output directory (app/sweep_command.h): sweep.json, the rows of trials.csv
///        (and of trials.partial.csv while it runs), timing.csv and summary.json. Shared by
///        `episervo sweep` and `episervo merge`.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "episervo/app/sweep_trial.h"

namespace episervo {
namespace app {

constexpr const char* kSweepJson = "sweep.json";
constexpr const char* kTrialsCsv = "trials.csv";
constexpr const char* kTimingCsv = "timing.csv";
constexpr const char* kSummaryJson = "summary.json";
constexpr const char* kPartialCsv = "trials.partial.csv";

/// The sweep's definition as sweep.json holds it (the resume check and `merge` compare it).
nlohmann::ordered_json definitionJson(const io::SweepDefinition& s);
/// The definition back from sweep.json (\p file names it in errors). \throws io::InputError.
io::SweepDefinition definitionFromJson(const nlohmann::ordered_json& j, const std::string& file);
/// The text of sweep.json: the definition and the shard.
std::string sweepFileText(const io::SweepDefinition& s, const SweepShard& shard);

/// What DIR/sweep.json says.
struct SweepDirInfo {
  nlohmann::ordered_json definition;
  SweepShard shard;
};
/// Reads DIR/sweep.json; false if there is none. \throws io::InputError if it is malformed.
bool readSweepFile(const std::string& dir, SweepDirInfo& info);

/// One trial's row.
struct Row {
  std::vector<std::string> cells;  ///< the trials.csv cells
  std::string wall;                ///< wall time [s], "" if unknown
};
using Rows = std::map<std::uint64_t, Row>;

/// The header of trials.csv, without its newline.
std::string headerLine(const std::vector<std::string>& columns);
/// The rows in \p dir: trials.csv (+ timing.csv), then trials.partial.csv for trials not in it
/// (a malformed partial line, cut by an interruption, is dropped: the trial runs again).
/// \throws io::InputError if trials.csv or the partial file holds another sweep's columns.
void readRows(const std::string& dir, const std::vector<std::string>& columns, Rows& rows);
/// Writes trials.csv, timing.csv and summary.json of \p rows into \p dir (each atomically).
void writeResults(const std::string& dir, const io::SweepDefinition& s, const SweepShard& shard, const Rows& rows);
/// Rows whose trial met the success criterion.
std::uint64_t countSuccesses(const io::SweepDefinition& s, const Rows& rows);

/// Trials per outcome (sim::kOutcomes, in that order; the `outcome` column of trials.csv).
std::vector<std::pair<std::string, std::uint64_t>> countOutcomes(const io::SweepDefinition& s, const Rows& rows);

/// `4 converged, 2 lateral_only`: the outcomes that occurred, for the console line.
std::string outcomesText(const io::SweepDefinition& s, const Rows& rows);
/// The nearest-rank percentile of \p sorted (ascending, not empty): the smallest value with at least
/// \p percent % of the values at or below it.
double nearestRank(const std::vector<double>& sorted, double percent);

/// `12.5%`.
std::string percentText(std::uint64_t part, std::uint64_t whole);

}  // namespace app
}  // namespace episervo
