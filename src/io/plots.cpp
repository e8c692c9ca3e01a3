// Per-run and comparison figures, drawn by gnuplot (src/scripts/plot-run.gp, plot-compare.gp).
// This file reads log.csv, prepares the few things gnuplot is bad at (the law intervals, the
// heading marks, ranges and canvas sizes), finds the scripts and runs gnuplot.
#include "episervo/io/plots.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include "episervo/io/scenario_yaml.h"
#include "episervo/sim/scenario.h"

extern char** environ;

namespace fs = std::filesystem;

namespace episervo {
namespace io {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Reading a run

struct RunData {
  std::string dir;
  std::string name;  // scenario name (summary.json, else the directory's name)
  std::vector<double> t, x, z, phi, ecx, etx, ecx_ref, etx_ref, v, w, v_cmd, w_cmd;
  std::vector<std::string> law;
  bool has_cmd = false;
  // From config.resolved.yaml when it loads; NaN otherwise.
  double T_s = kNaN, max_v = kNaN, max_w = kNaN;
};

double parseNumber(const std::string& s) {
  if (s.empty()) return kNaN;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str()) return kNaN;
  return v;
}

void splitCsv(const std::string& line, std::vector<std::string>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string::npos) {
      std::string last = line.substr(start);
      if (!last.empty() && last.back() == '\r') last.pop_back();
      fields.push_back(std::move(last));
      return;
    }
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

RunData readRun(const std::string& run_dir) {
  RunData r;
  r.dir = run_dir;
  const fs::path log_path = fs::path(run_dir) / "log.csv";
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw std::runtime_error("plots: '" + run_dir + "' is not a directory (expected an episervo run directory)");
  std::ifstream in(log_path);
  if (!in)
    throw std::runtime_error("plots: no log.csv in '" + run_dir +
                             "' (expected an episervo run directory: config.resolved.yaml, log.csv, summary.json)");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("plots: '" + log_path.string() + "' is empty");
  std::vector<std::string> fields;
  splitCsv(line, fields);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < fields.size(); ++i) col[fields[i]] = i;
  auto need = [&](const char* name) {
    const auto it = col.find(name);
    if (it == col.end())
      throw std::runtime_error("plots: '" + log_path.string() + "' has no column '" + name + "'");
    return it->second;
  };
  const std::size_t ct = need("t_s"), cx = need("x_m"), cz = need("z_m"), cphi = need("phi_rad"),
                    cecx = need("ecx_px"), cetx = need("etx_px"), cecxr = need("ecx_ref_px"),
                    cetxr = need("etx_ref_px"), cv = need("v_mps"), cw = need("w_radps"), claw = need("law");
  const bool has_cmd = col.count("v_cmd_mps") && col.count("w_cmd_radps");
  const std::size_t cvc = has_cmd ? col["v_cmd_mps"] : 0, cwc = has_cmd ? col["w_cmd_radps"] : 0;
  r.has_cmd = has_cmd;
  std::size_t needed = std::max({ct, cx, cz, cphi, cecx, cetx, cecxr, cetxr, cv, cw, claw});
  if (has_cmd) needed = std::max({needed, cvc, cwc});
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    splitCsv(line, fields);
    if (fields.size() <= needed)
      throw std::runtime_error("plots: '" + log_path.string() + "' line " + std::to_string(line_no) + ": " +
                               std::to_string(fields.size()) + " fields, expected at least " +
                               std::to_string(needed + 1));
    r.t.push_back(parseNumber(fields[ct]));
    r.x.push_back(parseNumber(fields[cx]));
    r.z.push_back(parseNumber(fields[cz]));
    r.phi.push_back(parseNumber(fields[cphi]));
    r.ecx.push_back(parseNumber(fields[cecx]));
    r.etx.push_back(parseNumber(fields[cetx]));
    r.ecx_ref.push_back(parseNumber(fields[cecxr]));
    r.etx_ref.push_back(parseNumber(fields[cetxr]));
    r.v.push_back(parseNumber(fields[cv]));
    r.w.push_back(parseNumber(fields[cw]));
    r.law.push_back(fields[claw]);
    if (has_cmd) {
      r.v_cmd.push_back(parseNumber(fields[cvc]));
      r.w_cmd.push_back(parseNumber(fields[cwc]));
    }
  }
  if (r.t.empty()) throw std::runtime_error("plots: '" + log_path.string() + "' has a header but no rows");

  // The scenario's name: summary.json, else the directory's name.
  r.name = fs::path(run_dir).lexically_normal().filename().string();
  if (r.name.empty()) r.name = fs::path(run_dir).lexically_normal().parent_path().filename().string();
  std::ifstream sj(fs::path(run_dir) / "summary.json");
  if (sj) {
    try {
      const nlohmann::json j = nlohmann::json::parse(sj);
      if (j.contains("scenario") && j["scenario"].is_string()) r.name = j["scenario"].get<std::string>();
    } catch (const std::exception&) {
      // A damaged summary only costs the title.
    }
  }
  // T and the actuator limits: config.resolved.yaml, if it still loads.
  const fs::path resolved = fs::path(run_dir) / "config.resolved.yaml";
  if (fs::exists(resolved, ec)) {
    try {
      const sim::Scenario s = loadScenario(resolved.string());
      r.T_s = s.controller.T_s;
      r.max_v = s.robot.max_v_mps;
      r.max_w = s.robot.max_w_radps;
    } catch (const std::exception&) {
      // Without it there is no T line and no limit lines.
    }
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// What gnuplot is bad at

struct Interval {
  double t0, t1;
  std::string law;
};

/// Maximal runs of rows with a law other than `decoupling`; a row at t_k holds over [t_k, t_k+1).
std::vector<Interval> lawIntervals(const RunData& r) {
  std::vector<Interval> out;
  const std::size_t n = r.t.size();
  const double dt = n > 1 ? r.t[1] - r.t[0] : 0.0;
  const double t_end = r.t.back();
  const double duration = std::max(t_end - r.t.front(), dt);
  std::size_t i = 0;
  while (i < n) {
    if (r.law[i] == "decoupling") {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < n && r.law[j + 1] == r.law[i]) ++j;
    double t1 = j + 1 < n ? r.t[j + 1] : std::min(r.t[j] + dt, t_end);
    if (t1 <= r.t[i]) t1 = r.t[i] + dt;
    out.push_back({r.t[i], t1, r.law[i]});
    i = j + 1;
  }
  // Very many intervals (chattering at the switching threshold): merge those of one law
  // separated by less than about a pixel, so gnuplot draws at most a few thousand boxes.
  if (out.size() > 1000) {
    const double gap = duration / 2000.0;
    std::vector<Interval> merged;
    std::map<std::string, std::size_t> last;  // law -> index in merged of its latest interval
    for (const Interval& iv : out) {
      const auto it = last.find(iv.law);
      if (it != last.end() && iv.t0 - merged[it->second].t1 < gap) {
        merged[it->second].t1 = iv.t1;
      } else {
        last[iv.law] = merged.size();
        merged.push_back(iv);
      }
    }
    out = std::move(merged);
  }
  // hold / stop rows are rare and short: keep them visible (at least 0.25 % of the run wide).
  for (Interval& iv : out) {
    if (iv.law == "bounded" || iv.law == "terminal") continue;
    const double min_w = duration / 400.0;
    if (iv.t1 - iv.t0 < min_w) iv.t1 = iv.t0 + min_w;
  }
  return out;
}

/// A "nice" period (1, 2, 5 times a power of ten) giving about `count` marks over `duration`.
double nicePeriod(double duration, double count) {
  const double raw = duration / count;
  if (!(raw > 0.0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw * 0.999) return m * p;
  return 10.0 * p;
}

struct Extent {
  double xmin = 0.0, xmax = 0.0, zmin = 0.0, zmax = 0.0;  // always includes the origin (target)
  void add(double x, double z) {
    if (!std::isfinite(x) || !std::isfinite(z)) return;
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  }
};

/// The x–z plot's ranges (padded), arrow length and canvas size for equal axis scaling.
struct PathFrame {
  double xmin, xmax, zmin, zmax, arrow;
  int width, height;                  // canvas [px]
  int left, right, top, bottom;       // margins [px]; the key sits in the right one
};

PathFrame pathFrame(const Extent& e, int key_width_px) {
  const double span = std::max({e.xmax - e.xmin, e.zmax - e.zmin, 0.5});
  const double arrow = 0.05 * span;
  const double pad = 0.07 * span;
  PathFrame f;
  f.xmin = e.xmin - pad;
  f.xmax = e.xmax + pad;
  f.zmin = e.zmin - pad;
  f.zmax = std::max(e.zmax, 1.4 * arrow) + pad;  // room for the target's heading mark
  f.arrow = arrow;
  // The plot area's longest side is about 680 px, its shortest at least 200 px (a very thin
  // path then gets more room along its short side, so the equal scaling stays honest).
  const double xr = f.xmax - f.xmin, zr = f.zmax - f.zmin;
  const double area = 680.0, min_side = 200.0;
  if (xr < zr * min_side / area) {
    const double grow = 0.5 * (zr * min_side / area - xr);
    f.xmin -= grow;
    f.xmax += grow;
  } else if (zr < xr * min_side / area) {
    const double grow = 0.5 * (xr * min_side / area - zr);
    f.zmin -= grow;
    f.zmax += grow;
  }
  const double xr2 = f.xmax - f.xmin, zr2 = f.zmax - f.zmin;
  const double aw = xr2 >= zr2 ? area : area * xr2 / zr2;
  const double ah = zr2 >= xr2 ? area : area * zr2 / xr2;
  f.left = 80;
  f.bottom = 60;
  f.top = 50;
  f.right = key_width_px;
  f.width = static_cast<int>(std::lround(aw)) + f.left + f.right;
  f.height = static_cast<int>(std::lround(ah)) + f.top + f.bottom;
  return f;
}

double maxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double a : v)
    if (std::isfinite(a)) m = std::max(m, std::fabs(a));
  return m;
}

/// A y-range bound for an epipole: generous around the references and the start, so that an
/// epipole passing near infinity (e_cx = α tan(φ − ψ)) does not flatten the figure.
double epipoleLimit(const std::vector<double>& e, const std::vector<double>& ref) {
  const double e0 = std::isfinite(e.front()) ? std::fabs(e.front()) : 0.0;
  return std::max({3.0 * maxAbs(ref), 2.0 * e0, 200.0});
}

// ---------------------------------------------------------------------------------------------
// Running gnuplot

std::string gpNumber(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "1e308" : "-1e308";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  // gnuplot does integer division on integer literals: keep every number a float.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

/// A gnuplot single-quoted string literal ('' stands for ').
std::string gpString(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "'";
}

std::string gnuplotExecutable(const PlotOptions& o) {
  if (!o.gnuplot.empty()) return o.gnuplot;
  if (const char* env = std::getenv("EPISERVO_GNUPLOT"); env && *env) return env;
  return "gnuplot";
}

std::string executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().string();
}

std::string tail(const std::string& path, std::size_t max_lines) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(line);
  std::string out;
  const std::size_t start = lines.size() > max_lines ? lines.size() - max_lines : 0;
  for (std::size_t i = start; i < lines.size(); ++i) out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

/// Spawns gnuplot with `-e settings script`, its output to `log_path`; returns its exit status,
/// or throws when it cannot be started at all.
int spawnGnuplot(const PlotOptions& o, const std::vector<std::string>& args, const std::string& log_path) {
  const std::string exe = gnuplotExecutable(o);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> argv_s;
  argv_s.push_back(exe);
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    if (rc == ENOENT)
      throw std::runtime_error("plots: gnuplot not found ('" + exe +
                               "' is not on PATH); install gnuplot (Debian: apt-get install gnuplot-nox) "
                               "or set EPISERVO_GNUPLOT");
    throw std::runtime_error("plots: cannot start gnuplot ('" + exe + "'): " + std::strerror(rc));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("plots: waiting for gnuplot: ") + std::strerror(errno));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

/// Runs `script` with the `name=value` settings; throws naming gnuplot when it fails or when
/// one of `expected` files is missing or empty afterwards.
void runGnuplot(const PlotOptions& o, const std::string& script, const std::vector<std::string>& settings,
                const std::string& log_path, const std::vector<std::string>& expected) {
  std::string e;
  for (const std::string& s : settings) e += s + "; ";
  const int status = spawnGnuplot(o, {"-e", e, script}, log_path);
  std::error_code ec;
  if (status != 0) {
    std::string msg = "plots: gnuplot failed (exit status " + std::to_string(status) + ") on '" + script + "'";
    const std::string t = tail(log_path, 4);
    if (!t.empty()) msg += ": " + t;
    throw std::runtime_error(msg);
  }
  for (const std::string& f : expected) {
    if (!fs::exists(f, ec) || fs::file_size(f, ec) == 0) {
      std::string msg = "plots: gnuplot did not write '" + f + "'";
      const std::string t = tail(log_path, 4);
      if (!t.empty()) msg += ": " + t;
      throw std::runtime_error(msg);
    }
  }
  fs::remove(log_path, ec);
}

std::string formatsSetting(const PlotOptions& o) {
  std::string f;
  if (o.png) f += "png";
  if (o.svg) f += f.empty() ? "svg" : " svg";
  if (f.empty()) throw std::invalid_argument("plots: PlotOptions asks for neither PNG nor SVG");
  return f;
}

std::vector<std::string> formatList(const PlotOptions& o) {
  std::vector<std::string> f;
  if (o.png) f.push_back("png");
  if (o.svg) f.push_back("svg");
  return f;
}

int strideFor(std::size_t rows, int max_points) {
  if (max_points <= 0) return 1;
  return static_cast<int>(std::max<std::size_t>(1, (rows + max_points - 1) / static_cast<std::size_t>(max_points)));
}

/// A min/max envelope of the time series of a long log, at most `max_rows` rows (two per
/// bucket of consecutive rows: the minimum of each column at the bucket's first time, the
/// maximum at its last), with log.csv's column names. Thinning by a stride would alias the
/// chattering of the sliding-mode inputs; the envelope keeps its band.
void writeEnvelope(const RunData& r, const std::string& path, std::size_t max_rows) {
  std::vector<const std::vector<double>*> cols = {&r.x, &r.z, &r.phi, &r.ecx, &r.etx, &r.ecx_ref, &r.etx_ref, &r.v, &r.w};
  std::string header = "t_s,x_m,z_m,phi_rad,ecx_px,etx_px,ecx_ref_px,etx_ref_px,v_mps,w_radps";
  if (r.has_cmd) {
    cols.push_back(&r.v_cmd);
    cols.push_back(&r.w_cmd);
    header += ",v_cmd_mps,w_cmd_radps";
  }
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("plots: cannot write '" + path + "': " + std::strerror(errno));
  std::fprintf(f, "%s\n", header.c_str());
  const std::size_t n = r.t.size();
  const std::size_t buckets = std::max<std::size_t>(1, max_rows / 2);
  const std::size_t k = (n + buckets - 1) / buckets;
  std::vector<double> lo(cols.size()), hi(cols.size());
  auto put = [&](double t, const std::vector<double>& v) {
    std::fprintf(f, "%.10g", t);
    for (double a : v) {
      if (std::isfinite(a)) std::fprintf(f, ",%.10g", a);
      else std::fputs(",NaN", f);
    }
    std::fputc('\n', f);
  };
  for (std::size_t b = 0; b < n; b += k) {
    const std::size_t e = std::min(n, b + k);
    for (std::size_t c = 0; c < cols.size(); ++c) {
      double mn = kNaN, mx = kNaN;
      for (std::size_t i = b; i < e; ++i) {
        const double a = (*cols[c])[i];
        if (!std::isfinite(a)) continue;
        if (!(a >= mn)) mn = a;
        if (!(a <= mx)) mx = a;
      }
      lo[c] = mn;
      hi[c] = mx;
    }
    put(r.t[b], lo);
    if (e - b > 1) put(r.t[e - 1], hi);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("plots: cannot write '" + path + "'");
}

std::string poseText(double x, double z, double phi_rad) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g°)", std::round(x * 1000.0) / 1000.0 + 0.0, std::round(z * 1000.0) / 1000.0 + 0.0,
                std::round(phi_rad * 180.0 / kPi * 100.0) / 100.0 + 0.0);  // + 0.0: no "-0"
  return buf;
}

/// A fresh directory under the system's temporary directory, removed on scope exit.
class TempDir {
public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "episervo-plots-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("plots: cannot create a temporary directory: " + std::string(std::strerror(errno)));
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

/// Removes a directory on scope exit unless released.
class RemoveOnFailure {
public:
  explicit RemoveOnFailure(std::string path) : path_(std::move(path)) {}
  ~RemoveOnFailure() {
    if (!path_.empty()) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  void release() { path_.clear(); }

private:
  std::string path_;
};

}  // namespace

// -------------------------------------------------------------------------------------------------

std::string findPlotScript(const std::string& name, const PlotOptions& options) {
  std::vector<fs::path> candidates;
  if (!options.script_dir.empty()) {
    candidates.push_back(fs::path(options.script_dir) / name);
  } else {
    if (const char* env = std::getenv("EPISERVO_SCRIPT_DIR"); env && *env) candidates.push_back(fs::path(env) / name);
    const std::string exe_dir = executableDir();
    if (!exe_dir.empty()) {
      candidates.push_back(fs::path(exe_dir) / name);
      candidates.push_back(fs::path(exe_dir) / "scripts" / name);
      candidates.push_back(fs::path(exe_dir) / ".." / "share" / "episervo" / "scripts" / name);
    }
#ifdef EPISERVO_PLOT_SCRIPT_DIR
    candidates.push_back(fs::path(EPISERVO_PLOT_SCRIPT_DIR) / name);
#endif
  }
  std::error_code ec;
  std::string looked;
  for (const fs::path& c : candidates) {
    if (fs::is_regular_file(c, ec)) return fs::absolute(c).lexically_normal().string();
    looked += (looked.empty() ? "" : ", ") + c.lexically_normal().string();
  }
  throw std::runtime_error("plots: cannot find the gnuplot script '" + name + "' (looked at: " + looked +
                           "); set EPISERVO_SCRIPT_DIR to the directory holding it (src/scripts/ of the sources)");
}

bool gnuplotAvailable(const PlotOptions& options) {
  const std::string exe = gnuplotExecutable(options);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::string a0 = exe, a1 = "--version";
  char* argv[] = {a0.data(), a1.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, exe.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return false;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void writeRunPlots(const std::string& run_dir, const PlotOptions& options) {
  const std::string formats = formatsSetting(options);
  const RunData r = readRun(run_dir);
  const std::string script = findPlotScript("plot-run.gp", options);

  const fs::path plots = fs::path(run_dir) / "plots";
  std::error_code ec;
  fs::create_directories(plots, ec);
  if (ec) throw std::runtime_error("plots: cannot create '" + plots.string() + "': " + ec.message());
  RemoveOnFailure guard(plots.string());

  // The law intervals (shaded in the time plots).
  const std::vector<Interval> intervals = lawIntervals(r);
  {
    std::ofstream f(plots / "law_intervals.dat");
    f << "# episervo: intervals where a law other than the decoupling-based law (14) is in force\n"
         "# t_start_s t_end_s law\n";
    char buf[128];
    for (const Interval& iv : intervals) {
      std::snprintf(buf, sizeof buf, "%.10g %.10g ", iv.t0, iv.t1);
      f << buf << iv.law << "\n";
    }
    if (!f) throw std::runtime_error("plots: cannot write '" + (plots / "law_intervals.dat").string() + "'");
  }

  // Ranges and the canvas of the x–z plot.
  Extent ext;
  for (std::size_t i = 0; i < r.t.size(); ++i) ext.add(r.x[i], r.z[i]);
  const PathFrame frame = pathFrame(ext, 320);

  // The heading marks along the path.
  const double t0 = r.t.front(), t_end = r.t.back();
  const double duration = std::max(t_end - t0, 1e-9);
  const double every = options.heading_every_s > 0.0 ? options.heading_every_s : nicePeriod(duration, 12.0);
  {
    std::ofstream f(plots / "heading_marks.dat");
    f << "# episervo: heading marks of path.png, every " << every << " s (comma-separated, as log.csv)\n"
         "# t_s,x_m,z_m,dx_m,dz_m\n";
    char buf[256];
    double next = t0 + every;
    for (std::size_t i = 1; i < r.t.size(); ++i) {
      if (r.t[i] + 1e-9 < next) continue;
      next += every * std::floor((r.t[i] - next) / every + 1.0 + 1e-9);
      if (!std::isfinite(r.x[i]) || !std::isfinite(r.z[i]) || !std::isfinite(r.phi[i])) continue;
      std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g,%.10g,%.10g\n", r.t[i], r.x[i], r.z[i],
                    -frame.arrow * 0.8 * std::sin(r.phi[i]), frame.arrow * 0.8 * std::cos(r.phi[i]));
      f << buf;
    }
    if (!f) throw std::runtime_error("plots: cannot write '" + (plots / "heading_marks.dat").string() + "'");
  }

  // Whether the law asked for more than the actuators gave: then the inputs plot shows both.
  bool clipped_v = false, clipped_w = false;
  if (r.has_cmd) {
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      if (std::isfinite(r.v_cmd[i]) && std::fabs(r.v_cmd[i] - r.v[i]) > 1e-9) clipped_v = true;
      if (std::isfinite(r.w_cmd[i]) && std::fabs(r.w_cmd[i] - r.w[i]) > 1e-9) clipped_w = true;
    }
  }
  const std::size_t last = r.t.size() - 1;
  const std::string title = r.name + ": start " + poseText(r.x[0], r.z[0], r.phi[0]) + ", final " +
                            poseText(r.x[last], r.z[last], r.phi[last]);

  // Long logs: the time plots read a min/max envelope (removed afterwards), the path every stride-th row.
  const int stride = strideFor(r.t.size(), options.max_points);
  std::string series = (fs::absolute(run_dir) / "log.csv").string();
  if (stride > 1) {
    series = fs::absolute(plots / "series.csv").string();
    writeEnvelope(r, series, static_cast<std::size_t>(options.max_points));
  }
  std::vector<std::string> s = {
      "run_dir=" + gpString(fs::absolute(run_dir).string()),
      "series=" + gpString(series),
      "tstride=1",
      "plots_dir=" + gpString(fs::absolute(plots).string()),
      "formats=" + gpString(formats),
      "title_text=" + gpString(title),
      "stride=" + std::to_string(stride),
      "tmin=" + gpNumber(t0),
      "tmax=" + gpNumber(t_end > t0 ? t_end : t0 + 1.0),
      "T_s=" + gpNumber(r.T_s),
      "n_intervals=" + std::to_string(intervals.size()),
      "heading_every=" + gpNumber(every),
      "x0=" + gpNumber(r.x[0]),
      "z0=" + gpNumber(r.z[0]),
      "phi0=" + gpNumber(r.phi[0]),
      "xf=" + gpNumber(r.x[last]),
      "zf=" + gpNumber(r.z[last]),
      "phif=" + gpNumber(r.phi[last]),
      "xmin=" + gpNumber(frame.xmin),
      "xmax=" + gpNumber(frame.xmax),
      "zmin=" + gpNumber(frame.zmin),
      "zmax=" + gpNumber(frame.zmax),
      "arrow_len=" + gpNumber(frame.arrow),
      "path_w=" + std::to_string(frame.width),
      "path_h=" + std::to_string(frame.height),
      "path_margins=" + gpString(std::to_string(frame.left) + " " + std::to_string(frame.right) + " " +
                                 std::to_string(frame.top) + " " + std::to_string(frame.bottom)),
      "ecx_lim=" + gpNumber(epipoleLimit(r.ecx, r.ecx_ref)),
      "etx_lim=" + gpNumber(epipoleLimit(r.etx, r.etx_ref)),
      "has_cmd=" + std::string(r.has_cmd ? "1" : "0"),
      "show_v_cmd=" + std::string(clipped_v ? "1" : "0"),
      "show_w_cmd=" + std::string(clipped_w ? "1" : "0"),
      "v_lim=" + gpNumber(r.max_v),
      "w_lim=" + gpNumber(r.max_w),
  };
  std::vector<std::string> expected;
  for (const char* fig : {"path", "epipoles", "states", "inputs"})
    for (const std::string& ext_name : formatList(options))
      expected.push_back((plots / (std::string(fig) + "." + ext_name)).string());
  runGnuplot(options, script, s, (plots / "gnuplot.log").string(), expected);
  if (stride > 1) fs::remove(series, ec);
  guard.release();
}

void writeComparisonPlots(const std::vector<std::string>& run_dirs, const std::vector<std::string>& labels,
                          const std::string& out_prefix, const PlotOptions& options) {
  if (run_dirs.empty()) throw std::invalid_argument("plots: writeComparisonPlots needs at least one run directory");
  if (!labels.empty() && labels.size() != run_dirs.size())
    throw std::invalid_argument("plots: writeComparisonPlots: " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(run_dirs.size()) + " runs");
  if (out_prefix.empty()) throw std::invalid_argument("plots: writeComparisonPlots needs an output prefix");
  const std::string formats = formatsSetting(options);
  std::vector<RunData> runs;
  for (const std::string& d : run_dirs) runs.push_back(readRun(d));
  const std::string script = findPlotScript("plot-compare.gp", options);

  const fs::path prefix = fs::absolute(out_prefix);
  std::error_code ec;
  if (!prefix.parent_path().empty()) {
    fs::create_directories(prefix.parent_path(), ec);
    if (ec) throw std::runtime_error("plots: cannot create '" + prefix.parent_path().string() + "': " + ec.message());
  }

  Extent ext;
  double tmin = runs.front().t.front(), tmax = runs.front().t.back();
  double ecx_lim = 0.0, etx_lim = 0.0, T_s = kNaN;
  std::size_t rows = 0;
  bool same_T = true;
  for (const RunData& r : runs) {
    for (std::size_t i = 0; i < r.t.size(); ++i) ext.add(r.x[i], r.z[i]);
    tmin = std::min(tmin, r.t.front());
    tmax = std::max(tmax, r.t.back());
    ecx_lim = std::max(ecx_lim, epipoleLimit(r.ecx, r.ecx_ref));
    etx_lim = std::max(etx_lim, epipoleLimit(r.etx, r.etx_ref));
    rows = std::max(rows, r.t.size());
    if (&r == &runs.front()) T_s = r.T_s;
    else if (!(r.T_s == T_s)) same_T = false;
  }
  if (!same_T) T_s = kNaN;  // one T line only when the runs share T
  const PathFrame frame = pathFrame(ext, 320);

  std::vector<std::string> s = {
      "n_runs=" + std::to_string(runs.size()),
      "out_prefix=" + gpString(prefix.string()),
      "formats=" + gpString(formats),
      "stride=" + std::to_string(strideFor(rows, options.max_points)),
      "tmin=" + gpNumber(tmin),
      "tmax=" + gpNumber(tmax > tmin ? tmax : tmin + 1.0),
      "T_s=" + gpNumber(T_s),
      "xmin=" + gpNumber(frame.xmin),
      "xmax=" + gpNumber(frame.xmax),
      "zmin=" + gpNumber(frame.zmin),
      "zmax=" + gpNumber(frame.zmax),
      "arrow_len=" + gpNumber(frame.arrow),
      "path_w=" + std::to_string(frame.width),
      "path_h=" + std::to_string(frame.height),
      "path_margins=" + gpString(std::to_string(frame.left) + " " + std::to_string(frame.right) + " " +
                                 std::to_string(frame.top) + " " + std::to_string(frame.bottom)),
      "ecx_lim=" + gpNumber(ecx_lim),
      "etx_lim=" + gpNumber(etx_lim),
  };
  const std::size_t n = runs.size();
  for (const char* a : {"LOG", "SERIES", "LABEL", "X0", "Z0", "PHI0"})
    s.push_back(std::string("array ") + a + "[" + std::to_string(n) + "]");
  s.push_back("tstride=1");
  // Long logs: the epipoles are drawn from a min/max envelope written in a temporary directory.
  TempDir tmp;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string k = "[" + std::to_string(i + 1) + "]=";
    const RunData& r = runs[i];
    const std::string log = fs::absolute(fs::path(r.dir) / "log.csv").string();
    std::string series = log;
    if (options.max_points > 0 && r.t.size() > static_cast<std::size_t>(options.max_points)) {
      series = (fs::path(tmp.path()) / ("series-" + std::to_string(i + 1) + ".csv")).string();
      writeEnvelope(r, series, static_cast<std::size_t>(options.max_points));
    }
    s.push_back("LOG" + k + gpString(log));
    s.push_back("SERIES" + k + gpString(series));
    s.push_back("LABEL" + k + gpString(labels.empty() ? r.name : labels[i]));
    s.push_back("X0" + k + gpNumber(r.x[0]));
    s.push_back("Z0" + k + gpNumber(r.z[0]));
    s.push_back("PHI0" + k + gpNumber(r.phi[0]));
  }
  std::vector<std::string> expected;
  for (const char* fig : {"_paths", "_epipoles"})
    for (const std::string& ext_name : formatList(options)) expected.push_back(prefix.string() + fig + "." + ext_name);
  // gnuplot's messages go to a log beside the figures, removed when all went well; after a
  // failure, no figure of this comparison is left behind.
  try {
    runGnuplot(options, script, s, prefix.string() + "_gnuplot.log", expected);
  } catch (...) {
    for (const std::string& f : expected) fs::remove(f, ec);
    fs::remove(prefix.string() + "_gnuplot.log", ec);
    throw;
  }
}

}  // namespace io
}  // namespace episervo
