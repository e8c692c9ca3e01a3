// `episervo compare`'s statistics and findings (app/compare_report.h) on hand-made rows: the
// nearest-rank percentiles, the counts per outcome, the success line, and findings that must and
// must not appear for given numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "episervo/app/compare_report.h"

namespace {

using episervo::app::CompareRow;
using episervo::app::ControllerStats;
using episervo::app::FindingContext;

CompareRow row(const std::string& controller, std::uint64_t trial, double x, const char* outcome, bool success) {
  CompareRow r;
  r.controller = controller;
  r.trial = trial;
  r.ran = true;
  r.success = success;
  r.outcome = outcome;
  r.final_x_m = x;
  r.final_z_m = -2 * x;
  r.final_phi_deg = 0.1;
  r.path_length_m = 10;
  r.settle_time_s = success ? 40 : -1;
  r.max_abs_v_mps = 0.5;
  r.max_abs_w_radps = 0.2;
  r.reversals_w = 1;
  r.reversals_v = 0;
  r.min_visible = 20;
  r.steps = 1000;
  r.wall_time_s = 0.01;  // 10 us per step
  return r;
}

bool hasFinding(const std::vector<std::string>& f, const std::string& text) {
  return std::any_of(f.begin(), f.end(), [&](const std::string& s) { return s.find(text) != std::string::npos; });
}

TEST(CompareReport, NearestRankPercentiles) {
  // 1..10: p50 is the 5th value, p90 the 9th (nearest rank: ceil(p/100 n)).
  const auto q = episervo::app::quantiles({10, 9, 8, 7, 6, 5, 4, 3, 2, 1});
  EXPECT_EQ(q.n, 10u);
  EXPECT_DOUBLE_EQ(q.p50, 5);
  EXPECT_DOUBLE_EQ(q.p90, 9);
  EXPECT_DOUBLE_EQ(q.min, 1);
  EXPECT_DOUBLE_EQ(q.max, 10);
  const auto three = episervo::app::quantiles({0.3, 0.1, 0.2});  // ceil(1.5) = 2nd, ceil(2.7) = 3rd
  EXPECT_DOUBLE_EQ(three.p50, 0.2);
  EXPECT_DOUBLE_EQ(three.p90, 0.3);
  EXPECT_EQ(episervo::app::quantiles({}).n, 0u);
}

TEST(CompareReport, StatisticsPerController) {
  std::vector<CompareRow> rows;
  for (int k = 0; k < 4; ++k) rows.push_back(row("a", k, 0.001 * (k + 1), "converged", true));
  rows.push_back(row("b", 0, -0.5, "failed", false));
  rows.push_back(row("b", 1, 1.5, "lost", false));
  rows.push_back(row("b", 2, 0.004, "converged", true));
  CompareRow not_run;
  not_run.controller = "b";
  not_run.trial = 3;
  not_run.error = "the first estimate was refused";
  rows.push_back(not_run);
  rows.back().wall_time_s = 0.01;
  const auto stats = episervo::app::controllerStats(rows, {"b", "a"});
  ASSERT_EQ(stats.size(), 2u);
  const ControllerStats& b = stats[0];
  EXPECT_EQ(b.controller, "b");  // the order asked for, not the rows'
  EXPECT_EQ(b.trials, 4u);
  EXPECT_EQ(b.ran, 3u);
  EXPECT_EQ(b.successes, 1u);
  const auto count = [&](const char* o) {
    for (const auto& [name, n] : b.outcomes)
      if (name == o) return n;
    return std::size_t(99);
  };
  EXPECT_EQ(count("converged"), 1u);
  EXPECT_EQ(count("failed"), 1u);
  EXPECT_EQ(count("lost"), 1u);
  EXPECT_EQ(count("lateral_only"), 0u);
  EXPECT_EQ(count("error"), 1u);
  // |x| over the 3 that ran: 0.004, 0.5, 1.5: p50 the 2nd, p90 the 3rd; misses 0.5 and 1.5.
  EXPECT_DOUBLE_EQ(b.abs_x_m.p50, 0.5);
  EXPECT_DOUBLE_EQ(b.abs_x_m.p90, 1.5);
  EXPECT_DOUBLE_EQ(b.abs_z_m.p50, 1.0);
  EXPECT_EQ(b.failed_abs_x_m.n, 2u);
  EXPECT_DOUBLE_EQ(b.failed_abs_x_m.min, 0.5);
  EXPECT_DOUBLE_EQ(b.failed_abs_x_m.max, 1.5);
  EXPECT_EQ(b.time_to_reach_s.n, 1u);
  // 4 rows x 0.01 s over the 3000 steps of the 3 that ran.
  EXPECT_NEAR(b.us_per_step, 1e6 * 0.04 / 3000, 1e-9);
  const ControllerStats& a = stats[1];
  EXPECT_EQ(a.successes, 4u);
  EXPECT_DOUBLE_EQ(a.abs_x_m.p50, 0.002);
  EXPECT_DOUBLE_EQ(a.abs_x_m.p90, 0.004);
  EXPECT_EQ(a.min_visible, 20);
}

TEST(CompareReport, FindingsDecidedFromTheNumbers) {
  std::vector<CompareRow> rows;
  for (int k = 0; k < 3; ++k) rows.push_back(row("smc", k, 0.001, "converged", true));
  // ibvs: misses every trial, 0.95 to 2.2 m off.
  for (const double x : {-0.95, 2.2, 1.4}) rows.push_back(row("ibvs", rows.size(), x, "failed", false));
  // two_step: as accurate, but 40 omega reversals per trial against smc's 1, and a view lost.
  for (int k = 0; k < 3; ++k) {
    rows.push_back(row("two_step", k, 0.0012, "converged", true));
    rows.back().reversals_w = 40;
    rows.back().min_visible = 3;
  }
  const auto stats = episervo::app::controllerStats(rows, {"smc", "ibvs", "two_step"});
  const auto f = episervo::app::findings(stats, FindingContext{"|x| <= 0.02 m", 8});
  ASSERT_FALSE(f.empty());
  EXPECT_EQ(
      f[0],
      "smc and two_step meet the criterion (|x| <= 0.02 m) on 3/3; ibvs on 0/3 (its misses end |x| = 0.95–2.2 m off)");
  EXPECT_TRUE(hasFinding(f, "two_step has 40x the p50 ω reversals of smc (40 vs 1)"));
  EXPECT_TRUE(hasFinding(f, "ibvs has 1400x the p50 final |x| of smc"));
  EXPECT_TRUE(hasFinding(f, "two_step loses the scene: as few as 3 landmarks in view"));
  // Must not appear: two_step's |x| is 1.2x smc's (under the 3x threshold), the paths are alike,
  // ibvs's reversals equal smc's, and smc never lost the view.
  EXPECT_FALSE(hasFinding(f, "two_step has 1.2x the p50 final |x|"));
  EXPECT_FALSE(hasFinding(f, "p50 final |x| of two_step"));
  EXPECT_FALSE(hasFinding(f, "path length"));
  EXPECT_FALSE(hasFinding(f, "ibvs has 1.0x"));
  EXPECT_FALSE(hasFinding(f, "smc loses the scene"));
  EXPECT_FALSE(hasFinding(f, "time per step"));  // 10 us each
}

TEST(CompareReport, EqualSuccessIsOneLine) {
  std::vector<CompareRow> rows = {row("a", 0, 0.001, "converged", true), row("b", 0, 0.001, "converged", true)};
  const auto f = episervo::app::findings(episervo::app::controllerStats(rows, {"a", "b"}), FindingContext{"", 8});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0], "every controller meets the criterion on 1/1");
}

TEST(CompareReport, CsvHasOneLinePerRow) {
  std::vector<CompareRow> rows = {row("a", 0, 0.001, "converged", true), row("b", 0, 0.5, "failed", false)};
  rows[1].error = "x,\ny";
  const std::string csv = episervo::app::compareCsv(rows);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_EQ(csv.rfind("controller,trial,seed,x0_m", 0), 0u);
  EXPECT_NE(csv.find("\"x, y\""), std::string::npos);  // quoted, its line break made a space
}

}  // namespace
