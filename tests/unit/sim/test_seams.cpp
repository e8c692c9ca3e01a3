// The seams of the simulation: the controller registry and interface
// (control/controller.h, sim/controllers.h) and the measurement sources
// (sim/measurement_source.h).
#include <gtest/gtest.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <cmath>
#include <functional>
#include <string>

#include "episervo/control/epipolar_smc_controller.h"
#include "episervo/control/epipolar_smc_task.h"
#include "episervo/control/pbvs_controller.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/pose.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/analytic_source.h"
#include "episervo/sim/controllers.h"
#include "episervo/sim/epipole_sensor.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/simulation.h"

namespace {

namespace ctl = episervo::control;
namespace geo = episervo::geometry;
namespace sim = episervo::sim;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(ControllerRegistry, BuildsTheCommutedSmcByDefault) {
  const sim::Scenario s;
  EXPECT_EQ(s.controller.type, "epipolar_smc");
  const auto controller = sim::makeController(s);
  const auto *smc = dynamic_cast<const ctl::EpipolarSmcController *>(controller.get());
  ASSERT_NE(smc, nullptr);
  // The task gets the scenario's gains with the two derived values: alpha_x,e
  // and the control period.
  EXPECT_EQ(smc->task().getParameters().alpha_x, s.believedAlphaX());
  EXPECT_EQ(smc->task().getParameters().control_period, s.sim.dt_s);
  EXPECT_EQ(smc->task().getParameters().kc, s.controller.smc.kc);
}

TEST(ControllerRegistry, BuildsThePbvsBaselineByName) {
  sim::Scenario s;
  s.controller.type = "pbvs";
  s.controller.pbvs.k_rho = 0.3;
  s.controller.pbvs.k_alpha = 0.9;
  EXPECT_NO_THROW(s.validate());
  const auto controller = sim::makeController(s);
  ASSERT_NE(dynamic_cast<const ctl::PbvsController *>(controller.get()), nullptr);
  s.controller.pbvs.k_alpha = 0.3;  // k_alpha - k_rho > 0 is a stability condition
  EXPECT_THROW(s.validate(), episervo::ConfigError);
}

// Refused by the scenario's validation (so at load time, where the key table
// names the key, file and line: tests/data/bad_set.txt), and by the registry
// itself for a caller that did not validate.
TEST(ControllerRegistry, AnUnknownTypeIsAConfigErrorNamingTheMember) {
  sim::Scenario s;
  s.controller.type = "lqr";
  for (const auto &attempt :
       {std::function<void()>([&] { s.validate(); }), std::function<void()>([&] { sim::makeController(s); })}) {
    try {
      attempt();
      ADD_FAILURE() << "no error";
    } catch (const episervo::ConfigError &e) {
      EXPECT_EQ(e.member(), &s.controller.type);
      EXPECT_EQ(e.name(), "ControllerConfig::type");
      EXPECT_EQ(e.message(), "expected one of epipolar_smc|pbvs|ibvs|two_step, got \"lqr\"");
    }
  }
  EXPECT_THROW(sim::Simulation{s}, episervo::ConfigError);
}

// The adapter adds nothing: through the interface, the commands, laws and
// logged quantities are the task's, bit for bit, along a closed loop that
// crosses the bounded and the terminal phases.
TEST(EpipolarSmcController, IsTheTaskBehindTheInterface) {
  ctl::EpipolarSmcParams p;
  p.T = 20.0;
  ctl::EpipolarSmcTask task(p);
  ctl::EpipolarSmcController controller(p);
  geo::Pose2 pose{7.0, -18.0, 9.0 * kDeg};
  const auto measure = [&](const geo::Pose2 &at) {
    ctl::EpipoleMeasurement m;
    m.e = geo::analyticEpipoles(at, p.alpha_x);
    m.branch = geo::analyticBranch(at);
    return m;
  };
  task.initialize(measure(pose));
  controller.initialize(measure(pose));
  bool bounded = false, terminal = false;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * p.control_period;
    const ctl::EpipoleMeasurement m = measure(pose);
    const vpColVector &u = task.computeControlLaw(t, m);
    const episervo::robot::Twist v = controller.update(t, m);
    ASSERT_EQ(v.v, u[0]) << k;
    ASSERT_EQ(v.w, u[1]) << k;
    const ctl::ControllerState s = controller.state();
    ASSERT_EQ(s.law, task.getLaw()) << k;
    ASSERT_EQ(s.reference.ecx, task.getReference().ecx) << k;
    ASSERT_EQ(s.sc, task.getError()[0]) << k;
    ASSERT_EQ(s.angles.psi, task.getAngles().psi) << k;
    bounded = bounded || s.law == ctl::Law::Bounded;
    terminal = terminal || s.law == ctl::Law::Terminal;
    pose = episervo::robot::integrate(pose, v, p.control_period);
  }
  EXPECT_TRUE(bounded);
  EXPECT_TRUE(terminal);
  // Step 1 relies on the target pair's parallax until the images show the
  // target reached.
  EXPECT_EQ(controller.needsTargetParallax(), !controller.task().hasArrived());
  controller.stop();
  EXPECT_EQ(controller.update(100.0, measure(pose)).v, 0.0);
  EXPECT_EQ(controller.state().law, ctl::Law::Stop);
}

TEST(AnalyticSource, GivesEquationFiveAndThePosesBranch) {
  sim::Scenario s;
  s.camera.focal_mm = 8.0;  // the TRUE camera, not the controller's 6 mm
  sim::AnalyticSource source(s);
  const geo::Pose2 pose{-4.0, -14.0, 3.0 * kDeg};
  ctl::EpipoleMeasurement m;
  sim::EstimateRecord record;
  source.measure(pose, m, record, nullptr);
  const geo::Epipoles e = geo::analyticEpipoles(pose, s.camera.alphaX());
  EXPECT_EQ(m.e.ecx, e.ecx);
  EXPECT_EQ(m.e.etx, e.etx);
  EXPECT_TRUE(m.valid);
  EXPECT_EQ(m.points, nullptr);  // no image points
  // The true relative pose X_t = R X_c + t: t the current centre (x, 0, z) / d in the target
  // frame, R = wRc (rotation of -phi about y), and the true distance d (the PBVS baseline's scale).
  // Tolerance 1e-15: one division and ViSP's cos/sin of phi.
  ASSERT_TRUE(m.pose.valid);
  const double d = std::hypot(4.0, 14.0);
  EXPECT_NEAR(m.pose.distance_m, d, 1e-15);
  EXPECT_NEAR(m.pose.t.x(), -4.0 / d, 1e-15);
  EXPECT_NEAR(m.pose.t.y(), 0.0, 1e-15);
  EXPECT_NEAR(m.pose.t.z(), -14.0 / d, 1e-15);
  EXPECT_NEAR(m.pose.R(0, 2), -std::sin(pose.phi), 1e-15);
  EXPECT_NEAR(m.pose.R(2, 2), std::cos(pose.phi), 1e-15);
  EXPECT_NEAR(m.pose.R(1, 1), 1.0, 1e-15);
  EXPECT_FALSE(record.frame);  // read every control period: no camera frame
}

// The estimated measurement carries, besides the epipoles, the frame's
// correspondences and the relative pose of the estimate (for controllers that
// servo on points or on the pose). Noise-free, the pose is the true one: X_t =
// R X_c + t with R = wRc and t the current centre, of unit norm, in the target
// (world) frame. Tolerance 1e-6: the estimator re-fits F in double precision
// (epipoles within 1e-8 px noise-free, test_epipole_estimator.cpp); 1e-6 leaves
// room for recoverPose's decomposition of E.
TEST(EpipoleSensor, CarriesTheCorrespondencesAndTheRelativePose) {
  sim::Scenario s;
  s.epipoles.source = sim::EpipolesConfig::Source::Estimated;
  const episervo::vision::Scene scene =
      episervo::io::loadScene(std::string(EPISERVO_SOURCE_DIR) + "/scenes/default.yaml");
  sim::EpipoleSensor sensor(s, scene);
  sim::FaultInjector faults(s.faults, s.sim.seed, 1.0 / s.camera.rate_hz);
  faults.beginFrame(0, 0.0);
  for (const geo::Pose2 pose : {geo::Pose2{-3.0, -8.0, -30.0 * kDeg}, geo::Pose2{4.0, -12.0, 10.0 * kDeg}}) {
    ctl::EpipoleMeasurement m;
    sim::EstimateRecord record;
    sensor.measure(pose, m, record, &faults);
    ASSERT_TRUE(m.valid) << record.refusal;
    ASSERT_EQ(m.points, sensor.lastCorrespondences());
    EXPECT_EQ(static_cast<int>(m.points->size()), record.points);
    ASSERT_TRUE(m.pose.valid);
    const vpHomogeneousMatrix wMc = geo::cameraPoseInWorld(pose);
    const double d = std::hypot(pose.x, pose.z);
    EXPECT_NEAR(m.pose.t.x(), pose.x / d, 1e-6);
    EXPECT_NEAR(m.pose.t.y(), 0.0, 1e-6);
    EXPECT_NEAR(m.pose.t.z(), pose.z / d, 1e-6);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.pose.R(r, c), wMc[r][c], 1e-6) << r << c;
  }
}

}  // namespace
