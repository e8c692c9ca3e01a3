/// \file sweep_results.cpp
/// \brief A sweep's output directory: sweep.json, trials.csv, timing.csv, summary.json.

#include "sweep_results.h"

#include "episervo/sim/run_summary.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "episervo/io/csv.h"
#include "episervo/io/files.h"

namespace fs = std::filesystem;

namespace episervo {
namespace app {

namespace {

using Json = nlohmann::ordered_json;
constexpr int kFormat = 1;

bool parseId(const std::string& s, std::uint64_t& id) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), id);
  return ec == std::errc() && ptr == s.data() + s.size() && !s.empty();
}

double parseDouble(const std::string& s) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size())
    throw std::runtime_error("not a number in trials.csv: `" + s + "`");
  return v;
}

struct Percentiles {
  bool any = false;
  double p50 = 0, p90 = 0, p99 = 0, max = 0;
};

/// Nearest-rank percentiles (the smallest value with at least p% of the values at or below it).
Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  const auto rank = [&](double q) { return nearestRank(v, q); };
  p.any = true;
  p.p50 = rank(50);
  p.p90 = rank(90);
  p.p99 = rank(99);
  p.max = v.back();
  return p;
}

Json percentilesJson(const Percentiles& p) {
  if (!p.any) return nullptr;
  return Json{{"p50", p.p50}, {"p90", p.p90}, {"p99", p.p99}, {"max", p.max}};
}

/// What summary.json says about the rows.
struct RowStatistics {
  std::uint64_t successes = 0, errors = 0;
  std::vector<double> abs_x, abs_z, abs_phi;
  Json failed_ids = Json::array();
  Json failed = Json::array();
};

RowStatistics rowStatistics(const io::SweepDefinition& s, const Rows& rows) {
  const std::vector<std::string> columns = sweepColumns(s);
  const std::size_t conv = 2 + sweepValueColumns(s).size();
  const std::size_t fx = conv + 1, fz = conv + 2, fphi = conv + 3, err = columns.size() - 1;
  RowStatistics st;
  for (const auto& [id, row] : rows) {
    const auto& c = row.cells;
    const bool ok = c[conv] == "true";
    const bool ran = c[err].empty();
    if (ok) ++st.successes;
    if (!ran) ++st.errors;
    if (ran) {
      st.abs_x.push_back(std::fabs(parseDouble(c[fx])));
      st.abs_z.push_back(std::fabs(parseDouble(c[fz])));
      st.abs_phi.push_back(std::fabs(parseDouble(c[fphi])));
    }
    if (ok) continue;
    st.failed_ids.push_back(id);
    Json f;
    f["id"] = id;
    if (ran) {
      f["final"] = {{"x_m", parseDouble(c[fx])}, {"z_m", parseDouble(c[fz])}, {"phi_deg", parseDouble(c[fphi])}};
    } else {
      f["error"] = c[err];
    }
    f["command"] = rerunCommand(s, drawTrial(s, id));
    st.failed.push_back(f);
  }
  return st;
}

std::string summaryText(const io::SweepDefinition& s, const SweepShard& shard, const Rows& rows) {
  const RowStatistics st = rowStatistics(s, rows);
  Json j;
  j["sweep"] = s.name;
  j["base"] = s.base;
  j["seed"] = s.seed;
  j["shard"] = shardText(shard);
  j["sweep_trials"] = s.trials;
  j["trials"] = rows.size();
  Json criteria = {{"max_abs_x_m", s.success.max_abs_x_m}, {"max_abs_phi_deg", s.success.max_abs_phi_deg}};
  if (s.success.max_abs_z_m) criteria["max_abs_z_m"] = *s.success.max_abs_z_m;
  j["success"] = criteria;
  j["successes"] = st.successes;
  j["success_rate"] = rows.empty() ? 0.0 : static_cast<double>(st.successes) / static_cast<double>(rows.size());
  j["errors"] = st.errors;
  Json outcomes = Json::object();
  for (const auto& [name, n] : countOutcomes(s, rows)) outcomes[name] = n;
  j["outcomes"] = outcomes;
  j["percentiles"] = {{"method", "nearest rank, over the trials that ran"},
                      {"abs_final_x_m", percentilesJson(percentiles(st.abs_x))},
                      {"abs_final_phi_deg", percentilesJson(percentiles(st.abs_phi))},
                      {"abs_final_z_m", percentilesJson(percentiles(st.abs_z))}};
  j["failed_ids"] = st.failed_ids;
  j["failed"] = st.failed;
  return j.dump(2) + "\n";
}

}  // namespace

double nearestRank(const std::vector<double>& sorted, double percent) {
  const double r = std::ceil(percent / 100.0 * static_cast<double>(sorted.size()));
  const std::size_t i = r < 1.0 ? 0 : static_cast<std::size_t>(r) - 1;
  return sorted[std::min(i, sorted.size() - 1)];
}

Json definitionJson(const io::SweepDefinition& s) {
  Json j;
  j["format"] = kFormat;
  j["name"] = s.name;
  j["base"] = s.base;
  j["base_hash"] = s.base_hash;
  j["trials"] = s.trials;
  j["seed"] = s.seed;
  Json vary = Json::array();
  for (const auto& v : s.vary) {
    Json e;
    e["key"] = v.key;
    if (v.distribution == io::SweepVariable::Distribution::Uniform) {
      e["uniform"] = {{"lo", v.lo}, {"hi", v.hi}};
    } else {
      e["choice"] = v.choices;
      if (v.pose) e["pose_choices"] = v.pose_choices;
    }
    vary.push_back(e);
  }
  j["vary"] = vary;
  Json set = Json::array();
  for (const auto& x : s.set) set.push_back({{"key", x.key}, {"value", x.value}});
  j["set"] = set;
  Json success = {{"max_abs_x_m", s.success.max_abs_x_m}, {"max_abs_phi_deg", s.success.max_abs_phi_deg}};
  if (s.success.max_abs_z_m) success["max_abs_z_m"] = *s.success.max_abs_z_m;
  j["success"] = success;
  return j;
}

io::SweepDefinition definitionFromJson(const Json& j, const std::string& file) {
  if (!j.is_object() || j.value("format", 0) != kFormat) {
    throw io::InputError(file, 0, "format", "not an episervo sweep.json of format " + std::to_string(kFormat));
  }
  try {
    io::SweepDefinition s;
    s.file = file;
    s.name = j.at("name").get<std::string>();
    s.base = j.at("base").get<std::string>();
    s.base_hash = j.at("base_hash").get<std::string>();
    s.trials = j.at("trials").get<std::uint64_t>();
    s.seed = j.at("seed").get<std::uint64_t>();
    for (const auto& e : j.at("vary")) {
      io::SweepVariable v;
      v.key = e.at("key").get<std::string>();
      v.pose = v.key == "robot.initial_pose";
      if (e.contains("uniform")) {
        v.distribution = io::SweepVariable::Distribution::Uniform;
        v.lo = e.at("uniform").at("lo").get<std::vector<double>>();
        v.hi = e.at("uniform").at("hi").get<std::vector<double>>();
      } else {
        v.distribution = io::SweepVariable::Distribution::Choice;
        v.choices = e.at("choice").get<std::vector<std::string>>();
        if (v.pose) v.pose_choices = e.at("pose_choices").get<std::vector<std::vector<double>>>();
      }
      s.vary.push_back(v);
    }
    for (const auto& e : j.at("set")) s.set.push_back(io::SweepSetting{e.at("key"), e.at("value"), 0});
    const Json& c = j.at("success");
    s.success.max_abs_x_m = c.at("max_abs_x_m").get<double>();
    s.success.max_abs_phi_deg = c.at("max_abs_phi_deg").get<double>();
    if (c.contains("max_abs_z_m")) s.success.max_abs_z_m = c.at("max_abs_z_m").get<double>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(file, 0, "", std::string("malformed sweep.json: ") + e.what());
  }
}

std::string sweepFileText(const io::SweepDefinition& s, const SweepShard& shard) {
  Json j;
  j["sweep"] = definitionJson(s);
  j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  return j.dump(2) + "\n";
}

bool readSweepFile(const std::string& dir_text, SweepDirInfo& info) {
  const fs::path dir(dir_text);
  const fs::path path = dir / kSweepJson;
  std::ifstream in(path);
  if (!in) return false;
  try {
    const Json j = Json::parse(in);
    info.definition = j.at("sweep");
    info.shard.index = j.at("shard").at("index").get<std::uint64_t>();
    info.shard.count = j.at("shard").at("count").get<std::uint64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(path.string(), 0, "", std::string("malformed sweep.json: ") + e.what());
  }
  return true;
}

std::string headerLine(const std::vector<std::string>& columns) {
  std::string h = io::csvLine(columns);
  h.pop_back();
  return h;
}

void readRows(const std::string& dir_text, const std::vector<std::string>& columns, Rows& rows) {
  const fs::path dir(dir_text);
  std::vector<std::string> lines, cells;
  const std::string header = headerLine(columns);
  if (io::readCompleteLines((dir / kTrialsCsv).string(), lines)) {
    if (lines.empty() || lines[0] != header) {
      throw io::InputError((dir / kTrialsCsv).string(), 1, "", "its columns are not this sweep's");
    }
    for (std::size_t i = 1; i < lines.size(); ++i) {
      std::uint64_t id = 0;
      if (!io::parseCsvLine(lines[i], cells) || cells.size() != columns.size() || !parseId(cells[0], id)) {
        throw io::InputError((dir / kTrialsCsv).string(), static_cast<int>(i + 1), "", "malformed row");
      }
      rows[id] = Row{cells, ""};
    }
    if (io::readCompleteLines((dir / kTimingCsv).string(), lines)) {
      for (std::size_t i = 1; i < lines.size(); ++i) {
        std::uint64_t id = 0;
        if (io::parseCsvLine(lines[i], cells) && cells.size() == 2 && parseId(cells[0], id) && rows.count(id)) {
          rows[id].wall = cells[1];
        }
      }
    }
  }
  if (io::readCompleteLines((dir / kPartialCsv).string(), lines)) {
    if (lines.empty()) return;
    if (lines[0] != header + ",wall_time_s") {
      throw io::InputError((dir / kPartialCsv).string(), 1, "", "its columns are not this sweep's");
    }
    for (std::size_t i = 1; i < lines.size(); ++i) {
      std::uint64_t id = 0;
      // A malformed line (an interrupted write) is dropped: the trial runs again.
      if (!io::parseCsvLine(lines[i], cells) || cells.size() != columns.size() + 1 || !parseId(cells[0], id)) continue;
      if (rows.count(id)) continue;
      const std::string wall = cells.back();
      cells.pop_back();
      rows[id] = Row{cells, wall};
    }
  }
}

void writeResults(const std::string& dir_text, const io::SweepDefinition& s, const SweepShard& shard,
                  const Rows& rows) {
  const fs::path dir(dir_text);
  const std::vector<std::string> columns = sweepColumns(s);
  std::string trials = io::csvLine(columns), timing = "id,wall_time_s\n";
  for (const auto& [id, row] : rows) {
    trials += io::csvLine(row.cells);
    timing += std::to_string(id) + "," + row.wall + "\n";
  }
  io::writeTextFileAtomically((dir / kTrialsCsv).string(), trials);
  io::writeTextFileAtomically((dir / kTimingCsv).string(), timing);
  io::writeTextFileAtomically((dir / kSummaryJson).string(), summaryText(s, shard, rows));
}

std::string percentText(std::uint64_t part, std::uint64_t whole) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%",
                whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0);
  return buf;
}

std::vector<std::pair<std::string, std::uint64_t>> countOutcomes(const io::SweepDefinition& s, const Rows& rows) {
  const std::vector<std::string> columns = sweepColumns(s);
  const std::size_t column =
      static_cast<std::size_t>(std::find(columns.begin(), columns.end(), "outcome") - columns.begin());
  std::vector<std::pair<std::string, std::uint64_t>> counts;
  for (const char* o : sim::kOutcomes) counts.emplace_back(o, 0);
  for (const auto& [id, row] : rows)
    for (auto& [name, n] : counts) n += row.cells[column] == name ? 1 : 0;
  return counts;
}

std::string outcomesText(const io::SweepDefinition& s, const Rows& rows) {
  std::string text;
  for (const auto& [name, n] : countOutcomes(s, rows))
    if (n > 0) text += (text.empty() ? "" : ", ") + std::to_string(n) + " " + name;
  return text.empty() ? "no outcome" : text;
}

std::uint64_t countSuccesses(const io::SweepDefinition& s, const Rows& rows) {
  const std::size_t conv = 2 + sweepValueColumns(s).size();
  std::uint64_t n = 0;
  for (const auto& [id, row] : rows) n += row.cells[conv] == "true" ? 1 : 0;
  return n;
}

}  // namespace app
}  // namespace episervo
