// The run page (index.html of a run with images): self-contained, its inline data the run's,
// the outcome in words; and, when Debian's `chromium` is installed, the page loaded headless
// as a user opens it: the video element reports the run's duration, the slider (through the
// #t= fragment the page honours) moves the cursor on the plots, and a screenshot is not blank.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "episervo/app/run_command.h"
#include "episervo/app/run_page.h"
#include "episervo/sim/scenario.h"

namespace fs = std::filesystem;

namespace {

const std::string kSource = EPISERVO_SOURCE_DIR;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// stdout of a shell command ("" if it cannot start).
std::string capture(const std::string& cmd) {
  std::string out;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  pclose(pipe);
  return out;
}

/// The value of attribute \p name in the first element of \p html whose id is \p id ("" if none).
std::string attribute(const std::string& html, const std::string& id, const std::string& name) {
  const std::size_t at = html.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const std::size_t begin = html.rfind('<', at), end = html.find('>', at);
  const std::string tag = html.substr(begin, end - begin);
  std::smatch m;
  if (!std::regex_search(tag, m, std::regex("\\s" + name + "=\"([^\"]*)\""))) return "";
  return m[1];
}

double number(const std::string& s) { return s.empty() ? std::nan("") : std::strtod(s.c_str(), nullptr); }

/// One short run with images shared by the tests: the default scenario as shipped (the whole
/// pipeline: the room scene, sigma = 0.5 px, estimated epipoles, images every 20 control periods as
/// JPEG, plots) shortened to 10 s: 51 frames (0.2 s apart), a 5 fps video of 10.2 s.
class RunPage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("episervo_run_page_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    episervo::app::RunOptions o;
    o.scenario_path = kSource + "/config/scenarios/default.yaml";
    o.overrides = {"sim.duration_s=10"};
    o.out_dir = (*dir_ / "run").string();
    std::ostringstream out, err;
    status_ = episervo::app::runScenario(o, out, err);
    err_ = new std::string(err.str());
    out_ = new std::string(out.str());
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete err_;
    delete out_;
  }
  static fs::path run() { return *dir_ / "run"; }
  static nlohmann::json data() {
    const std::string html = readFile(run() / "index.html");
    const std::string open = "<script id=\"episervo-data\" type=\"application/json\">";
    const std::size_t begin = html.find(open) + open.size();
    return nlohmann::json::parse(html.substr(begin, html.find("</script>", begin) - begin));
  }
  static fs::path* dir_;
  static std::string* err_;
  static std::string* out_;
  static int status_;
};
fs::path* RunPage::dir_ = nullptr;
std::string* RunPage::err_ = nullptr;
std::string* RunPage::out_ = nullptr;
int RunPage::status_ = -1;

TEST_F(RunPage, IsSelfContainedAndCarriesTheRunsData) {
  ASSERT_EQ(status_, 0) << *err_;
  // The only line on stderr: the disk-use estimate printed after the first frame (README, images).
  EXPECT_EQ(err_->rfind("episervo: images: about ", 0), 0u) << *err_;
  EXPECT_EQ(std::count(err_->begin(), err_->end(), '\n'), 1) << *err_;
  ASSERT_TRUE(fs::is_regular_file(run() / "index.html"));
  const std::string html = readFile(run() / "index.html");
  // No network: nothing loaded from elsewhere (the SVG namespace is a name, not a request).
  std::string rest = html;
  for (std::size_t at; (at = rest.find("http://www.w3.org/2000/svg")) != std::string::npos;) rest.erase(at, 26);
  EXPECT_EQ(rest.find("http://"), std::string::npos);
  EXPECT_EQ(rest.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);

  const nlohmann::json d = data();
  EXPECT_EQ(d["name"], "default");
  EXPECT_EQ(d["frames"]["t"].size(), 51u);
  EXPECT_DOUBLE_EQ(d["frames"]["t"][25].get<double>(), 5.0);
  EXPECT_EQ(d["video"]["file"], "video.mp4");
  EXPECT_EQ(d["video"]["fourcc"], "avc1");
  EXPECT_DOUBLE_EQ(d["video"]["fps"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(d["video"]["duration_s"].get<double>(), 10.2);
  // 1001 rows <= 1500: every row, the last at t = 10 s.
  ASSERT_EQ(d["series"]["t"].size(), 1001u);
  EXPECT_DOUBLE_EQ(d["series"]["t"].back().get<double>(), 10.0);
  for (const char* k : {"ecx", "etx", "ecx_ref", "etx_ref", "v", "w", "x", "z", "phi_deg"})
    EXPECT_EQ(d["series"][k].size(), 1001u) << k;
  EXPECT_DOUBLE_EQ(d["series"]["x"][0].get<double>(), -3.0);  // the default start (-3, -8, -30 deg)
  EXPECT_DOUBLE_EQ(d["series"]["phi_deg"][0].get<double>(), -30.0);
  EXPECT_EQ(d["config"].get<std::string>(), readFile(run() / "config.resolved.yaml"));
  const nlohmann::json summary = nlohmann::json::parse(readFile(run() / "summary.json"));
  EXPECT_EQ(d["summary"]["converged"], summary["converged"]);
  EXPECT_EQ(d["summary"]["steps"], summary["steps"]);
  // 10 s is too short to reach the target from 8 m: the page says so.
  EXPECT_EQ(d["converged"], false);
  EXPECT_EQ(d["outcome"].get<std::string>().rfind("Did not converge: after 10.0 s", 0), 0u) << d["outcome"];
  // The links name files that exist.
  for (const auto& f : d["files"]) EXPECT_TRUE(fs::exists(run() / f["href"].get<std::string>())) << f["href"];
}

// The default scenario is the whole pipeline (README, "The two commands"): what it ran, and where
// the console says to look, one line per product, each an existing path of the run folder.
TEST_F(RunPage, TheDefaultScenarioRunsTheWholePipelineAndSaysWhereToLook) {
  ASSERT_EQ(status_, 0) << *err_;
  const std::string folder = fs::absolute(run()).lexically_normal().string();
  std::istringstream lines(*out_);
  std::string line;
  std::vector<std::string> printed;
  while (std::getline(lines, line)) printed.push_back(line);
  ASSERT_EQ(printed.size(), 6u) << *out_;
  EXPECT_EQ(printed[0].rfind("default: ", 0), 0u) << printed[0];
  EXPECT_NE(printed[0].find("-> " + folder), std::string::npos) << printed[0];
  const std::vector<std::pair<std::string, std::string>> expected = {{"  run page: ", "index.html"},
                                                                     {"  video:    ", "video.mp4"},
                                                                     {"  figures:  ", "plots/"},
                                                                     {"  images:   ", "images/"},
                                                                     {"  data:     ", "log.csv"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const std::string path = (fs::path(folder) / expected[i].second).string();
    EXPECT_EQ(printed[i + 1].rfind(expected[i].first + path, 0), 0u) << printed[i + 1];
    EXPECT_TRUE(fs::exists(path)) << path;
  }
  // The pieces: estimated epipoles from noisy projections of the room, camera images, the figures.
  const std::string config = readFile(run() / "config.resolved.yaml");
  for (const char* k : {"source: estimated", "estimator: planar_ransac", "handover: resection", "noise_px: 0.5",
                        "depth_correction: true"})
    EXPECT_NE(config.find(k), std::string::npos) << k;
  const nlohmann::json summary = nlohmann::json::parse(readFile(run() / "summary.json"));
  EXPECT_GE(summary["min_visible"].get<int>(), 20) << "the room is in view";
  EXPECT_EQ(summary["hold_steps"].get<int>(), 0) << "every frame measured both epipoles";
  int cams = 0;
  for (const auto& e : fs::directory_iterator(run() / "images"))
    cams += e.path().filename().string().rfind("cam_", 0) == 0;
  EXPECT_EQ(cams, 51);
  EXPECT_TRUE(fs::is_regular_file(run() / "images" / "cam_00050.jpg"));
  for (const char* f : {"path.png", "epipoles.png", "states.png", "inputs.png"})
    EXPECT_GT(fs::file_size(run() / "plots" / f), 10000u) << f;
}

TEST(RunPageOutcome, SaysWhetherAndWhyInWords) {
  episervo::sim::Scenario sc;  // tolerances 1 cm, 0.5 deg
  episervo::sim::RunSummary s;
  s.converged = true;
  s.simulated_time_s = 120.0;
  s.final_pose = {0.002, -0.001, 0.001};
  s.steps = 12001;
  EXPECT_EQ(episervo::app::outcomeInWords(sc, s),
            "Converged: after 120.0 s the robot is at x = 0.2 cm, z = -0.1 cm, phi = 0.06 deg, within |x| <= 1.0 cm "
            "and |phi| <= 0.50 deg of the target, which it did not pass.");
  s.converged = false;
  s.final_pose = {0.05, 0.03, 0.001};
  s.passed_target = true;
  s.max_z_m = 0.031;
  s.hold_steps = 7;
  const std::string w = episervo::app::outcomeInWords(sc, s);
  EXPECT_NE(w.find("Did not converge"), std::string::npos) << w;
  EXPECT_NE(w.find("the lateral error x is too large and the robot passed the target (z reached 3.1 cm)"),
            std::string::npos)
      << w;
  EXPECT_EQ(w.find("heading"), std::string::npos) << w;  // 0.06 deg is within 0.5 deg
  EXPECT_NE(w.find("no valid measurement at 7 of 12001 control periods"), std::string::npos) << w;
}

/// Debian's chromium, headless, as root (no sandbox), offline, with a fresh profile.
class RunPageInChromium : public RunPage {
 protected:
  void SetUp() override {
    if (std::system("command -v chromium >/dev/null 2>&1") != 0)
      GTEST_SKIP() << "chromium is not installed (src/scripts/install-deps.sh installs it): the run page is not "
                      "checked in a browser";
    ASSERT_EQ(status_, 0) << *err_;
    profile_ = *dir_ / ("profile_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(profile_);
  }
  /// `chromium --headless ... ARGS file://.../index.html#FRAGMENT`: stdout. The virtual time
  /// budget (5 s of page time, not wall time) lets the page load, the video's metadata arrive
  /// and the seek complete before the DOM or the screenshot is taken.
  std::string chromium(const std::string& args, const std::string& fragment) const {
    const std::string url = "file://" + fs::absolute(run() / "index.html").string() + "#" + fragment;
    return capture(
        "timeout 60 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
        profile_.string() + " --virtual-time-budget=5000 " + args + " '" + url + "' 2>/dev/null");
  }
  fs::path profile_;
};

TEST_F(RunPageInChromium, PlaysTheVideoAndTheSliderMovesTheCursor) {
  const std::string dom = chromium("--dump-dom", "t=5");
  ASSERT_NE(attribute(dom, "state", "data-ready"), "") << "the page's script did not run:\n" << dom.substr(0, 2000);
  // The video element reports the run's duration: 51 frames at 5 fps (the page's own number;
  // half a frame of tolerance for the container's rounding of the last frame's duration).
  EXPECT_EQ(attribute(dom, "state", "data-video-error"), "");
  EXPECT_EQ(attribute(dom, "state", "data-video-decoded"), "1") << "chromium did not decode a frame of video.mp4";
  EXPECT_NEAR(number(attribute(dom, "state", "data-video-duration")), 10.2, 0.1);
  // #t=5: the slider at frame 25 (t = 5 s), the cursor of the epipoles' plot where t = 5 s is:
  // x0 + 5 / t_end (x_end - x0) (the page rounds the cursor to 0.01 px).
  EXPECT_EQ(attribute(dom, "state", "data-frame"), "25");  // (the slider's value is a property, not in the DOM)
  EXPECT_DOUBLE_EQ(number(attribute(dom, "state", "data-t")), 5.0);
  const double x0 = number(attribute(dom, "plot-epipoles", "data-x0"));
  const double x1 = number(attribute(dom, "plot-epipoles", "data-x1"));
  const double t1 = number(attribute(dom, "plot-epipoles", "data-t1"));
  ASSERT_DOUBLE_EQ(t1, 10.0);
  const double cursor = number(attribute(dom, "cursor-epipoles", "x1"));
  EXPECT_NEAR(cursor, x0 + 5.0 / t1 * (x1 - x0), 0.01);
  EXPECT_GT(cursor - x0, 100.0) << "the cursor did not move from t = 0";
}

TEST_F(RunPageInChromium, ScreenshotIsNotBlank) {
  const fs::path png = *dir_ / "page.png";
  chromium("--hide-scrollbars --window-size=1200,1500 --screenshot=" + png.string(), "t=5");
  const cv::Mat shot = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(shot.empty()) << "no screenshot at " << png;
  EXPECT_EQ(shot.cols, 1200);
  EXPECT_EQ(shot.rows, 1500);
  // A blank (or all-black) page has a standard deviation of 0; the page's white background
  // with text, plots and the video frame gives several tens of grey levels.
  cv::Scalar mean, stddev;
  cv::meanStdDev(shot, mean, stddev);
  EXPECT_GT(stddev[0], 20.0);
  // The video frame is drawn (not a black box): the top-left of the player has the camera view.
  const cv::Mat player = shot(cv::Rect(20, 130, 600, 300));
  cv::meanStdDev(player, mean, stddev);
  EXPECT_GT(stddev[0], 20.0) << "the video area is uniform: no frame was drawn";
}

}  // namespace
