// Per-run and comparison figures (app/plots.h): `episervo run ... --plots` and `output.plots: true`
// write the 8 figures in DIR/plots/; writeComparisonPlots() writes the paths and epipoles of
// several runs; bad input and a missing gnuplot give clear errors without losing the run.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "episervo/app/plots.h"
#include "run_episervo.h"
#include "read_file.h"

namespace fs = std::filesystem;
namespace app = episervo::app;

namespace {

using episervo::test::Result;
using episervo::test::runEpiservo;

using episervo::test::readFile;

std::string scenario(const char* name) {
  return (fs::path(EPISERVO_SOURCE_DIR) / "config" / "scenarios" / name).string();
}

const std::vector<std::string> kFigures = {"path", "epipoles", "states", "inputs"};

void expectFigure(const fs::path& png, const fs::path& svg) {
  ASSERT_TRUE(fs::exists(png)) << png;
  ASSERT_TRUE(fs::exists(svg)) << svg;
  const std::string p = readFile(png);
  EXPECT_EQ(p.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
  EXPECT_GT(p.size(), 8000u) << png;
  const std::string s = readFile(svg);
  EXPECT_NE(s.find("<svg"), std::string::npos) << svg;
  EXPECT_GT(s.size(), 8000u) << svg;
}

void expectRunFigures(const fs::path& run_dir) {
  for (const std::string& f : kFigures)
    expectFigure(run_dir / "plots" / (f + ".png"), run_dir / "plots" / (f + ".svg"));
}

// Short runs shared by the tests of one process, made when first needed (ctest runs each
// test in its own process): fig2_c with --plots, fig2_a and fig2_b without.
class Plots : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("episervo_plots_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  void SetUp() override {
    if (!app::gnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed";
  }
  static const Result& run(const std::string& dir, const char* file, const std::string& extra) {
    static std::map<std::string, Result> done;
    auto it = done.find(dir);
    if (it == done.end())
      it = done.emplace(dir, runEpiservo("run " + scenario(file) + " --set sim.duration_s=30 --no-progress " + extra +
                                         " --out " + (root_ / dir).string()))
               .first;
    return it->second;
  }
  static const Result& withPlots() { return run("c", "fig2_c.yaml", "--plots"); }
  static const Result& runA() { return run("a", "fig2_a.yaml", ""); }
  static const Result& runB() { return run("b", "fig2_b.yaml", ""); }
  static fs::path root_;
};
fs::path Plots::root_;

TEST_F(Plots, RunWithPlotsFlagWritesTheEightFigures) {
  const Result& r = withPlots();
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  expectRunFigures(root_ / "c");
  // the run itself is complete, and the helper files are there
  for (const char* f : {"log.csv", "summary.json", "config.resolved.yaml", "plots/law_intervals.dat",
                        "plots/heading_marks.dat"})
    EXPECT_TRUE(fs::exists(root_ / "c" / f)) << f;
  EXPECT_FALSE(fs::exists(root_ / "c" / "plots" / "gnuplot.log"));
  // fig2_c crosses the singularity: a bounded-law interval within the first seconds
  const std::string intervals = readFile(root_ / "c" / "plots" / "law_intervals.dat");
  EXPECT_NE(intervals.find(" bounded"), std::string::npos) << intervals;
  // --plots is recorded as output.plots in the resolved configuration
  EXPECT_NE(readFile(root_ / "c" / "config.resolved.yaml").find("plots: true"), std::string::npos);
}

TEST_F(Plots, NoPlotsUnlessAsked) {
  ASSERT_EQ(runA().status, 0) << runA().output;
  EXPECT_TRUE(fs::exists(root_ / "a" / "log.csv"));
  EXPECT_FALSE(fs::exists(root_ / "a" / "plots"));
}

TEST_F(Plots, OutputPlotsKeyWritesTheFigures) {
  const fs::path out = root_ / "key";
  const Result r = runEpiservo("run " + scenario("fig4_a.yaml") +
                               " --set sim.duration_s=10 --set output.plots=true --no-progress --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  expectRunFigures(out);
}

TEST_F(Plots, WriteRunPlotsOnAnExistingRunDirectory) {
  ASSERT_EQ(runA().status, 0) << runA().output;
  app::PlotOptions o;
  o.svg = false;
  o.max_points = 1000;  // 3001 rows: the time plots are drawn from a min/max envelope
  app::writeRunPlots((root_ / "a").string(), o);
  for (const std::string& f : kFigures) {
    EXPECT_TRUE(fs::exists(root_ / "a" / "plots" / (f + ".png"))) << f;
    EXPECT_GT(fs::file_size(root_ / "a" / "plots" / (f + ".png")), 8000u) << f;
    EXPECT_FALSE(fs::exists(root_ / "a" / "plots" / (f + ".svg"))) << f;
  }
  EXPECT_FALSE(fs::exists(root_ / "a" / "plots" / "series.csv"));  // the envelope is temporary
  fs::remove_all(root_ / "a" / "plots");
}

// `episervo plot RUN_DIR` and the README's by-hand path both draw the figures of a plain run
// (written without --plots: no law_intervals.dat, the shading comes from log.csv).
TEST_F(Plots, PlotCommandAndTheByHandScriptDrawAPlainRun) {
  ASSERT_EQ(runB().status, 0) << runB().output;
  const fs::path dir = root_ / "b";
  const Result r = runEpiservo("plot " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  expectRunFigures(dir);
  fs::remove_all(dir / "plots");
  const std::string cmd = "cd " + std::string(EPISERVO_SOURCE_DIR) + " && gnuplot -e \"run_dir='" + dir.string() +
                          "'\" src/scripts/plot-run.gp 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"path.png", "epipoles.png", "states.png", "inputs.png"}) {
    EXPECT_TRUE(fs::exists(dir / "plots" / f)) << f;
    EXPECT_GT(fs::file_size(dir / "plots" / f), 8000u) << f;
  }
  fs::remove_all(dir / "plots");
  // Not a run folder: bad input, one line.
  const Result bad = runEpiservo("plot " + root_.string() + "/no_such_run");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_EQ(std::count(bad.output.begin(), bad.output.end(), '\n'), 1) << bad.output;
}

TEST_F(Plots, ComparisonOfTwoRuns) {
  ASSERT_EQ(runA().status, 0) << runA().output;
  ASSERT_EQ(runB().status, 0) << runB().output;
  const fs::path prefix = root_ / "cmp" / "fig2";
  app::writeComparisonPlots({(root_ / "b").string(), (root_ / "a").string()}, {"(-4, -14, 0°)", "(-3, -8, -30°)"},
                           prefix.string());
  expectFigure(prefix.string() + "_paths.png", prefix.string() + "_paths.svg");
  expectFigure(prefix.string() + "_epipoles.png", prefix.string() + "_epipoles.svg");
  EXPECT_FALSE(fs::exists(prefix.string() + "_gnuplot.log"));
  // the labels reach the figure
  EXPECT_NE(readFile(prefix.string() + "_paths.svg").find("-3, -8, -30"), std::string::npos);
  // labels: none (scenario names) or one per run
  app::PlotOptions thin;
  thin.max_points = 1000;
  EXPECT_NO_THROW(app::writeComparisonPlots({(root_ / "a").string()}, {}, (root_ / "cmp" / "one").string(), thin));
  EXPECT_TRUE(fs::exists(root_ / "cmp" / "one_paths.png"));
  EXPECT_THROW(app::writeComparisonPlots({(root_ / "a").string()}, {"x", "y"}, prefix.string()), std::invalid_argument);
  EXPECT_THROW(app::writeComparisonPlots({}, {}, prefix.string()), std::invalid_argument);
}

TEST_F(Plots, ADirectoryWithoutLogIsAClearError) {
  const fs::path empty = root_ / "empty";
  fs::create_directories(empty);
  try {
    app::writeRunPlots(empty.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no log.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(empty.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(empty / "plots"));
  EXPECT_THROW(app::writeRunPlots((root_ / "does-not-exist").string()), std::runtime_error);
  EXPECT_THROW(app::writeComparisonPlots({empty.string()}, {}, (root_ / "cmp2" / "x").string()), std::runtime_error);
  // a log.csv without the needed columns names the column
  std::ofstream(empty / "log.csv") << "t_s,x_m\n0,1\n";
  try {
    app::writeRunPlots(empty.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("z_m"), std::string::npos) << e.what();
  }
}

TEST_F(Plots, MissingGnuplotIsNamedAndTheRunIsKept) {
  ASSERT_EQ(runA().status, 0) << runA().output;
  app::PlotOptions o;
  o.gnuplot = "/nonexistent/gnuplot";
  EXPECT_FALSE(app::gnuplotAvailable(o));
  try {
    app::writeRunPlots((root_ / "a").string(), o);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root_ / "a" / "plots"));  // nothing half-written
  EXPECT_TRUE(fs::exists(root_ / "a" / "log.csv"));

  // On the command line: a warning on stderr, exit 0, and the run directory complete.
  const fs::path out = root_ / "nognuplot";
  const Result r = runEpiservo("run " + scenario("fig2_a.yaml") + " --set sim.duration_s=5 --no-progress --plots --out " +
                                   out.string(),
                               "EPISERVO_GNUPLOT=/nonexistent/gnuplot");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gnuplot"), std::string::npos) << r.output;
  for (const char* f : {"log.csv", "summary.json", "config.resolved.yaml"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "plots"));
}

TEST_F(Plots, AFailingScriptIsReportedWithGnuplotsMessage) {
  ASSERT_EQ(runA().status, 0) << runA().output;
  const fs::path dir = root_ / "broken-scripts";
  fs::create_directories(dir);
  std::ofstream(dir / "plot-run.gp") << "plot sin(x) with no_such_style\n";
  app::PlotOptions o;
  o.script_dir = dir.string();
  try {
    app::writeRunPlots((root_ / "a").string(), o);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gnuplot failed"), std::string::npos) << what;
    EXPECT_NE(what.find("no_such_style"), std::string::npos) << what;  // gnuplot's own message
  }
  EXPECT_FALSE(fs::exists(root_ / "a" / "plots"));
}

TEST_F(Plots, ScriptsAreFound) {
  EXPECT_TRUE(fs::exists(app::findPlotScript("plot-run.gp")));
  EXPECT_TRUE(fs::exists(app::findPlotScript("plot-compare.gp")));
  app::PlotOptions o;
  o.script_dir = (root_ / "nowhere").string();
  try {
    app::findPlotScript("plot-run.gp", o);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("plot-run.gp"), std::string::npos) << e.what();
  }
}

}  // namespace
