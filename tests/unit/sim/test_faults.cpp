// FaultInjector and FrozenImageMonitor (sim/faults.h): the per-frame events, their statistics
// and their determinism, the image faults on correspondences, the stale-image test.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "episervo/sim/faults.h"

namespace sim = episervo::sim;
namespace vision = episervo::vision;

namespace {

constexpr double kPeriod = 1.0 / 30.0;

std::vector<bool> dropPattern(std::uint64_t seed, long frames, double p) {
  sim::FaultsConfig c;
  c.drop_probability = p;
  sim::FaultInjector f(c, seed, kPeriod);
  std::vector<bool> out;
  for (long j = 1; j <= frames; ++j) out.push_back(f.beginFrame(j, j * kPeriod).dropped);
  return out;
}

vision::Correspondences grid(int n) {
  vision::Correspondences m;
  for (int i = 0; i < n; ++i) {
    m.ids.push_back(i);
    m.current.emplace_back(10.0 + 7.0 * i, 20.0 + 3.0 * i);
    m.target.emplace_back(11.0 + 7.0 * i, 21.0 + 3.0 * i);
    m.is_outlier.push_back(0);
  }
  return m;
}

const vision::CameraModel kCamera(600, 600, 640, 480);

/// \p points after the image faults of frame 1 (of \p injector, or of a fresh one of \p c, seed 1).
vision::Correspondences corruptFirstFrame(const sim::FaultsConfig& c, vision::Correspondences points,
                                          sim::FaultInjector* injector = nullptr) {
  sim::FaultInjector fresh(c, 1, kPeriod);
  sim::FaultInjector& f = injector ? *injector : fresh;
  f.beginFrame(1, kPeriod);
  f.corruptImage(kCamera, points);
  return points;
}

}  // namespace

TEST(FaultInjector, DefaultsInjectNothing) {
  sim::FaultsConfig c;
  EXPECT_FALSE(c.any());
  sim::FaultInjector f(c, 1, kPeriod);
  for (long j = 0; j < 1000; ++j) {
    // Exactly the schedule of the loop without faults: j / rate.
    EXPECT_EQ(f.dueTime(j), static_cast<double>(j) * kPeriod);
    EXPECT_EQ(f.beginFrame(j, j * kPeriod).bits(), 0u) << j;
  }
}

TEST(FaultInjector, DropRateIsTheProbabilityAndTheSeedFixesThePattern) {
  const long n = 20000;
  const std::vector<bool> a = dropPattern(7, n, 0.1);
  long dropped = 0;
  for (bool d : a) dropped += d;
  // Binomial(20000, 0.1): mean 2000, sd 42.4; 5 sd.
  EXPECT_NEAR(static_cast<double>(dropped), 2000.0, 5 * 42.4);
  EXPECT_EQ(dropPattern(7, n, 0.1), a) << "same seed, same faults";
  EXPECT_NE(dropPattern(8, n, 0.1), a) << "another seed, other faults";
}

TEST(FaultInjector, FrameZeroIsNeverFaulted) {
  sim::FaultsConfig c;
  c.drop_probability = 0.99;
  c.nan_at_s = 0.0;
  c.freeze_duration_s = 10.0;
  c.period_jitter_s = 0.01;
  sim::FaultInjector f(c, 1, kPeriod);
  EXPECT_EQ(f.dueTime(0), 0.0);
  EXPECT_EQ(f.beginFrame(0, 0.0).bits(), 0u);
}

TEST(FaultInjector, IntervalsAndTheSingleNan) {
  sim::FaultsConfig c;
  c.freeze_start_s = 2.0;
  c.freeze_duration_s = 1.0;
  c.feature_loss_start_s = 4.0;
  c.feature_loss_duration_s = 0.5;
  c.outlier_burst_start_s = 5.0;
  c.outlier_burst_duration_s = 2.0;
  c.outlier_burst_ratio = 0.25;
  c.nan_at_s = 6.01;
  sim::FaultInjector f(c, 1, kPeriod);
  int nans = 0;
  for (long j = 1; j < 300; ++j) {
    const double t = j * kPeriod;
    const sim::FrameFaults& ff = f.beginFrame(j, t);
    EXPECT_EQ(ff.frozen, t >= 2.0 - 1e-12 && t < 3.0 - 1e-12) << t;
    EXPECT_EQ(ff.loss_fraction, (t >= 4.0 - 1e-12 && t < 4.5 - 1e-12) ? 0.9 : 0.0) << t;
    EXPECT_EQ(ff.outlier_ratio, (t >= 5.0 - 1e-12 && t < 7.0 - 1e-12) ? 0.25 : 0.0) << t;
    if (ff.nan) {
      ++nans;
      EXPECT_GE(t, 6.01);
      EXPECT_LT(t, 6.01 + kPeriod);  // the first frame at or after nan_at_s
    }
  }
  EXPECT_EQ(nans, 1);
}

TEST(FaultInjector, JitterIsBoundedAndKeepsFramesInOrder) {
  sim::FaultsConfig c;
  c.period_jitter_s = 0.016;  // just below half of 1/30 s
  sim::FaultInjector f(c, 3, kPeriod);
  double previous = f.dueTime(0), max_abs = 0.0, sum = 0.0;
  const long n = 10000;
  for (long j = 1; j <= n; ++j) {
    const double due = f.dueTime(j);
    EXPECT_EQ(f.dueTime(j), due) << "one draw per frame";
    const double u = due - j * kPeriod;
    EXPECT_GE(u, -0.016 - 1e-12);
    EXPECT_LT(u, 0.016 + 1e-12);
    EXPECT_GT(due, previous);
    max_abs = std::max(max_abs, std::fabs(u));
    sum += u;
    previous = due;
  }
  EXPECT_GT(max_abs, 0.015) << "the jitter spans its range";
  EXPECT_NEAR(sum / n, 0.0, 4.0 * 0.016 / std::sqrt(3.0 * n)) << "uniform, zero mean";
}

TEST(FaultInjector, FeatureLossRemovesTheFractionAndKeepsPairsTogether) {
  sim::FaultsConfig c;
  c.feature_loss_duration_s = 1.0;
  c.feature_loss_fraction = 0.9;
  const vision::Correspondences before = grid(66);
  const vision::Correspondences m = corruptFirstFrame(c, before);
  ASSERT_EQ(m.size(), 7u);  // round(0.1 * 66) kept: fewer than 8, the estimator must refuse
  ASSERT_EQ(m.current.size(), 7u);
  ASSERT_EQ(m.target.size(), 7u);
  for (std::size_t i = 0; i < m.size(); ++i) {
    const int id = m.ids[i];
    EXPECT_EQ(m.current[i], before.current[id]);
    EXPECT_EQ(m.target[i], before.target[id]);
    if (i > 0) {
      EXPECT_GT(id, m.ids[i - 1]);
    }
  }
}

TEST(FaultInjector, OutlierBurstReplacesTheRatio) {
  sim::FaultsConfig c;
  c.outlier_burst_duration_s = 1.0;
  c.outlier_burst_ratio = 0.2;
  const vision::Correspondences before = grid(60);
  sim::FaultInjector f(c, 1, kPeriod);
  const vision::Correspondences m = corruptFirstFrame(c, before, &f);
  ASSERT_EQ(m.size(), 60u);
  int outliers = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m.is_outlier[i]) {
      ++outliers;
      EXPECT_NE(m.current[i], before.current[i]);
      EXPECT_TRUE(m.current[i].x() >= 0 && m.current[i].x() < 640 && m.current[i].y() >= 0 && m.current[i].y() < 480);
    } else {
      EXPECT_EQ(m.current[i], before.current[i]) << "no extra noise on the others";
    }
    EXPECT_EQ(m.target[i], before.target[i]);
  }
  EXPECT_EQ(outliers, 12);
  // Outside the burst nothing changes.
  f.beginFrame(100, 100 * kPeriod);
  vision::Correspondences m2 = before;
  f.corruptImage(kCamera, m2);
  EXPECT_EQ(m2.current, before.current);
}

TEST(FrozenImageMonitor, StaleOnlyWhenTheRobotMovedSinceTheImageFirstAppeared) {
  sim::FrozenImageMonitor monitor;
  const double a[2] = {1.0, 2.0}, b[2] = {1.0, 2.5};
  const episervo::geometry::Pose2 p0{-3.0, -8.0, 0.1}, p1{-3.0, -7.99, 0.1};
  EXPECT_FALSE(monitor.update(a, 2, p0));  // first frame
  EXPECT_FALSE(monitor.update(a, 2, p0));  // same image, robot still (on hold, noise-free): not stale
  EXPECT_TRUE(monitor.update(a, 2, p1));   // same image, robot moved: frozen
  EXPECT_TRUE(monitor.update(a, 2, p1));   // still the image of p0
  EXPECT_FALSE(monitor.update(b, 2, p1));  // a new image
  EXPECT_FALSE(monitor.update(b, 2, p1));
}

// A robot at rest whose heading the integration re-wraps by one ulp (a zero command) has not moved:
// the exact comparison refused every later noise-free frame and the robot held forever (fov_room
// sweep, trials 169 and 173: lost at their starts). 1 mm of motion with the same image is frozen.
TEST(FrozenImageMonitor, ARoundingOfThePoseIsNoMotion) {
  sim::FrozenImageMonitor monitor;
  const double a[2] = {326.0, 106.9};
  const episervo::geometry::Pose2 p0{-3.748603981011108, -21.047041795521363, 0.3214906874978491};
  const episervo::geometry::Pose2 ulp{p0.x, p0.z, std::nextafter(p0.phi, 1.0)};
  EXPECT_FALSE(monitor.update(a, 2, p0));
  EXPECT_FALSE(monitor.update(a, 2, ulp));
  EXPECT_TRUE(monitor.update(a, 2, {p0.x, p0.z + 1e-3, p0.phi}));
}

TEST(FaultNames, BitsAndCounts) {
  EXPECT_STREQ(sim::faultName(0), "");
  EXPECT_STREQ(sim::faultName(sim::kFaultDropped | sim::kFaultJittered), "dropped");
  EXPECT_STREQ(sim::faultName(sim::kFaultOutlierBurst | sim::kFaultJittered), "outlier_burst");
  EXPECT_STREQ(sim::faultName(sim::kFaultJittered), "jittered");
  sim::FaultCounts counts;
  counts.add(sim::kFaultNan | sim::kFaultJittered, false);
  counts.add(sim::kFaultFrozen, true);
  EXPECT_EQ(counts.by_kind[4], 1);
  EXPECT_EQ(counts.by_kind[5], 1);
  EXPECT_EQ(counts.by_kind[1], 1);
  EXPECT_EQ(counts.frozen_image_refused, 1);
}
