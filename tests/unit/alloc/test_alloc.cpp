// No allocation in the inner loop (README "Performance" and "Using the task": "computeControlLaw allocates nothing").
//
// This binary replaces the global operator new / new[] / delete (every overload, aligned and
// nothrow included) and interposes malloc, calloc, realloc and the aligned C allocators (glibc:
// the executable's definitions take precedence, and they forward to __libc_*), so that C-level
// allocations by ViSP (vpArray2D uses malloc/realloc) are counted too. Counting is per thread and
// only inside a Counting scope; the first counted allocation's stack is recorded and printed
// when a test fails, so the failure says where the allocation happened.
//
// Under AddressSanitizer (src/scripts/ci-sanitize.sh) the sanitizer runtime owns malloc and
// operator new, and replacing them aborts at start-up; the same counters are then fed by the
// runtime's allocation hook (__sanitizer_install_malloc_and_free_hooks), which sees every
// allocation (operator new, malloc, calloc, realloc, aligned) but cannot tell new from malloc:
// all are counted as `mallocs`.
#if defined(__SANITIZE_ADDRESS__)
#define EPISERVO_ALLOC_HOOKS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EPISERVO_ALLOC_HOOKS 1
#endif
#endif
#ifndef EPISERVO_ALLOC_HOOKS
#define EPISERVO_ALLOC_HOOKS 0
#endif

#include <cxxabi.h>
#include <dlfcn.h>
#include <execinfo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "episervo/control/epipolar_smc_task.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/simulation.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/epipole_estimator.h"
#include "episervo/vision/planar_fundamental.h"

#if !EPISERVO_ALLOC_HOOKS
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}
#endif

namespace {

struct Counters {
  long news = 0;     ///< operator new / new[] calls
  long mallocs = 0;  ///< malloc, calloc, realloc, aligned C allocations
  long total() const { return news + mallocs; }
};

thread_local bool t_counting = false;
thread_local bool t_in_hook = false;
thread_local Counters t_counters;
thread_local void* t_first_stack[48];
thread_local int t_first_depth = 0;
thread_local const char* t_first_kind = "";

/// Optional census of allocation sites: allocations grouped by the innermost caller that
/// lives in this executable (episervo's code is linked in statically; ViSP, OpenCV and the
/// C++ library are shared), with one example stack per site. Fixed storage: no allocation.
struct Site {
  void* function = nullptr;  ///< start of the innermost function of this executable on the stack
  long count = 0;
  void* stack[24];
  int depth = 0;
};
constexpr int kSites = 64;
thread_local bool t_census = false;
thread_local Site t_sites[kSites];
thread_local long t_unattributed = 0;

void* executableBase() {
  static void* base = [] {
    Dl_info info{};
    dladdr(reinterpret_cast<void*>(&executableBase), &info);
    return info.dli_fbase;
  }();
  return base;
}

void recordSite() {
  void* stack[24];
  const int depth = backtrace(stack, 24);
  for (int i = 3; i < depth; ++i) {  // 0: recordSite, 1: noteAllocation, 2: the allocator
    Dl_info info{};
    if (!dladdr(stack[i], &info) || info.dli_fbase != executableBase() || !info.dli_saddr) continue;
    for (Site& site : t_sites) {
      if (site.function == info.dli_saddr || site.function == nullptr) {
        if (site.function == nullptr) {
          site.function = info.dli_saddr;
          site.depth = depth;
          std::memcpy(site.stack, stack, sizeof(void*) * static_cast<std::size_t>(depth));
        }
        ++site.count;
        return;
      }
    }
    break;
  }
  ++t_unattributed;
}

inline void noteAllocation(bool is_new) {
  if (!t_counting || t_in_hook) return;
  t_in_hook = true;
  (is_new ? t_counters.news : t_counters.mallocs)++;
  if (t_counters.total() == 1) {
    t_first_kind = is_new ? "operator new" : "malloc family";
    t_first_depth = backtrace(t_first_stack, 48);
  }
  if (t_census) recordSite();
  t_in_hook = false;
}

#if !EPISERVO_ALLOC_HOOKS
void* newImpl(std::size_t n) {
  noteAllocation(true);
  void* p = __libc_malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}

void* newAligned(std::size_t n, std::align_val_t a) {
  noteAllocation(true);
  void* p = __libc_memalign(static_cast<std::size_t>(a), n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}

#endif

/// Counts the allocations of this thread while alive.
class Counting {
public:
  Counting() {
    t_counters = Counters{};
    t_first_depth = 0;
    t_counting = true;
  }
  ~Counting() { t_counting = false; }
  Counters counters() const { return t_counters; }
};

/// A stack, symbolised and demangled, one frame a line.
std::string stackText(void* const* stack, int depth, int first = 0) {
  std::ostringstream out;
  char** symbols = backtrace_symbols(stack, depth);
  for (int i = first; i < depth && symbols; ++i) {
    std::string line = symbols[i];
    const auto open = line.find('('), plus = line.find('+', open);
    if (open != std::string::npos && plus != std::string::npos && plus > open + 1) {
      const std::string mangled = line.substr(open + 1, plus - open - 1);
      int status = 0;
      char* demangled = abi::__cxa_demangle(mangled.c_str(), nullptr, nullptr, &status);
      if (status == 0 && demangled) line = line.substr(0, open + 1) + demangled + line.substr(plus);
      std::free(demangled);
    }
    out << "  #" << i << " " << line << "\n";
  }
  std::free(symbols);
  return out.str();
}

/// The first counted allocation's stack, for failure messages.
std::string firstAllocationStack() {
  if (t_first_depth == 0) return "(no allocation)";
  return std::string("first allocation (") + t_first_kind + "):\n" + stackText(t_first_stack, t_first_depth);
}

/// The census: sites by count, each with the name of its innermost episervo-side function.
std::string censusText(long frames) {
  std::vector<const Site*> sites;
  for (const Site& site : t_sites) {
    if (site.function) sites.push_back(&site);
  }
  std::sort(sites.begin(), sites.end(), [](const Site* a, const Site* b) { return a->count > b->count; });
  std::ostringstream out;
  for (const Site* site : sites) {
    void* f = site->function;
    std::string name = stackText(&f, 1);
    out << "  " << static_cast<double>(site->count) / static_cast<double>(frames) << " per frame in"
        << name.substr(name.find(' ', 2)) << "    example stack:\n"
        << stackText(site->stack, std::min(site->depth, 12), 3);
  }
  if (t_unattributed) out << "  " << t_unattributed << " not attributed\n";
  return out.str();
}

/// backtrace() allocates on its first call (it loads libgcc_s): do that outside any count.
const bool kBacktraceReady = [] {
  void* frames[4];
  return backtrace(frames, 4) > 0;
}();

}  // namespace

#if EPISERVO_ALLOC_HOOKS
// ---- the sanitizer's hooks ----------------------------------------------------------------
// From compiler-rt's <sanitizer/allocator_interface.h>, which gcc does not ship (libasan exports it).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void sanitizerMallocHook(const volatile void*, std::size_t) { noteAllocation(false); }
void sanitizerFreeHook(const volatile void*) {}
const bool kHooksInstalled = __sanitizer_install_malloc_and_free_hooks(sanitizerMallocHook, sanitizerFreeHook) != 0;
}  // namespace
#else
// ---- the replacements -------------------------------------------------------------------
void* operator new(std::size_t n) { return newImpl(n); }
void* operator new[](std::size_t n) { return newImpl(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  noteAllocation(true);
  return __libc_malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  noteAllocation(true);
  return __libc_malloc(n ? n : 1);
}
void* operator new(std::size_t n, std::align_val_t a) { return newAligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return newAligned(n, a); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  noteAllocation(true);
  return __libc_memalign(static_cast<std::size_t>(a), n ? n : 1);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  noteAllocation(true);
  return __libc_memalign(static_cast<std::size_t>(a), n ? n : 1);
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { __libc_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { __libc_free(p); }

extern "C" {
void* malloc(std::size_t n) {
  noteAllocation(false);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  noteAllocation(false);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  noteAllocation(false);
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  noteAllocation(false);
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  noteAllocation(false);
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  noteAllocation(false);
  void* p = __libc_memalign(alignment, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}
#endif  // EPISERVO_ALLOC_HOOKS

// ---- the tests --------------------------------------------------------------------------
namespace {

namespace ec = episervo::control;
namespace eg = episervo::geometry;
namespace es = episervo::sim;

constexpr double kDeg = M_PI / 180.0;

void* volatile g_sink = nullptr;  // stores to it keep the compiler from eliding allocations

// The counters must see what they are meant to see, or a zero below would prove nothing.
TEST(AllocationCounter, SeesNewAndMalloc) {
  ASSERT_TRUE(kBacktraceReady);
#if EPISERVO_ALLOC_HOOKS
  ASSERT_TRUE(kHooksInstalled);
#endif
  Counters c;
  {
    Counting counting;
    int* p = new int(3);
    g_sink = p;
    void* q = std::malloc(16);
    g_sink = q;
    std::string s(100, 'x');  // std::allocator -> operator new
    g_sink = &s[0];
    delete p;
    std::free(q);
    c = counting.counters();
  }
#if EPISERVO_ALLOC_HOOKS
  EXPECT_EQ(c.total(), 3);  // the hook sees all three, as one kind
#else
  EXPECT_EQ(c.news, 2);
  EXPECT_EQ(c.mallocs, 1);
#endif
  EXPECT_NE(firstAllocationStack().find("operator new"), std::string::npos) << firstAllocationStack();
}

ec::EpipoleMeasurement measure(const eg::Pose2& pose, double alpha = 600.0) {
  ec::EpipoleMeasurement m;
  m.e = eg::analyticEpipoles(pose, alpha);
  m.branch = eg::analyticBranch(pose);
  return m;
}

// computeControlLaw under every law: decoupling, bounded (on the singularity), terminal (t > T,
// and after arrival), hold (invalid and non-finite measurements); 100 000 calls after one warm-up
// round; with each switching function (controller.switching: sign, saturation, super_twisting).
class AllocationsBySwitching : public ::testing::TestWithParam<ec::Switching> {};

TEST_P(AllocationsBySwitching, ComputeControlLawAllocatesNothingAfterWarmUp) {
  ec::EpipolarSmcParams params;
  params.switching = GetParam();
  params.measurement_period = 0.04;
  params.actuator_lag = 0.05;
  params.max_w_rate = 2.0;
  ec::EpipolarSmcTask task(params);
  task.initialize(measure({-3.0, -8.0, -30.0 * kDeg}));
  const eg::Pose2 decoupling{-3.0, -8.0, -30.0 * kDeg};
  const eg::Pose2 bounded{-3.0, -8.0, std::atan2(-3.0, 8.0)};  // camera axis through the target
  ec::EpipoleMeasurement invalid = measure(decoupling);
  invalid.valid = false;
  ec::EpipoleMeasurement infinite = measure(decoupling);
  infinite.e.ecx = HUGE_VAL;
  struct Call {
    double t;
    ec::EpipoleMeasurement m;
    ec::Law law;
  };
  const Call calls[] = {{10.0, measure(decoupling), ec::Law::Decoupling},
                        {10.0, measure(bounded), ec::Law::Bounded},
                        {110.0, measure(decoupling), ec::Law::Terminal},
                        {10.0, invalid, ec::Law::Hold},
                        {10.0, infinite, ec::Law::Hold}};
  for (const auto& c : calls) {
    task.computeControlLaw(c.t, c.m);
    ASSERT_EQ(task.getLaw(), c.law) << ec::toString(c.law);
  }
  Counters counted;
  double sink = 0.0;
  {
    Counting counting;
    for (int i = 0; i < 100000; ++i) {
      const Call& c = calls[i % 5];
      const vpColVector& u = task.computeControlLaw(c.t + 1e-4 * (i % 7), c.m);
      sink += u[0] + u[1] + task.getError()[0] + task.getReference().ecx;
    }
    counted = counting.counters();
  }
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(counted.total(), 0) << counted.news << " operator new, " << counted.mallocs << " malloc\n"
                                << firstAllocationStack();
}

INSTANTIATE_TEST_SUITE_P(Switching, AllocationsBySwitching,
                         ::testing::Values(ec::Switching::Sign, ec::Switching::Saturation, ec::Switching::SuperTwisting),
                         [](const ::testing::TestParamInfo<ec::Switching>& info) {
                           return std::string(ec::toString(info.param));
                         });

es::Scenario analyticScenario(const eg::Pose2& pose) {
  es::Scenario sc;
  sc.robot.initial_pose = pose;
  return sc;
}

/// Runs \p sim to its end and counts what those steps allocate; \p steps gets their number.
Counters countTheRest(es::Simulation& sim, es::StepRecord& r, long& steps) {
  Counting counting;
  while (sim.step(r)) ++steps;
  return counting.counters();
}

// The whole loop of Simulation::step with one preallocated StepRecord: Fig. 2 (a, b, c) and
// Fig. 4 (a singular start), analytic epipoles, 120 s at 10 ms; the first 10 periods are warm-up.
// The paper's law with the plain saturation, and the default (saturation) through the small
// robot's drive (acceleration limits and lag).
TEST(Allocations, SimulationStepAllocatesNothingAfterWarmUp) {
  const eg::Pose2 starts[] = {
      {-3.0, -8.0, -30.0 * kDeg}, {-4.0, -14.0, 0.0}, {7.0, -18.0, 9.0 * kDeg}, {-5.0, -12.0, std::atan2(-5.0, 12.0)}};
  for (const auto& start : starts) {
    for (bool paper : {true, false}) {
      es::Scenario sc = analyticScenario(start);
      if (paper) {
        sc.controller.smc.switching = ec::Switching::Sign;
      } else {
        sc.robot.limits.max_a = 0.3;
        sc.robot.limits.max_alpha = 2.0;
        sc.robot.limits.tau = 0.05;
      }
      es::Simulation sim(sc);
      es::StepRecord r;
      for (int i = 0; i < 10; ++i) ASSERT_TRUE(sim.step(r));
      long steps = 0;
      const Counters counted = countTheRest(sim, r, steps);
      EXPECT_EQ(steps, 12001 - 10);
      EXPECT_EQ(counted.total(), 0) << "start (" << start.x << ", " << start.z << ", " << start.phi / kDeg
                                    << "): " << counted.news << " operator new, " << counted.mallocs << " malloc\n"
                                    << firstAllocationStack();
    }
  }
}

// run() allocates a fixed amount (its statistics, the scenario name), independent of the number of periods.
TEST(Allocations, RunAllocationsDoNotGrowWithTheDuration) {
  long counts[2] = {0, 0};
  const double durations[2] = {20.0, 120.0};
  for (int k = 0; k < 2; ++k) {
    es::Scenario sc = analyticScenario({7.0, -18.0, 9.0 * kDeg});
    sc.sim.duration_s = durations[k];
    es::Simulation sim(sc);
    long rows = 0;
    const std::function<void(const es::StepRecord&)> observer = [&rows](const es::StepRecord&) { ++rows; };
    {
      Counting counting;
      sim.run(observer);
      counts[k] = counting.counters().total();
    }
    EXPECT_EQ(rows, static_cast<long>(durations[k] / 0.01 + 0.5) + 1);
  }
  EXPECT_EQ(counts[0], counts[1]) << "20 s: " << counts[0] << ", 120 s: " << counts[1] << "\n"
                                  << firstAllocationStack();
}

// Estimated epipoles: a whole run after its first frame (taken when the Simulation is built) allocates
// nothing: the projection (R p + t, no vpPoint), the matching, the noise, the estimator (fm_8point and
// the fast decisions) and the sensor's buffers all reuse storage sized for the scene. Six shipped
// cases: fig2_a on the room (66 landmarks seen) with sigma = 1 px, 120 s (3601 frames, ending on
// degenerate frames and `stop`); fig6_noise_cloud (the cloud, ~120 points, its rotation-only frames);
// depth_correction_noise_cloud (the third view: a second estimate per frame); and fig6_noise (the room, the planar
// estimator and the hand-over: a resection every frame and the scene growing, in buffers reserved for the target
// image's points; before they were reserved, 25 allocations in 4201 frames); outliers_demo (20 % outliers,
// planar_ransac on both pairs, step 2: before the method's buffers were reserved, 20 allocations in 4201 frames as the
// third view's matches grew); and the default scenario (planar_ransac, the hand-over with its bundle adjustment, the
// filter). On failure the allocation sites are printed (innermost episervo-side caller, with an example stack).
struct EstimatedCase {
  const char* scenario;
  std::vector<std::string> overrides;
};

void PrintTo(const EstimatedCase& c, std::ostream* os) { *os << c.scenario; }

class EstimatedRun : public ::testing::TestWithParam<EstimatedCase> {};

TEST_P(EstimatedRun, AllocatesNothingAfterTheFirstFrame) {
  const std::string source = EPISERVO_SOURCE_DIR;
  const es::Scenario sc =
      episervo::io::loadScenario(source + "/config/scenarios/" + GetParam().scenario, GetParam().overrides);
  ASSERT_EQ(sc.epipoles.source, es::EpipolesConfig::Source::Estimated);
  const episervo::vision::Scene scene = episervo::io::loadScene(sc.scene);
  es::Simulation sim(sc, &scene);
  es::StepRecord r;
  long frames = 0, steps = 0;
  Counters counted;
  t_census = true;
  {
    Counting counting;
    while (sim.step(r)) {
      ++steps;
      frames += r.estimate.frame;
    }
    counted = counting.counters();
  }
  t_census = false;
  EXPECT_EQ(steps, static_cast<long>(sc.sim.duration_s / sc.sim.dt_s + 0.5) + 1);
  EXPECT_GT(frames, 1000);
  RecordProperty("frames", static_cast<int>(frames));
  EXPECT_EQ(counted.total(), 0) << counted.news << " operator new, " << counted.mallocs << " malloc in " << frames
                                << " frames; sites:\n"
                                << censusText(frames) << firstAllocationStack();
}

INSTANTIATE_TEST_SUITE_P(
    ShippedScenarios, EstimatedRun,
    ::testing::Values(EstimatedCase{"fig2_a.yaml",
                                    {"epipoles.source=estimated",
                                     "scene=" + std::string(EPISERVO_SOURCE_DIR) + "/scenes/default.yaml",
                                     "camera.noise_px=1"}},
                      EstimatedCase{"fig6_noise_cloud.yaml", {}},
                      EstimatedCase{"depth_correction_noise_cloud.yaml", {}}, EstimatedCase{"fig6_noise.yaml", {}},
                      EstimatedCase{"outliers_demo.yaml", {}}, EstimatedCase{"default.yaml", {}}),
    [](const ::testing::TestParamInfo<EstimatedCase>& info) {
      const std::string file = info.param.scenario;
      return file.substr(0, file.find('.'));
    });

}  // namespace

// Depth correction (step 2): computeControlLaw in step 2, and the whole analytic loop with
// controller.depth_correction (the third view's epipoles every period) allocate nothing.
TEST(Allocations, DepthStepAllocatesNothingAfterWarmUp) {
  const eg::Pose2 c0{-2.0, -25.0, -5.0 * kDeg};
  ec::EpipolarSmcParams p;
  p.depth_correction = true;
  ec::EpipolarSmcTask task(p);
  task.initialize(measure(c0));
  ec::EpipoleMeasurement m = measure({0.0, -1.0, 0.01});
  m.initial.e = eg::thirdViewEpipoles({0.0, -1.0, 0.01}, c0, 600.0);
  m.initial.valid = true;
  task.computeControlLaw(110.0, m);
  ASSERT_EQ(task.getLaw(), ec::Law::Depth);
  Counters counted;
  double sink = 0.0;
  {
    Counting counting;
    for (int i = 0; i < 100000; ++i) sink += task.computeControlLaw(110.0 + 1e-4 * i, m)[0];
    counted = counting.counters();
  }
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(counted.total(), 0) << firstAllocationStack();

  es::Scenario sc = analyticScenario(c0);
  sc.controller.smc.depth_correction = true;
  es::Simulation sim(sc);
  es::StepRecord r;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(sim.step(r));
  {
    Counting counting;
    while (sim.step(r)) {
    }
    counted = counting.counters();
  }
  EXPECT_EQ(sim.controller().state().step, ec::Step::Depth);
  EXPECT_EQ(counted.total(), 0) << firstAllocationStack();
}

// The planar-motion solvers (vision/planar_fundamental.h) on a frame of 120 correspondences (sigma = 1 px,
// 20 % outliers): once their workspace holds the points, the linear fit, the Sampson refinement, the
// relative pose and RANSAC allocate nothing; nor does EpipoleEstimator::estimate with `planar` or
// `planar_ransac`.
TEST(Allocations, PlanarSolversAllocateNothingAfterWarmUp) {
  namespace ev = episervo::vision;
  const ev::CameraModel camera(600.0, 600.0, 640, 480);
  episervo::common::Random rng(5, 0);
  ev::Scene scene;
  for (int i = 0; i < 160; ++i)
    scene.landmarks.push_back({{rng.uniform(-5.0, 5.0), rng.uniform(-2.0, 0.5), rng.uniform(2.0, 14.0)}, {1, 0, 0}});
  ev::ImagePoints target_image, current_image;
  ev::projectLandmarks(scene, eg::Pose2{}, camera, target_image);
  ev::projectLandmarks(scene, eg::Pose2{-1.0, -4.0, -10.0 * kDeg}, camera, current_image);
  ev::Correspondences matches;
  ev::matchCorrespondences(current_image, target_image, matches);
  ev::corruptCurrentPoints(matches, {1.0, 0.2}, camera, rng);
  std::vector<Eigen::Vector2d> current, target;
  for (std::size_t i = 0; i < matches.size(); ++i) {
    current.push_back(camera.toCentred(matches.current[i]));
    target.push_back(camera.toCentred(matches.target[i]));
  }
  ASSERT_GE(current.size(), 100u);
  const ev::PlanarPoints points{current.data(), target.data(), current.size()};
  ev::PlanarRansacOptions options;
  options.threshold_px = 3.0;
  options.cheirality = {600.0, 600.0};
  ev::PlanarWorkspace workspace;
  ev::PlanarFundamental model;
  ev::PlanarMotion motion;
  ASSERT_TRUE(ev::ransacPlanar(points, options, workspace, model).success);  // warm-up: sizes the workspace
  Counters counted;
  double sink = 0.0;
  {
    Counting counting;
    for (int i = 0; i < 100; ++i) {
      ev::PlanarFundamental linear;
      sink += ev::fitPlanarLinear(points, linear);
      sink += ev::refinePlanarSampson(points, linear, workspace);
      sink += static_cast<double>(ev::planarRelativePose(linear, options.cheirality, points, nullptr, motion,
                                                         workspace.front.data()));
      options.seed = static_cast<std::uint64_t>(i);
      sink += static_cast<double>(ev::ransacPlanar(points, options, workspace, model).inliers);
    }
    counted = counting.counters();
  }
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(counted.total(), 0) << firstAllocationStack();

  // The whole estimate (the pipeline: the planar model, the residual gate, the degeneracy test and the
  // branch with the default fast decisions), after one warm-up call.
  for (const char* method : {"planar", "planar_ransac"}) {
    ev::EstimatorOptions o;
    o.method = method;
    o.ransac_threshold_px = 3.0;
    ev::EpipoleEstimator estimator(o);
    ev::EpipoleEstimate estimate;
    estimator.estimate(matches, camera, estimate);
    {
      Counting counting;
      for (int i = 0; i < 20; ++i) sink += static_cast<double>(estimator.estimate(matches, camera, estimate).inliers);
      counted = counting.counters();
    }
    EXPECT_EQ(counted.total(), 0) << method << "\n" << firstAllocationStack();
  }
}

// Visibility (the `visible` column) on every period of an analytic run with the room scene, with the
// FOV-aware controller (its guard and references) and the paper's: nothing is allocated per period.
TEST(Allocations, AnalyticRunWithASceneAllocatesNothingAfterWarmUp) {
  const episervo::vision::Scene scene = episervo::io::loadScene(std::string(EPISERVO_SOURCE_DIR) + "/scenes/default.yaml");
  for (const bool fov : {true, false}) {
    es::Scenario sc = analyticScenario({6.0, -12.0, -15.0 * kDeg});
    sc.controller.smc.fov_aware = fov;
    es::Simulation sim(sc, &scene);
    es::StepRecord r;
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(sim.step(r));
    ASSERT_GT(r.visible, 0);
    long steps = 0;
    const Counters counted = countTheRest(sim, r, steps);
    EXPECT_EQ(steps, 12001 - 10);
    EXPECT_EQ(counted.total(), 0) << (fov ? "FOV-aware: " : "paper: ") << counted.news << " operator new, "
                                  << counted.mallocs << " malloc\n"
                                  << firstAllocationStack();
  }
}
