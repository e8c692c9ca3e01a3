// episervo reproduce --quick: every run of Section VI, the comparison figures and report.md.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "episervo/app/plots.h"
#include "read_file.h"
#include "run_episervo.h"

namespace fs = std::filesystem;

namespace {

using episervo::test::Result;
using episervo::test::runEpiservo;

using episervo::test::readFile;

bool isPng(const fs::path& p) {
  const std::string s = readFile(p);
  return s.size() > 8 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

fs::path tempDir(const std::string& tag) {
  std::string pattern = (fs::temp_directory_path() / ("episervo-repro-" + tag + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data())) return {};
  return pattern;
}

}  // namespace

TEST(Reproduce, QuickRunsEverythingAndWritesTheReport) {
  if (!episervo::app::gnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path tmp = tempDir("quick");
  ASSERT_FALSE(tmp.empty());
  const fs::path out = tmp / "out";
  const Result r = runEpiservo("reproduce --quick --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;

  const std::string report = readFile(out / "report.md");
  EXPECT_NE(report.find("Table I"), std::string::npos);
  EXPECT_NE(report.find("(1) Crossing"), std::string::npos);
  EXPECT_NE(report.find("(4) Image noise"), std::string::npos);
  // Honest report (issue 12): the noise claim states its bounds, Table I its ratios and trends,
  // and every case short of its bounds is listed with its outcome.
  EXPECT_NE(report.find("1 cm and 0.5°"), std::string::npos);
  EXPECT_NE(report.find("ours / paper"), std::string::npos);
  EXPECT_NE(report.find("Trends"), std::string::npos);
  EXPECT_NE(report.find("## Cases that did not reach their bounds"), std::string::npos);

  for (const char* prefix : {"fig2", "fig2_estimated", "fig4", "fig5", "fig6"})
    for (const char* kind : {"_paths.png", "_epipoles.png"}) {
      const fs::path f = out / "figures" / (std::string(prefix) + kind);
      EXPECT_TRUE(isPng(f)) << f;
      EXPECT_NE(report.find("figures/" + f.filename().string()), std::string::npos) << f;
    }
  for (const char* f : {"fig3_states.png", "fig3_inputs.png"}) {
    EXPECT_TRUE(isPng(out / "figures" / f)) << f;
    EXPECT_NE(report.find(std::string("figures/") + f), std::string::npos) << f;
  }

  const std::vector<std::string> analytic = {"fig2_a",       "fig2_b",       "fig2_c",       "fig4_a",
                                             "fig4_b",       "table1_f4_d8", "table1_f6_d8", "table1_f8_d8",
                                             "table1_f6_d15", "table1_f6_d20"};
  const std::vector<std::string> estimated = {"fig2_a_estimated", "fig2_b_estimated", "fig2_c_estimated",
                                              "fig6_noise"};
  for (const auto& group : {analytic, estimated})
    for (const auto& c : group) {
      const fs::path run = out / "runs" / c;
      ASSERT_TRUE(fs::exists(run / "summary.json")) << c;
      EXPECT_TRUE(isPng(run / "plots" / "path.png")) << c;
      EXPECT_NE(report.find("`" + c + "`"), std::string::npos) << c;
    }
  for (const auto& c : analytic) {
    const auto j = nlohmann::json::parse(readFile(out / "runs" / c / "summary.json"));
    EXPECT_TRUE(j.at("converged").get<bool>()) << c;
    if (j.at("outcome").get<std::string>() != "converged")
      EXPECT_NE(report.find("- `" + c + "`: **" + j.at("outcome").get<std::string>() + "**"), std::string::npos) << c;
  }
  // The depth-correction section: every case with and without step 2, and its own scenario.
  EXPECT_NE(report.find("## Depth correction"), std::string::npos);
  for (const auto& group : {analytic, estimated})
    for (const auto& c : group) {
      const auto j = nlohmann::json::parse(readFile(out / "runs" / (c + "_depth") / "summary.json"));
      EXPECT_EQ(j.at("depth_correction").get<std::string>(), "started") << c;
      const auto k = nlohmann::json::parse(readFile(out / "runs" / c / "summary.json"));
      EXPECT_EQ(k.at("depth_correction").get<std::string>(), "off") << c;
    }
  {
    const auto with = nlohmann::json::parse(readFile(out / "runs" / "depth_correction" / "summary.json"));
    const auto without = nlohmann::json::parse(readFile(out / "runs" / "depth_correction_off" / "summary.json"));
    // Step 2 leaves the lateral error of step 1 seen along the bearing from C0 = (-2, -25): |x| * 25 / 2
    // (at dt = 20 ms step 1 leaves about 1.4 cm of x, hence about 17 cm of depth, against 2.8 m without).
    const double z_with = std::fabs(with.at("final").at("z_m").get<double>());
    const double x_with = std::fabs(with.at("final").at("x_m").get<double>());
    EXPECT_LE(z_with, x_with * 25.0 / 2.0 + 0.01);
    EXPECT_GE(std::fabs(without.at("final").at("z_m").get<double>()), 1.0);
    EXPECT_LE(z_with, 0.1 * std::fabs(without.at("final").at("z_m").get<double>()));
    EXPECT_NE(report.find("| `depth_correction` |"), std::string::npos);
  }
  // The switching comparison (issue 13): every paper case again with the default (saturation), side by
  // side with the paper's sign; the inputs figures of both (Table I's cases without plots). The analytic
  // cases converge with at most 20 reversals of v and of w, where the paper's law reverses hundreds of
  // times even at dt = 20 ms.
  EXPECT_NE(report.find("## Switching: the paper's sign and the default (saturation) side by side"), std::string::npos);
  for (const auto& group : {analytic, estimated})
    for (const auto& c : group) {
      const fs::path run = out / "runs" / (c + "_smooth");
      ASSERT_TRUE(fs::exists(run / "summary.json")) << c;
      EXPECT_NE(readFile(run / "config.resolved.yaml").find("switching: saturation"), std::string::npos) << c;
      EXPECT_NE(readFile(out / "runs" / c / "config.resolved.yaml").find("switching: sign"), std::string::npos) << c;
      if (c.rfind("table1_", 0) != 0) {
        EXPECT_TRUE(isPng(run / "plots" / "inputs.png")) << c;
        EXPECT_NE(report.find("runs/" + c + "_smooth/plots/inputs.png"), std::string::npos) << c;
        EXPECT_NE(report.find("runs/" + c + "/plots/inputs.png"), std::string::npos) << c;
      }
    }
  for (const auto& c : analytic) {
    const auto smooth = nlohmann::json::parse(readFile(out / "runs" / (c + "_smooth") / "summary.json"));
    const auto sign = nlohmann::json::parse(readFile(out / "runs" / c / "summary.json"));
    EXPECT_TRUE(smooth.at("converged").get<bool>()) << c;
    EXPECT_LE(smooth.at("reversals_v").get<long>(), 20) << c;
    EXPECT_LE(smooth.at("reversals_w").get<long>(), 20) << c;
    EXPECT_GT(sign.at("reversals_w").get<long>(), 100) << c;
  }
  // Keeping the scene in view (issue 14): each start with the paper's references and with the FOV-aware
  // servo, on the room scene, side by side in one figure; the paper's cases themselves keep fov_aware: false.
  EXPECT_NE(readFile(out / "runs" / "fig2_a" / "config.resolved.yaml").find("fov_aware: false"), std::string::npos);
  EXPECT_NE(report.find("## Keeping the scene in view: the paper's law and the FOV-aware servo side by side"),
            std::string::npos);
  for (const char* start : {"issue", "fig2_a", "fig2_b", "fig2_c"}) {
    const std::string prefix = std::string("fov_") + start;
    const auto paper = nlohmann::json::parse(readFile(out / "runs" / (prefix + "_paper") / "summary.json"));
    const auto aware = nlohmann::json::parse(readFile(out / "runs" / (prefix + "_aware") / "summary.json"));
    EXPECT_NE(readFile(out / "runs" / (prefix + "_aware") / "config.resolved.yaml").find("fov_aware: true"),
              std::string::npos);
    EXPECT_GE(aware.at("min_visible").get<int>(), 0) << prefix << ": the room scene is in the run";
    EXPECT_TRUE(aware.at("converged").get<bool>()) << prefix;
    // The bound for the FOV-aware servo: never fewer than 12 landmarks in view. The paper's law
    // from the same-sign start swings the scene out of the image (fewer than epipoles.min_points);
    // from the Fig. 2 starts (opposite signs) it keeps the scene too.
    EXPECT_GE(aware.at("min_visible").get<int>(), 12) << prefix;
    if (prefix == "fov_issue") EXPECT_LT(paper.at("min_visible").get<int>(), 8) << prefix;
    EXPECT_NE(report.find("figures/" + prefix + ".png"), std::string::npos) << prefix;
    // The figure, read back: plot-fov.gp's 1500 x 900 canvas, not blank, and in the map panel (a) (the
    // left 565 px, up to the legend) both paths in their colours, the FOV-aware one solid #0072B2 and
    // the paper's dashed #D55E00 over it (within 40 per channel: the core of a 2.6 px anti-aliased line).
    // Only the paths are drawn in these colours there (the field-of-view wedges are in lighter tints, more
    // than 80 away in a channel), and a path of 6 m at about 25 px/m has more than 150 such pixels even
    // half covered by the other's dashes.
    const cv::Mat fig = cv::imread((out / "figures" / (prefix + ".png")).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(fig.empty()) << prefix;
    EXPECT_EQ(fig.cols, 1500);
    EXPECT_EQ(fig.rows, 900);
    cv::Scalar mean, stddev;
    cv::meanStdDev(fig, mean, stddev);
    EXPECT_GT(stddev[0], 10.0) << prefix << ": blank";
    const cv::Mat map = fig(cv::Rect(0, 0, 565, 900));
    const auto count = [&](int r, int g, int b) {
      cv::Mat mask;
      cv::inRange(map, cv::Scalar(b - 40, g - 40, r - 40), cv::Scalar(b + 40, g + 40, r + 40), mask);
      return cv::countNonZero(mask);
    };
    EXPECT_GT(count(0x00, 0x72, 0xB2), 150) << prefix << ": the FOV-aware path";
    EXPECT_GT(count(0xD5, 0x5E, 0x00), 150) << prefix << ": the paper's path";
  }
  // index.html: the report, the figures and every case, with links that resolve.
  {
    const std::string index = readFile(out / "index.html");
    EXPECT_NE(index.find("href=\"report.md\""), std::string::npos);
    EXPECT_NE(index.find("src=\"figures/fig2_paths.png\""), std::string::npos);
    for (const auto& group : {analytic, estimated})
      for (const auto& c : group) {
        EXPECT_NE(index.find("href=\"runs/" + c + "/summary.json\""), std::string::npos) << c;
        EXPECT_NE(index.find("href=\"runs/" + c + "/plots/path.png\""), std::string::npos) << c;
        EXPECT_NE(index.find("href=\"runs/" + c + "_depth/summary.json\""), std::string::npos) << c;
      }
    EXPECT_EQ(index.find("did not run"), std::string::npos);
  }
  // Quick mode: the runs used dt = 20 ms.
  const auto j = nlohmann::json::parse(readFile(out / "runs" / "fig2_a" / "summary.json"));
  EXPECT_EQ(j.at("steps").get<long>(), 6001);

  std::error_code ec;
  fs::remove_all(tmp, ec);
}

TEST(Reproduce, BadSourceDirIsBadInput) {
  const fs::path tmp = tempDir("bad");
  ASSERT_FALSE(tmp.empty());
  const Result r = runEpiservo("reproduce --quick --source-dir " + (tmp / "nowhere").string() + " --out " +
                               (tmp / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("config/scenarios"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp / "out" / "report.md"));
  std::error_code ec;
  fs::remove_all(tmp, ec);
}
