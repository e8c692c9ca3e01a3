// Fault injection in the closed loop (issue #7, `faults.*`, sim/faults.h). For each fault kind a
// run that completes, whose log shows the events at the configured times, with every command
// finite and within robot.max_v_mps / max_w_radps, and the behaviour the README's "Limits and
// failure behaviour" promises (a dropped frame keeps the last measurement, a frozen image and a
// NaN give `hold`, feature loss gives refused estimates and `hold` but never `stop`). Then the
// Fig. 2 cases on estimated epipoles (as in test_estimated_loop.cpp) with 10 % dropped frames
// and with a 2 s burst of 20 % outliers, and the determinism of the faults.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "episervo/io/log_csv.h"
#include "episervo/io/summary_json.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/epipole_sensor.h"
#include "episervo/sim/faults.h"
#include "episervo/sim/simulation.h"

namespace sim = episervo::sim;
namespace io = episervo::io;
using episervo::control::Law;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.01;
constexpr double kPeriod = 1.0 / 30.0;  // camera.rate_hz default

const std::string kSource = EPISERVO_SOURCE_DIR;

struct Row {
  double t;
  bool frame, valid;
  std::uint32_t faults, flags;
  std::string refusal;
  Law law;
  double ecx, etx, v, w, v_cmd, w_cmd;
  episervo::geometry::Pose2 pose;
};

struct Trace {
  sim::RunSummary summary;
  std::vector<Row> rows;
};

Trace run(const std::string& scenario, std::vector<std::string> overrides, bool estimated) {
  if (estimated) {
    overrides.insert(overrides.begin(), {"epipoles.source=estimated", "scene=" + kSource + "/scenes/default.yaml"});
  }
  const sim::Scenario sc = io::loadScenario(kSource + "/config/scenarios/" + scenario + ".yaml", overrides);
  episervo::vision::Scene scene;
  if (estimated) scene = io::loadScene(sc.scene);
  sim::Simulation s(sc, estimated ? &scene : nullptr);
  Trace out;
  out.rows.reserve(static_cast<std::size_t>(s.stepCount()));
  out.summary = s.run([&](const sim::StepRecord& r) {
    out.rows.push_back(Row{r.t, r.estimate.frame, r.measurement_valid, r.faults, r.estimate.flags,
                           r.estimate.refusal ? r.estimate.refusal : "", r.law, r.measured.ecx, r.measured.etx,
                           r.applied.v, r.applied.w, r.commanded.v, r.commanded.w, r.pose});
  });
  return out;
}

/// The robot never receives NaN or a command beyond its limits, and never moves on no measurement.
void expectSafe(const Trace& r, const std::string& what) {
  long bad = 0, beyond = 0, moving_blind = 0;
  for (const Row& row : r.rows) {
    if (!std::isfinite(row.v) || !std::isfinite(row.w) || !std::isfinite(row.v_cmd) || !std::isfinite(row.w_cmd)) ++bad;
    if (std::fabs(row.v) > 1.2 + 1e-12 || std::fabs(row.w) > 2.0 + 1e-12) ++beyond;
    if (!row.valid && (row.v != 0.0 || row.w != 0.0)) ++moving_blind;
  }
  EXPECT_EQ(bad, 0) << what << ": non-finite commands";
  EXPECT_EQ(beyond, 0) << what << ": commands beyond the limits";
  EXPECT_EQ(moving_blind, 0) << what << ": moved on an invalid measurement";
  EXPECT_EQ(static_cast<long>(r.rows.size()), r.summary.steps) << what << ": the run completes";
}

long countRows(const Trace& r, std::uint32_t bit) {
  long n = 0;
  for (const Row& row : r.rows) n += (row.faults & bit) != 0;
  return n;
}

/// Index of the first row at or after `from` that takes a frame without `bit`.
std::size_t nextFrameWithout(const Trace& r, std::size_t from, std::uint32_t bit) {
  for (std::size_t i = from; i < r.rows.size(); ++i)
    if (r.rows[i].frame && !(r.rows[i].faults & bit)) return i;
  return r.rows.size();
}

/// Checks an interval fault: the frames taken in [start, start + duration) and only those carry
/// `bit`; from the first of them to the first frame after the interval the task holds (zero
/// command); that frame resumes servoing. Returns the number of faulted frames.
long expectHeldInterval(const Trace& r, std::uint32_t bit, double start, double duration, const std::string& what) {
  long faulted = 0;
  std::size_t first = r.rows.size();
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const Row& row = r.rows[i];
    const bool inside = row.t + 1e-9 >= start && row.t + 1e-9 < start + duration;
    if (row.faults & bit) {
      EXPECT_TRUE(inside) << what << " at t = " << row.t;
      ++faulted;
      if (first == r.rows.size()) first = i;
    } else if (inside && row.frame) {
      ADD_FAILURE() << what << ": a frame at t = " << row.t << " inside the interval without the fault";
    }
  }
  EXPECT_GT(faulted, 0) << what;
  if (first == r.rows.size()) return faulted;
  const std::size_t resume = nextFrameWithout(r, first, bit);
  EXPECT_LT(resume, r.rows.size()) << what << ": never resumed";
  for (std::size_t i = first; i < resume && i < r.rows.size(); ++i) {
    EXPECT_EQ(r.rows[i].law, Law::Hold) << what << " at t = " << r.rows[i].t;
    EXPECT_EQ(r.rows[i].v, 0.0);
    EXPECT_EQ(r.rows[i].w, 0.0);
  }
  if (resume < r.rows.size()) {
    EXPECT_NE(r.rows[resume].law, Law::Hold) << what << ": the next valid frame resumes, t = " << r.rows[resume].t;
    EXPECT_GE(r.rows[resume].t + 1e-9, start + duration) << what;
  }
  for (const Row& row : r.rows) EXPECT_NE(row.law, Law::Stop) << what << " at t = " << row.t;
  return faulted;
}

/// One NaN, at the first frame at or after `at`, held until the next frame. Returns its row.
std::size_t expectSingleNanHeld(const Trace& r, double at) {
  expectSafe(r, "nan");
  EXPECT_EQ(countRows(r, sim::kFaultNan), 1);
  std::size_t k = 0;
  while (k < r.rows.size() && !(r.rows[k].faults & sim::kFaultNan)) ++k;
  if (k == r.rows.size()) return k;
  EXPECT_GE(r.rows[k].t + 1e-9, at);
  EXPECT_LT(r.rows[k].t, at + kPeriod + kDt);
  EXPECT_TRUE(std::isnan(r.rows[k].ecx));
  expectHeldInterval(r, sim::kFaultNan, r.rows[k].t, 1e-6, "nan");
  return k;
}

}  // namespace

// ---------------------------------------------------------------------------
// Analytic source: the frame faults make the analytic measurement a camera frame at 30 Hz.

TEST(FaultsAnalytic, DroppedFramesKeepTheLastMeasurementAndFollowTheSeed) {
  const Trace a = run("fig2_a", {"faults.drop_probability=0.1"}, false);
  expectSafe(a, "drop 10 %");
  long frames_due = 0, dropped = 0;
  for (std::size_t i = 1; i < a.rows.size(); ++i) {
    const Row& row = a.rows[i];
    if (row.faults & sim::kFaultDropped) {
      ++dropped;
      EXPECT_FALSE(row.frame) << "a dropped frame is not taken, t = " << row.t;
    }
    if (row.frame || (row.faults & sim::kFaultDropped)) ++frames_due;
    if (!row.frame) {  // zero-order hold: the task receives the previous row's measurement
      EXPECT_EQ(row.ecx, a.rows[i - 1].ecx) << row.t;
      EXPECT_EQ(row.etx, a.rows[i - 1].etx) << row.t;
    }
  }
  EXPECT_EQ(frames_due, 3600);  // frames 1..3600 of 120 s at 30 Hz
  // Binomial(3600, 0.1): mean 360, sd 18; 5 sd.
  EXPECT_NEAR(static_cast<double>(dropped), 360.0, 90.0);
  EXPECT_EQ(a.summary.faults.by_kind[0], dropped);

  const Trace same = run("fig2_a", {"faults.drop_probability=0.1"}, false);
  const Trace other = run("fig2_a", {"faults.drop_probability=0.1", "sim.seed=2"}, false);
  ASSERT_EQ(same.rows.size(), a.rows.size());
  long differ = 0;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(same.rows[i].faults, a.rows[i].faults);
    EXPECT_EQ(same.rows[i].pose.x, a.rows[i].pose.x);
    differ += other.rows[i].faults != a.rows[i].faults;
  }
  EXPECT_GT(differ, 100) << "another seed drops other frames";
}

TEST(FaultsAnalytic, FrozenFramesAreDetectedAndHeld) {
  const Trace r = run("fig2_a", {"faults.freeze_start_s=20", "faults.freeze_duration_s=1"}, false);
  expectSafe(r, "freeze");
  const long frozen = expectHeldInterval(r, sim::kFaultFrozen, 20.0, 1.0, "freeze");
  EXPECT_EQ(frozen, 30);
  EXPECT_EQ(r.summary.faults.frozen_image_refused, 30) << "every frozen frame refused as stale";
  for (const Row& row : r.rows) {
    if (row.t < 20.0) {
      EXPECT_NE(row.law, Law::Hold) << row.t;
    }
  }
}

TEST(FaultsAnalytic, ANanMeasurementIsHeldUntilTheNextFrame) {
  const Trace r = run("fig2_a", {"faults.nan_at_s=30"}, false);
  const std::size_t k = expectSingleNanHeld(r, 30.0);
  EXPECT_EQ(r.summary.hold_steps, static_cast<long>(nextFrameWithout(r, k, sim::kFaultNan) - k));
}

TEST(FaultsAnalytic, JitteredFramesAreTakenAtTheirJitteredTimes) {
  const double J = 0.016;
  const Trace r = run("fig2_a", {"faults.period_jitter_s=0.016"}, false);
  expectSafe(r, "jitter");
  // The documented rule, applied to the injector's due times (bounded in [-J, J) by the unit
  // tests): frame j is taken at the first control period at or after its due time; frames due
  // within one period are taken once (the robot gets the newest image).
  sim::FaultsConfig c;
  c.period_jitter_s = J;
  sim::FaultInjector due(c, 1, kPeriod);
  std::vector<double> expected;
  long j = 0;
  for (long k = 0; k < static_cast<long>(r.rows.size()); ++k) {
    const double t = k * kDt;
    if (t + 1e-9 < due.dueTime(j)) continue;
    expected.push_back(t);
    while (due.dueTime(j) <= t + 1e-9) ++j;
  }
  std::vector<double> taken;
  long off_schedule = 0;
  for (const Row& row : r.rows) {
    if (!row.frame) continue;
    taken.push_back(row.t);
    if (taken.size() > 1) {
      EXPECT_TRUE(row.faults & sim::kFaultJittered) << row.t;
    }
    // Frame times within J + dt of the 30 Hz grid.
    const double nominal = std::round(row.t / kPeriod) * kPeriod;
    EXPECT_LE(std::fabs(row.t - nominal), J + kDt + 1e-9) << row.t;
    const double unjittered = std::ceil(nominal / kDt - 1e-7) * kDt;
    off_schedule += std::fabs(row.t - unjittered) > 1e-9;
  }
  EXPECT_EQ(taken, expected);
  EXPECT_GT(off_schedule, static_cast<long>(taken.size()) / 2) << "most frames moved by the jitter";
  EXPECT_GT(taken.size(), 3000u);
  std::printf("jitter 16 ms: %zu frames taken of 3601\n", taken.size());
}

TEST(FaultsAnalytic, TheLogAndTheSummaryRecordEachEvent) {
  // log.csv ends with the columns `faults` (bits) and `fault` (name); summary.json counts them.
  const sim::Scenario sc = io::loadScenario(kSource + "/config/scenarios/fig2_a.yaml",
                                            {"sim.duration_s=5", "faults.drop_probability=0.2", "faults.nan_at_s=2"});
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "faults_log.csv").string();
  sim::Simulation s(sc);
  io::LogWriter log(path);
  const sim::RunSummary summary = s.run([&](const sim::StepRecord& r) { log.write(r); });
  log.close();
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  // Columns by name: more columns may follow (log.csv only ever appends).
  const auto split = [](const std::string& row) {
    std::vector<std::string> cells;
    std::stringstream ss(row);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!row.empty() && row.back() == ',') cells.emplace_back();
    return cells;
  };
  const std::vector<std::string> columns = split(header);
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const std::size_t refusal_col = at("refusal"), bits_col = at("faults"), name_col = at("fault");
  ASSERT_LT(name_col, columns.size());
  EXPECT_EQ(bits_col, refusal_col + 1);
  EXPECT_EQ(name_col, refusal_col + 2);
  long dropped = 0, nan = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    ASSERT_EQ(cells.size(), columns.size()) << line;
    const std::string& bits = cells[bits_col];
    const std::string& name = cells[name_col];
    if (name == "dropped") {
      ++dropped;
      EXPECT_EQ(bits, "1");
    } else if (name == "nan") {
      ++nan;
      EXPECT_EQ(bits, "16");
    } else {
      EXPECT_EQ(name, "");
      EXPECT_EQ(bits, "0");
    }
  }
  EXPECT_GT(dropped, 0);
  EXPECT_EQ(nan, 1);
  const nlohmann::json j = nlohmann::json::parse(io::summaryJson(summary, 1.0));
  EXPECT_EQ(j["faults"]["dropped"].get<long>(), dropped);
  EXPECT_EQ(j["faults"]["nan"].get<long>(), 1);
  EXPECT_EQ(j["faults"]["frozen_image_refused"].get<long>(), 0);
}

// ---------------------------------------------------------------------------
// Estimated source: the image faults, and the frame faults on real frames.

TEST(FaultsEstimated, FeatureLossIsRefusedAndHeldButNeverStops) {
  const Trace r = run("fig2_a", {"sim.duration_s=16", "faults.feature_loss_start_s=10", "faults.feature_loss_duration_s=2",
                               "faults.feature_loss_fraction=0.9"},
                    true);
  expectSafe(r, "feature loss");
  const long lost = expectHeldInterval(r, sim::kFaultFeatureLoss, 10.0, 2.0, "feature loss");
  EXPECT_EQ(lost, 60);
  for (const Row& row : r.rows) {
    if (!(row.faults & sim::kFaultFeatureLoss)) continue;
    EXPECT_TRUE(row.flags & sim::kFlagTooFewPoints) << row.t;
    EXPECT_EQ(row.refusal, "too_few_points");
  }
}

TEST(FaultsEstimated, AFrozenImageIsRefusedAndHeld) {
  const Trace r = run("fig2_a", {"sim.duration_s=14", "faults.freeze_start_s=10", "faults.freeze_duration_s=1"}, true);
  expectSafe(r, "frozen image");
  EXPECT_EQ(expectHeldInterval(r, sim::kFaultFrozen, 10.0, 1.0, "frozen image"), 30);
  for (const Row& row : r.rows) {
    if (row.faults & sim::kFaultFrozen) {
      EXPECT_EQ(row.refusal, "frozen_image") << row.t;
    } else if (row.frame) {
      EXPECT_FALSE(row.flags & sim::kFlagFrozenImage) << "no false alarm at t = " << row.t;
    }
  }
  EXPECT_EQ(r.summary.faults.frozen_image_refused, 30);
}

TEST(FaultsEstimated, ANanEpipoleIsHeldUntilTheNextFrame) {
  const Trace r = run("fig2_a", {"sim.duration_s=12", "faults.nan_at_s=10"}, true);
  expectSingleNanHeld(r, 10.0);
}

// The Fig. 2 poses on estimated epipoles (noise-free, scenes/default.yaml), with faults. The
// bounds are the Core ones (sim.converged_x_m, sim.converged_phi_deg: |x| <= 1 cm, |phi| <= 0.5 deg),
// tighter than the 2 cm, 1 deg of the noise-free test of test_estimated_loop.cpp: measured, the
// faulted runs end within 5.8 mm and 0.37 deg (README "Limits and failure behaviour").
class FaultsFig2 : public ::testing::TestWithParam<const char*> {};

void expectConverged(const Trace& r, const std::string& what) {
  expectSafe(r, what);
  EXPECT_LE(r.summary.max_z_m, 0.01) << what << ": never past the target";
  EXPECT_LE(std::fabs(r.summary.final_pose.x), 0.01) << what;
  EXPECT_LE(std::fabs(r.summary.final_pose.phi), 0.5 * kDeg) << what;
  EXPECT_TRUE(r.summary.converged) << what;
  EXPECT_EQ(r.summary.faults.frozen_image_refused, 0) << what << ": no false frozen-image alarm";
  std::printf("%s: final x = %.4f m, z = %.3f m, phi = %.3f deg, hold rows %ld\n", what.c_str(),
              r.summary.final_pose.x, r.summary.final_pose.z, r.summary.final_pose.phi / kDeg, r.summary.hold_steps);
}

TEST_P(FaultsFig2, ConvergesWith10PercentDroppedFrames) {
  const Trace r = run(GetParam(), {"faults.drop_probability=0.1"}, true);
  expectConverged(r, std::string(GetParam()) + ", 10 % dropped");
  EXPECT_NEAR(static_cast<double>(r.summary.faults.by_kind[0]), 360.0, 90.0);
}

TEST_P(FaultsFig2, ConvergesThroughA2SecondBurstOf20PercentOutliers) {
  // In the middle of the servo (T = 100 s), GC-RANSAC (USAC_ACCURATE), its default 1 px threshold.
  const Trace r = run(GetParam(), {"epipoles.estimator=usac_accurate", "faults.outlier_burst_start_s=50",
                                 "faults.outlier_burst_duration_s=2", "faults.outlier_burst_ratio=0.2"},
                    true);
  expectConverged(r, std::string(GetParam()) + ", 20 % outliers for 2 s");
  EXPECT_EQ(r.summary.faults.by_kind[3], 60);  // frames at 50 s .. 52 s
  for (const Row& row : r.rows) {
    if (row.faults & sim::kFaultOutlierBurst) {
      EXPECT_TRUE(row.t + 1e-9 >= 50.0 && row.t + 1e-9 < 52.0) << row.t;
    }
  }
}

TEST_P(FaultsFig2, TheEightPointMethodHoldsThroughTheBurstAndConverges) {
  // The default, non-robust FM_8POINT fits the burst's garbage: inlier RMS Sampson distance of
  // 16-36 px against < 1e-10 px without it. The residual gate (epipoles.max_sampson_rms_px, 8 px)
  // refuses every burst frame (hold, zero command), and the servo resumes after it.
  const Trace r = run(GetParam(), {"faults.outlier_burst_start_s=50", "faults.outlier_burst_duration_s=2",
                                 "faults.outlier_burst_ratio=0.2"},
                    true);
  expectConverged(r, std::string(GetParam()) + ", fm_8point, 20 % outliers for 2 s");
  int burst_frames = 0;
  for (const Row& row : r.rows) {
    if (!(row.faults & sim::kFaultOutlierBurst)) continue;
    ++burst_frames;
    EXPECT_TRUE(row.flags & sim::kFlagHighResidual) << row.t;
    EXPECT_EQ(row.refusal, "high_residual") << row.t;
    EXPECT_EQ(row.law, Law::Hold) << row.t;
  }
  EXPECT_EQ(burst_frames, 60);
  EXPECT_NE(r.rows.back().law, Law::Stop);
}

INSTANTIATE_TEST_SUITE_P(Poses, FaultsFig2, ::testing::Values("fig2_a", "fig2_b", "fig2_c"));
