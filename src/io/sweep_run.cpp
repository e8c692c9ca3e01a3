/// \file sweep_run.cpp
/// \brief `episervo sweep` and `episervo merge`: the output directory, resume, worker
///        threads, progress, trials.csv / timing.csv / summary.json, and merging shards.

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "episervo/io/run_command.h"
#include "episervo/io/run_writer.h"
#include "episervo/io/sweep.h"
#include "episervo/sim/scenario.h"

namespace fs = std::filesystem;

namespace episervo {
namespace io {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kSweepJson = "sweep.json";
constexpr const char* kTrialsCsv = "trials.csv";
constexpr const char* kTimingCsv = "timing.csv";
constexpr const char* kSummaryJson = "summary.json";
constexpr const char* kPartialCsv = "trials.partial.csv";
constexpr int kFormat = 1;

// ---------------------------------------------------------------------------
// CSV.

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + csvCell(cells[i]);
  return line + "\n";
}

/// Splits one CSV line (without its newline); false if a quote is not closed.
bool parseCsvLine(const std::string& line, std::vector<std::string>& cells) {
  cells.clear();
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  if (quoted) return false;
  cells.push_back(cell);
  return true;
}

/// The complete lines of a file (a last line without its newline was cut by an
/// interruption and is dropped). Returns false if the file does not exist.
bool readLines(const fs::path& path, std::vector<std::string>& lines) {
  lines.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::size_t start = 0;
  for (std::size_t nl = text.find('\n'); nl != std::string::npos; nl = text.find('\n', start)) {
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return true;
}

bool parseId(const std::string& s, std::uint64_t& id) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), id);
  return ec == std::errc() && ptr == s.data() + s.size() && !s.empty();
}

double parseDouble(const std::string& s) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) throw std::runtime_error("not a number in trials.csv: `" + s + "`");
  return v;
}

void writeFileAtomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".tmp";
  writeTextFile(temporary.string(), text);
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw std::runtime_error("cannot write '" + path.string() + "'");
  }
}

// ---------------------------------------------------------------------------
// sweep.json: the definition, so that a resumed run and `merge` know what DIR holds.

Json definitionJson(const SweepDefinition& s) {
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
    if (v.distribution == SweepVariable::Distribution::Uniform) {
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

SweepDefinition definitionFromJson(const Json& j, const std::string& file) {
  if (!j.is_object() || j.value("format", 0) != kFormat) {
    throw InputError(file, 0, "format", "not an episervo sweep.json of format " + std::to_string(kFormat));
  }
  try {
    SweepDefinition s;
    s.file = file;
    s.name = j.at("name").get<std::string>();
    s.base = j.at("base").get<std::string>();
    s.base_hash = j.at("base_hash").get<std::string>();
    s.trials = j.at("trials").get<std::uint64_t>();
    s.seed = j.at("seed").get<std::uint64_t>();
    for (const auto& e : j.at("vary")) {
      SweepVariable v;
      v.key = e.at("key").get<std::string>();
      v.pose = v.key == "robot.initial_pose";
      if (e.contains("uniform")) {
        v.distribution = SweepVariable::Distribution::Uniform;
        v.lo = e.at("uniform").at("lo").get<std::vector<double>>();
        v.hi = e.at("uniform").at("hi").get<std::vector<double>>();
      } else {
        v.distribution = SweepVariable::Distribution::Choice;
        v.choices = e.at("choice").get<std::vector<std::string>>();
        if (v.pose) v.pose_choices = e.at("pose_choices").get<std::vector<std::vector<double>>>();
      }
      s.vary.push_back(v);
    }
    for (const auto& e : j.at("set")) s.set.push_back(SweepSetting{e.at("key"), e.at("value"), 0});
    const Json& c = j.at("success");
    s.success.max_abs_x_m = c.at("max_abs_x_m").get<double>();
    s.success.max_abs_phi_deg = c.at("max_abs_phi_deg").get<double>();
    if (c.contains("max_abs_z_m")) s.success.max_abs_z_m = c.at("max_abs_z_m").get<double>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, 0, "", std::string("malformed sweep.json: ") + e.what());
  }
}

std::string sweepFileText(const SweepDefinition& s, const SweepShard& shard) {
  Json j;
  j["sweep"] = definitionJson(s);
  j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  return j.dump(2) + "\n";
}

struct SweepDirInfo {
  Json definition;
  SweepShard shard;
};

/// Reads DIR/sweep.json; false if there is none.
bool readSweepFile(const fs::path& dir, SweepDirInfo& info) {
  const fs::path path = dir / kSweepJson;
  std::ifstream in(path);
  if (!in) return false;
  try {
    const Json j = Json::parse(in);
    info.definition = j.at("sweep");
    info.shard.index = j.at("shard").at("index").get<std::uint64_t>();
    info.shard.count = j.at("shard").at("count").get<std::uint64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), 0, "", std::string("malformed sweep.json: ") + e.what());
  }
  return true;
}

std::string shardText(const SweepShard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

// ---------------------------------------------------------------------------
// Rows.

struct Row {
  std::vector<std::string> cells;  ///< the trials.csv cells
  std::string wall;                ///< wall time [s], "" if unknown
};
using Rows = std::map<std::uint64_t, Row>;

std::string headerLine(const std::vector<std::string>& columns) {
  std::string h = csvLine(columns);
  h.pop_back();
  return h;
}

/// The rows in \p dir: trials.csv (+ timing.csv), then trials.partial.csv for trials not in it.
void readRows(const fs::path& dir, const std::vector<std::string>& columns, Rows& rows) {
  std::vector<std::string> lines, cells;
  const std::string header = headerLine(columns);
  if (readLines(dir / kTrialsCsv, lines)) {
    if (lines.empty() || lines[0] != header) {
      throw InputError((dir / kTrialsCsv).string(), 1, "", "its columns are not this sweep's");
    }
    for (std::size_t i = 1; i < lines.size(); ++i) {
      std::uint64_t id = 0;
      if (!parseCsvLine(lines[i], cells) || cells.size() != columns.size() || !parseId(cells[0], id)) {
        throw InputError((dir / kTrialsCsv).string(), static_cast<int>(i + 1), "", "malformed row");
      }
      rows[id] = Row{cells, ""};
    }
    if (readLines(dir / kTimingCsv, lines)) {
      for (std::size_t i = 1; i < lines.size(); ++i) {
        std::uint64_t id = 0;
        if (parseCsvLine(lines[i], cells) && cells.size() == 2 && parseId(cells[0], id) && rows.count(id)) {
          rows[id].wall = cells[1];
        }
      }
    }
  }
  if (readLines(dir / kPartialCsv, lines)) {
    if (lines.empty()) return;
    if (lines[0] != header + ",wall_time_s") {
      throw InputError((dir / kPartialCsv).string(), 1, "", "its columns are not this sweep's");
    }
    for (std::size_t i = 1; i < lines.size(); ++i) {
      std::uint64_t id = 0;
      // A malformed line (an interrupted write) is dropped: the trial runs again.
      if (!parseCsvLine(lines[i], cells) || cells.size() != columns.size() + 1 || !parseId(cells[0], id)) continue;
      if (rows.count(id)) continue;
      const std::string wall = cells.back();
      cells.pop_back();
      rows[id] = Row{cells, wall};
    }
  }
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
  const auto rank = [&](double q) {
    const double r = std::ceil(q / 100.0 * static_cast<double>(v.size()));
    const std::size_t i = r < 1.0 ? 0 : static_cast<std::size_t>(r) - 1;
    return v[std::min(i, v.size() - 1)];
  };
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

std::string summaryText(const SweepDefinition& s, const SweepShard& shard, const Rows& rows) {
  const std::vector<std::string> columns = sweepColumns(s);
  const std::size_t conv = 2 + sweepValueColumns(s).size();
  const std::size_t fx = conv + 1, fz = conv + 2, fphi = conv + 3, err = columns.size() - 1;

  std::uint64_t successes = 0, errors = 0;
  std::vector<double> ax, az, aphi;
  Json failed_ids = Json::array();
  Json failed = Json::array();
  for (const auto& [id, row] : rows) {
    const auto& c = row.cells;
    const bool ok = c[conv] == "true";
    const bool ran = c[err].empty();
    if (ok) ++successes;
    if (!ran) ++errors;
    if (ran) {
      ax.push_back(std::fabs(parseDouble(c[fx])));
      az.push_back(std::fabs(parseDouble(c[fz])));
      aphi.push_back(std::fabs(parseDouble(c[fphi])));
    }
    if (!ok) {
      failed_ids.push_back(id);
      Json f;
      f["id"] = id;
      if (ran) {
        f["final"] = {{"x_m", parseDouble(c[fx])}, {"z_m", parseDouble(c[fz])}, {"phi_deg", parseDouble(c[fphi])}};
      } else {
        f["error"] = c[err];
      }
      f["command"] = rerunCommand(s, drawTrial(s, id));
      failed.push_back(f);
    }
  }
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
  j["successes"] = successes;
  j["success_rate"] = rows.empty() ? 0.0 : static_cast<double>(successes) / static_cast<double>(rows.size());
  j["errors"] = errors;
  j["percentiles"] = {{"method", "nearest rank, over the trials that ran"},
                      {"abs_final_x_m", percentilesJson(percentiles(ax))},
                      {"abs_final_phi_deg", percentilesJson(percentiles(aphi))},
                      {"abs_final_z_m", percentilesJson(percentiles(az))}};
  j["failed_ids"] = failed_ids;
  j["failed"] = failed;
  return j.dump(2) + "\n";
}

/// Writes trials.csv, timing.csv and summary.json of \p rows into \p dir.
void writeResults(const fs::path& dir, const SweepDefinition& s, const SweepShard& shard, const Rows& rows) {
  const std::vector<std::string> columns = sweepColumns(s);
  std::string trials = csvLine(columns), timing = "id,wall_time_s\n";
  for (const auto& [id, row] : rows) {
    trials += csvLine(row.cells);
    timing += std::to_string(id) + "," + row.wall + "\n";
  }
  writeFileAtomically(dir / kTrialsCsv, trials);
  writeFileAtomically(dir / kTimingCsv, timing);
  writeFileAtomically(dir / kSummaryJson, summaryText(s, shard, rows));
}

std::vector<std::uint64_t> shardIds(const SweepDefinition& s, const SweepShard& shard) {
  std::vector<std::uint64_t> ids;
  for (std::uint64_t k = shard.index; k < s.trials; k += shard.count) ids.push_back(k);
  return ids;
}

// ---------------------------------------------------------------------------
// Progress.

std::string duration(double seconds) {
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

/// A bar on a terminal (redrawn at most 10 times a second), a plain line per 10% otherwise.
class SweepProgress {
public:
  SweepProgress(bool enabled, std::string name, std::size_t total, std::size_t already)
      : enabled_(enabled), terminal_(enabled && isatty(STDERR_FILENO)), name_(std::move(name)), total_(total),
        already_(already), start_(std::chrono::steady_clock::now()) {
    last_decile_ = total_ ? static_cast<int>(10 * already_ / total_) : 10;
  }

  /// \p done: trials of the shard with a row, including those done before this run.
  void update(std::size_t done) {
    if (!enabled_ || total_ == 0) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done - already_) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : -1.0;
    const int percent = static_cast<int>(100 * done / total_);
    if (terminal_) {
      if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
      last_draw_ = now;
      const int width = 30;
      const int filled = static_cast<int>(width * done / total_);
      std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu %3d%%  %.1f trials/s  ETA %s   ", name_.c_str(), filled,
                   "##############################", width - filled, "", done, total_, percent, rate,
                   duration(eta).c_str());
      std::fflush(stderr);
      drawn_ = true;
    } else {
      const int decile = static_cast<int>(10 * done / total_);
      if (decile <= last_decile_) return;
      last_decile_ = decile;
      std::fprintf(stderr, "%s: %zu/%zu trials (%d%%), %.1f trials/s, ETA %s\n", name_.c_str(), done, total_, percent,
                   rate, duration(eta).c_str());
      std::fflush(stderr);
    }
  }

  void finish() {
    if (terminal_ && drawn_) std::fprintf(stderr, "\n");
  }

private:
  bool enabled_, terminal_;
  std::string name_;
  std::size_t total_, already_;
  std::chrono::steady_clock::time_point start_, last_draw_{};
  int last_decile_ = 0;
  bool drawn_ = false;
};

/// An exclusive lock on DIR/.lock, so that two processes never write one directory.
class DirLock {
public:
  explicit DirLock(const fs::path& dir) {
    const std::string path = (dir / ".lock").string();
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR, 0644);
    if (fd_ < 0) throw InputError("--out", 0, "--out", "cannot write in '" + dir.string() + "'");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      fd_ = -1;
      throw std::runtime_error("another episervo sweep is writing '" + dir.string() + "'");
    }
  }
  ~DirLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

private:
  int fd_ = -1;
};

std::string trialDirName(std::uint64_t id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "trial-%06llu", static_cast<unsigned long long>(id));
  return buf;
}

std::string percentText(std::uint64_t part, std::uint64_t whole) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0);
  return buf;
}

std::uint64_t countSuccesses(const SweepDefinition& s, const Rows& rows) {
  const std::size_t conv = 2 + sweepValueColumns(s).size();
  std::uint64_t n = 0;
  for (const auto& [id, row] : rows) n += row.cells[conv] == "true" ? 1 : 0;
  return n;
}

}  // namespace

// ---------------------------------------------------------------------------

int runSweep(const SweepOptions& options, std::ostream& out, std::ostream& err) {
  return withExitStatus(err, [&]() -> int {
    const SweepDefinition sweep = loadSweep(options.sweep_path);
    SweepShard shard;
    if (!options.shard.empty()) {
      shard = parseShard(options.shard);
    } else if (const auto env = shardFromEnvironment()) {
      shard = *env;
    }
    unsigned jobs = options.jobs ? options.jobs : std::thread::hardware_concurrency();
    if (jobs == 0) jobs = 1;
    const std::string default_dir = shard.count == 1 ? sweep.name
                                                     : sweep.name + ".shard-" + std::to_string(shard.index) + "-of-" +
                                                           std::to_string(shard.count);
    const fs::path dir = options.out_dir.empty() ? fs::path("out") / default_dir : fs::path(options.out_dir);
    const std::vector<std::uint64_t> ids = shardIds(sweep, shard);
    const std::vector<std::string> columns = sweepColumns(sweep);

    if (options.check_only) {
      out << sweep.name << ": " << sweep.trials << " trials of " << sweep.base << ", seed " << sweep.seed << "; shard "
          << shardText(shard) << ": " << ids.size() << " trials -> " << dir.string() << "\n";
      out << "columns: " << headerLine(columns) << "\n";
      if (sweep.trials > 0) out << "trial 0: " << rerunCommand(sweep, drawTrial(sweep, 0)) << "\n";
      return kExitOk;
    }

    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
      throw InputError("--out", 0, "--out", "'" + dir.string() + "' exists and is not a directory");
    }
    fs::create_directories(dir, ec);
    if (ec) throw InputError("--out", 0, "--out", "cannot create '" + dir.string() + "': " + ec.message());
    DirLock lock(dir);

    // The directory's sweep must be this one (resume), or the directory must be new.
    SweepDirInfo info;
    const std::string definition = definitionJson(sweep).dump();
    if (readSweepFile(dir, info)) {
      if (info.definition.dump() != definition) {
        throw InputError("--out", 0, "--out",
                         "'" + dir.string() + "' holds the results of another sweep (or the base scenario changed); "
                         "choose another --out or remove it");
      }
      if (info.shard.index != shard.index || info.shard.count != shard.count) {
        throw InputError("--out", 0, "--out",
                         "'" + dir.string() + "' holds shard " + shardText(info.shard) + ", not " + shardText(shard));
      }
    } else {
      writeFileAtomically(dir / kSweepJson, sweepFileText(sweep, shard));
    }

    Rows rows;
    readRows(dir, columns, rows);
    for (const auto& [id, row] : rows) {
      if (id >= sweep.trials || id % shard.count != shard.index) {
        throw InputError((dir / kTrialsCsv).string(), 0, "", "trial " + std::to_string(id) + " is not of shard " +
                                                                  shardText(shard));
      }
    }
    std::vector<std::uint64_t> pending;
    for (const auto id : ids) {
      if (!rows.count(id)) pending.push_back(id);
    }

    // Rewrite the partial file with the rows known so far (drops a line cut by an
    // interruption), then append each trial's row as it finishes, flushed.
    const fs::path partial_path = dir / kPartialCsv;
    if (!pending.empty()) {
      std::string text = headerLine(columns) + ",wall_time_s\n";
      for (const auto& [id, row] : rows) {
        std::vector<std::string> cells = row.cells;
        cells.push_back(row.wall);
        text += csvLine(cells);
      }
      writeFileAtomically(partial_path, text);
    }
    if (rows.size() > 0) {
      err << sweep.name << ": resuming, " << rows.size() << " of " << ids.size() << " trials already done\n";
    }

    const auto start = std::chrono::steady_clock::now();
    if (!pending.empty()) {
      std::FILE* partial = std::fopen(partial_path.c_str(), "ab");
      if (!partial) throw std::runtime_error("cannot write '" + partial_path.string() + "'");
      SweepProgress progress(options.progress, sweep.name, ids.size(), rows.size());
      std::mutex mutex;
      std::atomic<std::size_t> next{0};
      std::atomic<bool> stop{false};
      std::exception_ptr fatal;
      bool reported_error = false;
      const auto worker = [&]() {
        for (;;) {
          if (stop.load()) return;
          const std::size_t i = next.fetch_add(1);
          if (i >= pending.size()) return;
          try {
            const SweepTrial trial = drawTrial(sweep, pending[i]);
            const std::string keep = options.keep_runs ? (dir / "runs" / trialDirName(trial.id)).string() : "";
            const SweepTrialResult result = runTrial(sweep, trial, keep);
            std::vector<std::string> cells = trialCells(sweep, trial, result);
            const std::string wall = formatNumber(result.wall_time_s);
            std::vector<std::string> line_cells = cells;
            line_cells.push_back(wall);
            const std::string line = csvLine(line_cells);
            std::lock_guard<std::mutex> guard(mutex);
            if (std::fputs(line.c_str(), partial) < 0 || std::fflush(partial) != 0) {
              throw std::runtime_error("cannot write '" + partial_path.string() + "'");
            }
            rows[trial.id] = Row{std::move(cells), wall};
            if (!result.ran && !reported_error) {
              reported_error = true;
              err << sweep.name << ": trial " << trial.id << " could not run: " << result.error
                  << " (further errors: see the error column of trials.csv)\n";
            }
            progress.update(rows.size());
          } catch (...) {
            std::lock_guard<std::mutex> guard(mutex);
            if (!fatal) fatal = std::current_exception();
            stop.store(true);
            return;
          }
        }
      };
      const unsigned n = static_cast<unsigned>(std::min<std::size_t>(jobs, pending.size()));
      std::vector<std::thread> threads;
      for (unsigned t = 0; t + 1 < n; ++t) threads.emplace_back(worker);
      worker();
      for (auto& t : threads) t.join();
      progress.finish();
      const bool write_error = std::fclose(partial) != 0;
      if (fatal) std::rethrow_exception(fatal);
      if (write_error) throw std::runtime_error("cannot write '" + partial_path.string() + "'");
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    writeResults(dir, sweep, shard, rows);
    fs::remove(partial_path, ec);

    const std::uint64_t successes = countSuccesses(sweep, rows);
    out << sweep.name << (shard.count > 1 ? " shard " + shardText(shard) : std::string()) << ": " << rows.size()
        << " trials, " << successes << " succeeded (" << percentText(successes, rows.size()) << "); " << pending.size()
        << " run now in " << wall << " s on " << std::min<std::size_t>(jobs, std::max<std::size_t>(pending.size(), 1))
        << (std::min<std::size_t>(jobs, std::max<std::size_t>(pending.size(), 1)) == 1 ? " thread" : " threads")
        << " -> " << dir.string() << "\n";
    return kExitOk;
  });
}

int mergeSweeps(const MergeOptions& options, std::ostream& out, std::ostream& err) {
  return withExitStatus(err, [&]() -> int {
    if (options.inputs.empty()) throw InputError("merge", 0, "DIR", "expected at least one sweep output directory");
    if (options.out_dir.empty()) throw InputError("--out", 0, "--out", "expected --out DIR");
    SweepDirInfo first;
    std::string first_dir;
    SweepDefinition sweep;
    Rows rows;
    std::map<std::uint64_t, std::string> origin;
    for (const auto& input : options.inputs) {
      SweepDirInfo info;
      if (!readSweepFile(input, info)) {
        throw InputError(input, 0, "", "not a sweep output directory (no " + std::string(kSweepJson) + ")");
      }
      if (first_dir.empty()) {
        first = info;
        first_dir = input;
        sweep = definitionFromJson(info.definition, (fs::path(input) / kSweepJson).string());
      } else if (info.definition.dump() != first.definition.dump()) {
        throw InputError(input, 0, "", "holds another sweep than '" + first_dir + "' (sweep.json differs)");
      }
      Rows these;
      readRows(input, sweepColumns(sweep), these);
      for (auto& [id, row] : these) {
        if (id >= sweep.trials) throw InputError(input, 0, "", "trial " + std::to_string(id) + " is not in the sweep");
        const auto it = rows.find(id);
        if (it == rows.end()) {
          rows[id] = std::move(row);
          origin[id] = input;
        } else if (it->second.cells != row.cells) {
          throw InputError(input, 0, "", "trial " + std::to_string(id) + " differs from its row in '" + origin[id] + "'");
        }
      }
    }
    if (rows.size() != sweep.trials) {
      std::string missing;
      std::uint64_t count = 0;
      for (std::uint64_t k = 0; k < sweep.trials; ++k) {
        if (rows.count(k)) continue;
        if (++count <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
      }
      if (count > 10) missing += ", ...";
      throw InputError("merge", 0, "", std::to_string(count) + " of " + std::to_string(sweep.trials) +
                                           " trials are missing (" + missing + "); merge every shard, finished");
    }
    AtomicOutputDir dir(options.out_dir);
    const SweepShard whole;
    writeTextFile(dir.file(kSweepJson), sweepFileText(sweep, whole));
    writeResults(dir.tempPath(), sweep, whole, rows);
    dir.commit();
    const std::uint64_t successes = countSuccesses(sweep, rows);
    out << sweep.name << ": merged " << options.inputs.size() << " directories, " << rows.size() << " trials, "
        << successes << " succeeded (" << percentText(successes, rows.size()) << ") -> " << dir.finalPath() << "\n";
    return kExitOk;
  });
}

}  // namespace io
}  // namespace episervo
