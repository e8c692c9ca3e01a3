// epipoles.source: images end to end, through the episervo executable (the program's renderer, detector,
// matcher): a short run of the Fig. 2 a start on the textured room (config/pixels/fig2_a_images.yaml). The whole
// run (140 s, about 4200 rendered frames) is too heavy for ctest: its result and the 50-start sweep are in the
// README (Pixels in the loop). Here, 4 s (120 frames): the loop is closed on the matches, every frame's
// columns are filled, the epipoles track eq. (5), and the summary reports the frames.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "episervo/io/log_csv.h"
#include "run_episervo.h"

namespace {

namespace fs = std::filesystem;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

TEST(ImagesLoop, ShortRunOfTheFig2aStartClosesTheLoopOnMatchedFeatures) {
  const fs::path out = fs::temp_directory_path() / ("episervo_images_loop_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string scenario = std::string(EPISERVO_SOURCE_DIR) + "/config/pixels/fig2_a_images.yaml";
  const episervo::test::Result r =
      episervo::test::runEpiservo("run " + scenario + " --set sim.duration_s=4 --no-progress --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const episervo::io::LogTable log((out / "log.csv").string());
  const auto frame = log.numbers("frame"), valid = log.numbers("valid"), features = log.numbers("features"),
             matches = log.numbers("matches"), inliers = log.numbers("inliers"),
             share = log.numbers("true_inlier_share"), render = log.numbers("render_ms"),
             detect = log.numbers("detect_ms"), match = log.numbers("match_ms"), estimate = log.numbers("estimate_ms"),
             ecx = log.numbers("ecx_px"), ecx_true = log.numbers("ecx_true_px"), etx = log.numbers("etx_px"),
             etx_true = log.numbers("etx_true_px"), v = log.numbers("v_mps");
  std::vector<double> shares, ecx_errors, etx_errors;
  int frames = 0, accepted = 0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    if (frame[i] != 1.0) continue;
    ++frames;
    EXPECT_EQ(features[i], 1000.0) << i;  // features.max_features: the textured room has more corners
    EXPECT_GE(matches[i], 50.0) << i;
    EXPECT_LE(inliers[i], matches[i]) << i;
    for (const auto* t : {&render, &detect, &match}) EXPECT_GT((*t)[i], 0.0) << i;
    if (valid[i] != 1.0) continue;
    ++accepted;
    EXPECT_GE(estimate[i], 0.0) << i;
    shares.push_back(share[i]);
    ecx_errors.push_back(std::fabs(ecx[i] - ecx_true[i]));
    etx_errors.push_back(std::fabs(etx[i] - etx_true[i]));
  }
  EXPECT_GE(frames, 120);
  EXPECT_GE(accepted, frames * 9 / 10);
  // The depth check: ~98 % of the inliers are geometrically true at this start (measured 0.97-1.0 per frame).
  EXPECT_GE(median(shares), 0.95);
  // The rendered pair at this start gives the epipoles within 0.35 deg (3.7 px, tests/render/test_pixels.cpp);
  // the frames of the first 4 s stay within that of eq. (5) in the median (measured 1-3 px).
  EXPECT_LE(median(ecx_errors), 4.0);
  EXPECT_LE(median(etx_errors), 4.0);
  double max_v = 0.0;
  for (double x : v) max_v = std::max(max_v, std::fabs(x));
  EXPECT_GT(max_v, 0.05);  // the robot was driven (at this start it first backs up at up to 0.1 m/s)
  std::ifstream js(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(js);
  ASSERT_TRUE(summary["pixels"].is_object());
  EXPECT_EQ(summary["pixels"]["frames"].get<int>(), frames);
  EXPECT_GE(summary["pixels"]["true_inlier_share_mean"].get<double>(), 0.9);
  EXPECT_GT(summary["pixels"]["render_ms_mean"].get<double>(), 0.0);
  fs::remove_all(out);
}

}  // namespace
