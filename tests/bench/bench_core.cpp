// The inner loop's parts, one control period each:
//   EpipolarSmcTask::computeControlLaw under each law, geometry::analyticEpipoles (5) (+ the
//   branch), geometry::anglesFromEpipoles, robot::integrate (4) on an arc and on the straight-line
//   series, and sim::Simulation::step (analytic epipoles, one preallocated StepRecord).
//
//   build/tests/bench/episervo_bench_core [--benchmark_filter=ControlLaw]
//
// Inputs cycle over 64 prepared states so that nothing is constant-folded; each iteration is one call.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "episervo/control/epipolar_smc_task.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/robot/unicycle.h"
#include "episervo/common/random.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/simulation.h"

namespace ec = episervo::control;
namespace eg = episervo::geometry;
namespace er = episervo::robot;
namespace es = episervo::sim;

namespace {

constexpr double kAlpha = 600.0;
constexpr double kDeg = M_PI / 180.0;
constexpr std::size_t kStates = 64;

/// Poses behind the target, heading roughly at it, plus an offset of the heading from the
/// line of sight: 0 (on the singularity, bounded law) or about 15 deg (decoupling law).
std::array<eg::Pose2, kStates> poses(double heading_offset_deg, std::uint64_t seed) {
  episervo::common::Random rng(seed, 0);
  std::array<eg::Pose2, kStates> out;
  for (auto& p : out) {
    p.x = rng.uniform(-6.0, 6.0);
    p.z = rng.uniform(-20.0, -6.0);
    const double line_of_sight = std::atan2(p.x, -p.z);  // phi with the camera axis through the target
    p.phi = line_of_sight + (heading_offset_deg + rng.uniform(-0.5, 0.5)) * kDeg;
  }
  return out;
}

std::array<ec::EpipoleMeasurement, kStates> measurements(const std::array<eg::Pose2, kStates>& ps) {
  std::array<ec::EpipoleMeasurement, kStates> out;
  for (std::size_t i = 0; i < kStates; ++i) {
    out[i].e = eg::analyticEpipoles(ps[i], kAlpha);
    out[i].branch = eg::analyticBranch(ps[i]);
  }
  return out;
}

/// The task's cost at the states of one law; \p t selects the terminal phase (t > T); range(0)
/// the switching function (0 sign, 1 saturation, 2 super_twisting).
void runControlLaw(benchmark::State& state, double heading_offset_deg, double t, ec::Law expected) {
  const auto ms = measurements(poses(heading_offset_deg, 3));
  ec::EpipolarSmcParams params;  // the paper's gains
  params.switching = static_cast<ec::Switching>(state.range(0));
  ec::EpipolarSmcTask task(params);
  ec::EpipoleMeasurement m0;
  m0.e = eg::analyticEpipoles(eg::Pose2{-3.0, -8.0, -30.0 * kDeg}, kAlpha);
  m0.branch = eg::analyticBranch(eg::Pose2{-3.0, -8.0, -30.0 * kDeg});
  task.initialize(m0);
  std::size_t i = 0;
  long matched = 0, calls = 0;
  for (auto _ : state) {
    const vpColVector& u = task.computeControlLaw(t, ms[i]);
    benchmark::DoNotOptimize(u[0]);
    benchmark::DoNotOptimize(u[1]);
    matched += task.getLaw() == expected ? 1 : 0;
    ++calls;
    i = (i + 1) % kStates;
  }
  state.counters["law_match"] = calls ? static_cast<double>(matched) / static_cast<double>(calls) : 0.0;
}

void BM_ComputeControlLaw_Decoupling(benchmark::State& state) { runControlLaw(state, 15.0, 30.0, ec::Law::Decoupling); }
void BM_ComputeControlLaw_Bounded(benchmark::State& state) { runControlLaw(state, 0.0, 30.0, ec::Law::Bounded); }
void BM_ComputeControlLaw_Terminal(benchmark::State& state) { runControlLaw(state, 15.0, 110.0, ec::Law::Terminal); }
BENCHMARK(BM_ComputeControlLaw_Decoupling)->DenseRange(0, 2)->ArgName("switching");
BENCHMARK(BM_ComputeControlLaw_Bounded)->DenseRange(0, 2)->ArgName("switching");
BENCHMARK(BM_ComputeControlLaw_Terminal)->DenseRange(0, 2)->ArgName("switching");

void BM_AnalyticEpipoles(benchmark::State& state) {
  const auto ps = poses(15.0, 5);
  std::size_t i = 0;
  for (auto _ : state) {
    const eg::Epipoles e = eg::analyticEpipoles(ps[i], kAlpha);
    benchmark::DoNotOptimize(e.ecx);
    benchmark::DoNotOptimize(e.etx);
    i = (i + 1) % kStates;
  }
}
BENCHMARK(BM_AnalyticEpipoles);

/// What Simulation measures per period with the analytic source: (5) and the branch.
void BM_AnalyticEpipolesAndBranch(benchmark::State& state) {
  const auto ps = poses(15.0, 5);
  std::size_t i = 0;
  for (auto _ : state) {
    const eg::Epipoles e = eg::analyticEpipoles(ps[i], kAlpha);
    const eg::Branch b = eg::analyticBranch(ps[i]);
    benchmark::DoNotOptimize(e.ecx);
    benchmark::DoNotOptimize(e.etx);
    benchmark::DoNotOptimize(b.target_in_front);
    i = (i + 1) % kStates;
  }
}
BENCHMARK(BM_AnalyticEpipolesAndBranch);

void BM_AnglesFromEpipoles(benchmark::State& state) {
  const auto ms = measurements(poses(15.0, 7));
  std::size_t i = 0;
  for (auto _ : state) {
    const eg::EpipolarAngles a = eg::anglesFromEpipoles(ms[i].e, ms[i].branch, kAlpha);
    benchmark::DoNotOptimize(a.phi_minus_psi);
    benchmark::DoNotOptimize(a.psi);
    i = (i + 1) % kStates;
  }
}
BENCHMARK(BM_AnglesFromEpipoles);

/// robot::integrate over dt = 10 ms; range(0) = 1: an arc (|w dt| >= 1e-6), 0: the series branch.
void BM_Integrate(benchmark::State& state) {
  const auto ps = poses(15.0, 9);
  episervo::common::Random rng(11, 0);
  std::array<er::Twist, kStates> us;
  for (auto& u : us) u = {rng.uniform(-1.2, 1.2), state.range(0) ? rng.uniform(-0.4, 0.4) : rng.uniform(-1e-6, 1e-6) * 1e-3};
  std::size_t i = 0;
  for (auto _ : state) {
    const eg::Pose2 p = er::integrate(ps[i], us[i], 0.01);
    benchmark::DoNotOptimize(p.x);
    benchmark::DoNotOptimize(p.z);
    benchmark::DoNotOptimize(p.phi);
    i = (i + 1) % kStates;
  }
}
BENCHMARK(BM_Integrate)->Arg(1)->Arg(0)->ArgName("arc");

/// One closed-loop period, sim::Simulation::step (measure, task, limits, record, integrate),
/// Fig. 2 (-3, -8, -30 deg), analytic epipoles; the simulation restarts when its 120 s are over.
void BM_SimulationStep(benchmark::State& state) {
  es::Scenario sc;
  sc.robot.initial_pose = {-3.0, -8.0, -30.0 * kDeg};
  auto sim = std::make_unique<es::Simulation>(sc);
  es::StepRecord r;
  for (auto _ : state) {
    if (!sim->step(r)) {
      state.PauseTiming();
      sim = std::make_unique<es::Simulation>(sc);
      state.ResumeTiming();
      sim->step(r);
    }
    benchmark::DoNotOptimize(r.applied.v);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SimulationStep);

}  // namespace

BENCHMARK_MAIN();
