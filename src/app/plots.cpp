// Per-run and comparison figures, drawn by gnuplot (src/scripts/plot-run.gp, plot-compare.gp).
// This file reads log.csv, prepares the few things gnuplot is bad at (the law intervals, the
// heading marks, ranges and canvas sizes), and hands them to gnuplot (gnuplot.cpp).
#include "episervo/app/plots.h"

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
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include "episervo/app/atomic_output_dir.h"
#include "episervo/app/interrupt.h"
#include "episervo/io/log_csv.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/sim/scenario.h"
#include "gnuplot.h"
#include "text_format.h"

namespace fs = std::filesystem;

namespace episervo {
namespace app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------------
// Reading a run

struct RunData {
  std::string dir;
  std::string name;  // scenario name (summary.json, else the directory's name)
  std::vector<double> t, x, z, phi, ecx, etx, ecx_ref, etx_ref, v, w, v_cmd, w_cmd, held;
  std::vector<std::string> law;
  bool has_cmd = false;
  bool has_held = false;  // held_s (logs of older versions have none)
  // From config.resolved.yaml when it loads; NaN otherwise.
  double T_s = kNaN, max_v = kNaN, max_w = kNaN;
};

/// The columns of log.csv the figures use. \throws std::runtime_error naming the file.
void readLog(const std::string& run_dir, RunData& r) {
  const fs::path log_path = fs::path(run_dir) / "log.csv";
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw std::runtime_error("plots: '" + run_dir + "' is not a directory (expected an episervo run directory)");
  if (!fs::is_regular_file(log_path, ec))
    throw std::runtime_error("plots: no log.csv in '" + run_dir +
                             "' (expected an episervo run directory: config.resolved.yaml, log.csv, summary.json)");
  try {
    const io::LogTable log(log_path.string());
    r.t = log.numbers("t_s");
    r.x = log.numbers("x_m");
    r.z = log.numbers("z_m");
    r.phi = log.numbers("phi_rad");
    r.ecx = log.numbers("ecx_px");
    r.etx = log.numbers("etx_px");
    r.ecx_ref = log.numbers("ecx_ref_px");
    r.etx_ref = log.numbers("etx_ref_px");
    r.v = log.numbers("v_mps");
    r.w = log.numbers("w_radps");
    r.law = log.texts("law");
    r.has_cmd = log.has("v_cmd_mps") && log.has("w_cmd_radps");
    if (r.has_cmd) {
      r.v_cmd = log.numbers("v_cmd_mps");
      r.w_cmd = log.numbers("w_cmd_radps");
    }
    r.has_held = log.has("held_s");
    if (r.has_held) r.held = log.numbers("held_s");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("plots: ") + e.what());
  }
}

/// The scenario's name (summary.json, else the directory's name), T and the actuator limits
/// (config.resolved.yaml, if it still loads: else no T line and no limit lines).
void readRunInfo(const std::string& run_dir, RunData& r) {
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
  const fs::path resolved = fs::path(run_dir) / "config.resolved.yaml";
  std::error_code ec;
  if (!fs::exists(resolved, ec)) return;
  try {
    const sim::Scenario s = io::loadScenario(resolved.string());
    r.T_s = s.controller.smc.T;
    r.max_v = s.robot.limits.max_v;
    r.max_w = s.robot.limits.max_w;
  } catch (const std::exception&) {
    // Without it there is no T line and no limit lines.
  }
}

RunData readRun(const std::string& run_dir) {
  RunData r;
  r.dir = run_dir;
  readLog(run_dir, r);
  readRunInfo(run_dir, r);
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
  if (r.has_held) {  // the bucket's maximum is what marks it held
    cols.push_back(&r.held);
    header += ",held_s";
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

std::string poseAt(const RunData& r, std::size_t i) { return poseText(geometry::Pose2{r.x[i], r.z[i], r.phi[i]}); }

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


/// Writes law_intervals.dat (the intervals shaded in the time plots).
void writeLawIntervals(const fs::path& plots, const std::vector<Interval>& intervals) {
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

/// Writes heading_marks.dat: the heading marks along the path, every \p every seconds.
void writeHeadingMarks(const fs::path& plots, const RunData& r, double every, double arrow) {
  std::ofstream f(plots / "heading_marks.dat");
  f << "# episervo: heading marks of path.png, every " << every << " s (comma-separated, as log.csv)\n"
       "# t_s,x_m,z_m,dx_m,dz_m\n";
  char buf[256];
  double next = r.t.front() + every;
  for (std::size_t i = 1; i < r.t.size(); ++i) {
    if (r.t[i] + 1e-9 < next) continue;
    next += every * std::floor((r.t[i] - next) / every + 1.0 + 1e-9);
    if (!std::isfinite(r.x[i]) || !std::isfinite(r.z[i]) || !std::isfinite(r.phi[i])) continue;
    std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g,%.10g,%.10g\n", r.t[i], r.x[i], r.z[i],
                  -arrow * 0.8 * std::sin(r.phi[i]), arrow * 0.8 * std::cos(r.phi[i]));
    f << buf;
  }
  if (!f) throw std::runtime_error("plots: cannot write '" + (plots / "heading_marks.dat").string() + "'");
}

/// Whether the law asked for more than the actuators gave (v, then w): the inputs plot then shows both.
std::pair<bool, bool> clipped(const RunData& r) {
  bool v = false, w = false;
  if (!r.has_cmd) return {false, false};
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (std::isfinite(r.v_cmd[i]) && std::fabs(r.v_cmd[i] - r.v[i]) > 1e-9) v = true;
    if (std::isfinite(r.w_cmd[i]) && std::fabs(r.w_cmd[i] - r.w[i]) > 1e-9) w = true;
  }
  return {v, w};
}

/// The settings of the x-z plot's frame (ranges, arrow, canvas, margins).
std::vector<std::string> frameSettings(const PathFrame& frame) {
  return {
      "xmin=" + gpNumber(frame.xmin),
      "xmax=" + gpNumber(frame.xmax),
      "zmin=" + gpNumber(frame.zmin),
      "zmax=" + gpNumber(frame.zmax),
      "arrow_len=" + gpNumber(frame.arrow),
      "path_w=" + std::to_string(frame.width),
      "path_h=" + std::to_string(frame.height),
      "path_margins=" + gpString(std::to_string(frame.left) + " " + std::to_string(frame.right) + " " +
                                 std::to_string(frame.top) + " " + std::to_string(frame.bottom)),
  };
}

/// The settings of plot-run.gp for \p r.
std::vector<std::string> runSettings(const RunData& r, const fs::path& plots, const std::string& series, int stride,
                                     std::size_t intervals, double every, const PathFrame& frame,
                                     const PlotOptions& options) {
  const std::size_t last = r.t.size() - 1;
  const double t0 = r.t.front(), t_end = r.t.back();
  const auto [clipped_v, clipped_w] = clipped(r);
  std::vector<std::string> s = {
      "run_dir=" + gpString(fs::absolute(r.dir).string()),
      "series=" + gpString(series),
      "tstride=1",
      "plots_dir=" + gpString(fs::absolute(plots).string()),
      "formats=" + gpString(formatsSetting(options)),
      "title_text=" + gpString(r.name + ": start " + poseAt(r, 0) + ", final " + poseAt(r, last)),
      "stride=" + std::to_string(stride),
      "tmin=" + gpNumber(t0),
      "tmax=" + gpNumber(t_end > t0 ? t_end : t0 + 1.0),
      "T_s=" + gpNumber(r.T_s),
      "n_intervals=" + std::to_string(intervals),
      "heading_every=" + gpNumber(every),
      "x0=" + gpNumber(r.x[0]),
      "z0=" + gpNumber(r.z[0]),
      "phi0=" + gpNumber(r.phi[0]),
      "xf=" + gpNumber(r.x[last]),
      "zf=" + gpNumber(r.z[last]),
      "phif=" + gpNumber(r.phi[last]),
      "ecx_lim=" + gpNumber(epipoleLimit(r.ecx, r.ecx_ref)),
      "etx_lim=" + gpNumber(epipoleLimit(r.etx, r.etx_ref)),
      "has_cmd=" + std::string(r.has_cmd ? "1" : "0"),
      "has_held=" + std::string(r.has_held ? "1" : "0"),
      "show_v_cmd=" + std::string(clipped_v ? "1" : "0"),
      "show_w_cmd=" + std::string(clipped_w ? "1" : "0"),
      "v_lim=" + gpNumber(r.max_v),
      "w_lim=" + gpNumber(r.max_w),
  };
  const std::vector<std::string> f = frameSettings(frame);
  s.insert(s.end(), f.begin(), f.end());
  return s;
}

/// \p out_prefix made absolute, its folder created: the prefix of a figure's files.
fs::path figurePrefix(const std::string& out_prefix) {
  const fs::path prefix = fs::absolute(out_prefix);
  std::error_code ec;
  if (!prefix.parent_path().empty()) fs::create_directories(prefix.parent_path(), ec);
  if (ec) throw std::runtime_error("plots: cannot create '" + prefix.parent_path().string() + "': " + ec.message());
  return prefix;
}

/// `<prefix>.png`, `<prefix>.svg` (the formats \p options asks for): the files of a one-figure script.
std::vector<std::string> figureFiles(const fs::path& prefix, const PlotOptions& options) {
  std::vector<std::string> files;
  for (const std::string& e : formatList(options)) files.push_back(prefix.string() + "." + e);
  return files;
}

/// runGnuplot() with its messages in `<prefix>_gnuplot.log` beside the figures, removed when all went
/// well; after a failure, none of the \p expected figures is left behind.
void runGnuplotOrClean(const PlotOptions& options, const std::string& script, const std::vector<std::string>& settings,
                       const fs::path& prefix, const std::vector<std::string>& expected) {
  std::error_code ec;
  try {
    runGnuplot(options, script, settings, prefix.string() + "_gnuplot.log", expected);
  } catch (...) {
    for (const std::string& f : expected) fs::remove(f, ec);
    fs::remove(prefix.string() + "_gnuplot.log", ec);
    throw;
  }
}

/// plot-compare.gp's per-run arrays (LOG, SERIES, LABEL, X0, Z0, PHI0); the envelope of a long
/// log is written into \p tmp_dir.
std::vector<std::string> runArraySettings(const std::vector<RunData>& runs, const std::vector<std::string>& labels,
                                          const std::string& tmp_dir, const PlotOptions& options) {
  const std::size_t n = runs.size();
  std::vector<std::string> s;
  for (const char* a : {"LOG", "SERIES", "LABEL", "X0", "Z0", "PHI0"})
    s.push_back(std::string("array ") + a + "[" + std::to_string(n) + "]");
  s.push_back("tstride=1");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string k = "[" + std::to_string(i + 1) + "]=";
    const RunData& r = runs[i];
    const std::string log = fs::absolute(fs::path(r.dir) / "log.csv").string();
    std::string series = log;
    if (options.max_points > 0 && r.t.size() > static_cast<std::size_t>(options.max_points)) {
      series = (fs::path(tmp_dir) / ("series-" + std::to_string(i + 1) + ".csv")).string();
      writeEnvelope(r, series, static_cast<std::size_t>(options.max_points));
    }
    s.push_back("LOG" + k + gpString(log));
    s.push_back("SERIES" + k + gpString(series));
    s.push_back("LABEL" + k + gpString(labels.empty() ? r.name : labels[i]));
    s.push_back("X0" + k + gpNumber(r.x[0]));
    s.push_back("Z0" + k + gpNumber(r.z[0]));
    s.push_back("PHI0" + k + gpNumber(r.phi[0]));
  }
  return s;
}

}  // namespace

void writeRunPlots(const std::string& run_dir, const PlotOptions& options) {
  formatsSetting(options);  // throws before anything is written when no format is asked for
  const RunData r = readRun(run_dir);
  const std::string script = findPlotScript("plot-run.gp", options);

  // plots/ is a folder of its own, written atomically: a failure leaves an
  // older plots/ as it was.
  AtomicOutputDir folder((fs::path(run_dir) / "plots").string(), "plots", "RUN_DIR");
  const fs::path plots = folder.tempPath();
  std::error_code ec;
  const std::vector<Interval> intervals = lawIntervals(r);
  writeLawIntervals(plots, intervals);
  Extent ext;
  for (std::size_t i = 0; i < r.t.size(); ++i) ext.add(r.x[i], r.z[i]);
  const PathFrame frame = pathFrame(ext, 320);
  const double duration = std::max(r.t.back() - r.t.front(), 1e-9);
  const double every = options.heading_every_s > 0.0 ? options.heading_every_s : nicePeriod(duration, 12.0);
  writeHeadingMarks(plots, r, every, frame.arrow);

  // Long logs: the time plots read a min/max envelope (removed afterwards), the path every stride-th row.
  const int stride = strideFor(r.t.size(), options.max_points);
  std::string series = (fs::absolute(run_dir) / "log.csv").string();
  if (stride > 1) {
    series = fs::absolute(plots / "series.csv").string();
    writeEnvelope(r, series, static_cast<std::size_t>(options.max_points));
  }
  std::vector<std::string> expected;
  for (const char* fig : {"path", "epipoles", "states", "inputs"})
    for (const std::string& ext_name : formatList(options))
      expected.push_back((plots / (std::string(fig) + "." + ext_name)).string());
  runGnuplot(options, script, runSettings(r, plots, series, stride, intervals.size(), every, frame, options),
             (plots / "gnuplot.log").string(), expected);
  if (stride > 1) fs::remove(series, ec);
  throwIfInterrupted();
  folder.commit();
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

  const fs::path prefix = figurePrefix(out_prefix);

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
      "ecx_lim=" + gpNumber(ecx_lim),
      "etx_lim=" + gpNumber(etx_lim),
  };
  const std::vector<std::string> f = frameSettings(frame);
  s.insert(s.end(), f.begin(), f.end());
  // Long logs: the epipoles are drawn from a min/max envelope written in a temporary directory.
  TempDir tmp;
  const std::vector<std::string> per_run = runArraySettings(runs, labels, tmp.path(), options);
  s.insert(s.end(), per_run.begin(), per_run.end());
  std::vector<std::string> expected;
  for (const char* fig : {"_paths", "_epipoles"})
    for (const std::string& ext_name : formatList(options)) expected.push_back(prefix.string() + fig + "." + ext_name);
  runGnuplotOrClean(options, script, s, prefix, expected);
}

void writeFovComparisonPlot(const std::vector<std::string>& run_dirs, const std::vector<std::string>& labels,
                            const std::vector<std::array<double, 2>>& landmarks_xz, const FovPlotCamera& camera,
                            const std::string& out_prefix, const PlotOptions& options) {
  if (run_dirs.empty() || labels.size() != run_dirs.size())
    throw std::invalid_argument("plots: writeFovComparisonPlot needs runs and one label per run");
  if (out_prefix.empty()) throw std::invalid_argument("plots: writeFovComparisonPlot needs an output prefix");
  const std::string formats = formatsSetting(options);
  const std::string script = findPlotScript("plot-fov.gp", options);
  Extent ext;
  for (const std::string& d : run_dirs) {
    const RunData r = readRun(d);
    for (std::size_t i = 0; i < r.t.size(); ++i) ext.add(r.x[i], r.z[i]);
  }
  for (const auto& l : landmarks_xz) ext.add(l[0], l[1]);
  const fs::path prefix = figurePrefix(out_prefix);
  TempDir tmp;
  const std::string landmarks = (fs::path(tmp.path()) / "landmarks.csv").string();
  {
    std::ofstream f(landmarks);
    for (const auto& l : landmarks_xz) f << gpNumber(l[0]) << "," << gpNumber(l[1]) << "\n";
    if (landmarks_xz.empty()) f << "nan,nan\n";  // gnuplot refuses an empty file
    if (!f) throw std::runtime_error("plots: cannot write '" + landmarks + "'");
  }
  const std::size_t n = run_dirs.size();
  std::string dashes = "1";  // the first run solid, the others dashed over it
  for (std::size_t i = 1; i < n; ++i) dashes += " 2";
  std::vector<std::string> s = {
      "n_runs=" + std::to_string(n),
      "array LOG[" + std::to_string(n) + "]",
      "array LABEL[" + std::to_string(n) + "]",
      "landmarks=" + gpString(landmarks),
      "out_prefix=" + gpString(prefix.string()),
      "formats=" + gpString(formats),
      "half_fov_deg=" + gpNumber(camera.half_fov_deg),
      "ecx_bound=" + gpNumber(camera.ecx_bound_px),
      "image_half=" + gpNumber(camera.image_half_px),
      "min_points=" + std::to_string(camera.min_points),
      "dashes=" + gpString(dashes),
      "xmin=" + gpNumber(ext.xmin - 1.0),
      "xmax=" + gpNumber(ext.xmax + 1.0),
      "zmin=" + gpNumber(ext.zmin - 1.0),
      "zmax=" + gpNumber(ext.zmax + 1.0),
  };
  for (std::size_t i = 0; i < n; ++i) {
    s.push_back("LOG[" + std::to_string(i + 1) + "]=" + gpString((fs::path(run_dirs[i]) / "log.csv").string()));
    s.push_back("LABEL[" + std::to_string(i + 1) + "]=" + gpString(labels[i]));
  }
  runGnuplotOrClean(options, script, s, prefix, figureFiles(prefix, options));
}

void writeCdfPlot(const std::vector<std::vector<double>>& series, const std::vector<std::string>& labels,
                  const std::vector<std::size_t>& totals, const CdfPlotText& text, const std::string& out_prefix,
                  const PlotOptions& options) {
  if (series.empty() || labels.size() != series.size() || totals.size() != series.size())
    throw std::invalid_argument("plots: writeCdfPlot needs series, and one label and one total per series");
  if (out_prefix.empty()) throw std::invalid_argument("plots: writeCdfPlot needs an output prefix");
  const std::string formats = formatsSetting(options);
  const std::string script = findPlotScript("plot-cdf.gp", options);
  const fs::path prefix = figurePrefix(out_prefix);
  TempDir tmp;
  const std::size_t n = series.size();
  std::vector<std::string> s = {"n_series=" + std::to_string(n),          "array DATA[" + std::to_string(n) + "]",
                                "array LABEL[" + std::to_string(n) + "]", "out_prefix=" + gpString(prefix.string()),
                                "formats=" + gpString(formats),           "xlabel=" + gpString(text.xlabel),
                                "title=" + gpString(text.title),          "xmin=" + gpNumber(text.xmin),
                                "bound=" + gpNumber(text.bound)};
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> v = series[i];
    std::sort(v.begin(), v.end());
    const std::string data = (fs::path(tmp.path()) / ("cdf-" + std::to_string(i + 1) + ".csv")).string();
    std::ofstream f(data);
    for (std::size_t k = 0; k < v.size(); ++k)
      f << gpNumber(v[k]) << ","
        << gpNumber(static_cast<double>(k + 1) / static_cast<double>(std::max<std::size_t>(totals[i], 1))) << "\n";
    if (v.empty()) f << "nan,nan\n";  // gnuplot refuses an empty file
    if (!f) throw std::runtime_error("plots: cannot write '" + data + "'");
    s.push_back("DATA[" + std::to_string(i + 1) + "]=" + gpString(data));
    s.push_back("LABEL[" + std::to_string(i + 1) + "]=" + gpString(labels[i]));
  }
  runGnuplotOrClean(options, script, s, prefix, figureFiles(prefix, options));
}

}  // namespace app
}  // namespace episervo
