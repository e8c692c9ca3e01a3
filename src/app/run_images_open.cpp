// The light part of run_images.h and feature_camera.h, linked into the executable: the schedule of
// output frames and the loader of the media module (libepiservo_media.so), which holds the writer
// itself (run_images.cpp, video_file.cpp), the rendering feature camera (feature_camera.cpp) and the
// render layer, with OSMesa, ViSP's io and OpenCV's imgcodecs and videoio.
#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "episervo/app/feature_camera.h"
#include "episervo/app/run_images.h"

namespace episervo {
namespace app {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// ImageSchedule

ImageSchedule::ImageSchedule(const sim::Scenario& s) : mode_(s.output.images) {
  switch (mode_) {
    case sim::OutputConfig::Images::Off:
      break;
    case sim::OutputConfig::Images::EveryN:
      every_n_ = std::max(1, s.output.images_every_n);
      rate_hz_ = 1.0 / (static_cast<double>(every_n_) * s.sim.dt_s);
      break;
    case sim::OutputConfig::Images::CameraRate:
      period_s_ = 1.0 / s.camera.rate_hz;
      // Several camera frames due within one control period give one output frame.
      rate_hz_ = std::min(s.camera.rate_hz, 1.0 / s.sim.dt_s);
      break;
  }
}

bool ImageSchedule::due(long step, double t) {
  switch (mode_) {
    case sim::OutputConfig::Images::Off:
      return false;
    case sim::OutputConfig::Images::EveryN:
      return step % every_n_ == 0;
    case sim::OutputConfig::Images::CameraRate:
      // As Simulation::measure(): frame j is due at t_j = j / rate and taken at the first
      // control period k dt >= t_j (same 1e-9 s tolerance).
      if (t + 1e-9 < static_cast<double>(next_frame_) * period_s_) return false;
      while (static_cast<double>(next_frame_) * period_s_ <= t + 1e-9) ++next_frame_;
      return true;
  }
  return false;
}

double ImageSchedule::videoFrameRate() const { return std::clamp(rate_hz_, 1.0, 30.0); }

const char* imageExtension(sim::OutputConfig::ImageFormat format) {
  return format == sim::OutputConfig::ImageFormat::Jpg ? "jpg" : "png";
}

// ---------------------------------------------------------------------------------------------
// The media module

namespace {

constexpr const char* kModuleName = "libepiservo_media.so";

/// The files tried, in order: next to the running executable (build/episervo and
/// build/libepiservo_media.so), then the build tree's (for the test programs, which live below it).
std::vector<std::string> moduleCandidates() {
  std::vector<std::string> files;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) files.push_back((exe.parent_path() / kModuleName).string());
#ifdef EPISERVO_MEDIA_MODULE_DIR
  const std::string built = (fs::path(EPISERVO_MEDIA_MODULE_DIR) / kModuleName).string();
  if (std::find(files.begin(), files.end(), built) == files.end()) files.push_back(built);
#endif
  return files;
}

/// dlopen once per process (thread-safe: sweeps run trials on worker threads); never closed, as
/// Mesa and the codecs keep threads and atexit handlers. Returns the module's handle.
void* loadModule() {
  static std::once_flag once;
  static void* module = nullptr;
  static std::string error;
  std::call_once(once, [] {
    std::string tried;
    for (const std::string& file : moduleCandidates()) {
      std::error_code ec;
      if (!fs::exists(file, ec)) {
        tried += (tried.empty() ? "" : ", ") + file + " (absent)";
        continue;
      }
      void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle != nullptr) {
        module = handle;
        return;
      }
      const char* why = dlerror();
      tried += (tried.empty() ? "" : ", ") + file + " (" + (why ? why : "dlopen failed") + ")";
    }
    error = "images, video and epipoles from images need the media module " + std::string(kModuleName) +
            ", not loaded: " + tried;
  });
  if (module == nullptr) throw std::runtime_error(error);
  return module;
}

/// The module's entry point \p name, of the type of \p F.
template <typename F>
F moduleFunction(F, const char* name) {
  void* symbol = dlsym(loadModule(), name);
  if (symbol == nullptr) throw std::runtime_error(std::string("the media module ") + kModuleName + " has no " + name);
  return reinterpret_cast<F>(symbol);
}

}  // namespace

std::string mediaModulePath() {
  for (const std::string& file : moduleCandidates()) {
    std::error_code ec;
    if (fs::exists(file, ec)) return file;
  }
  return "";
}

std::unique_ptr<RunImageWriter> openRunImageWriter(const sim::Scenario& scenario, const vision::Scene& scene,
                                                   const std::string& run_dir, const std::string& scene_file,
                                                   std::ostream& warnings) {
  static const auto open = moduleFunction(&episervo_media_open_run_images, "episervo_media_open_run_images");
  return std::unique_ptr<RunImageWriter>(open(scenario, scene, run_dir, scene_file, warnings));
}

std::unique_ptr<sim::FeatureCamera> makeRenderedFeatureCamera(const sim::Scenario& scenario,
                                                              const vision::Scene& scene) {
  static const auto make = moduleFunction(&episervo_media_make_feature_camera, "episervo_media_make_feature_camera");
  return std::unique_ptr<sim::FeatureCamera>(make(scenario, scene));
}

sim::FeatureCameraFactory renderedFeatureCameras() { return &makeRenderedFeatureCamera; }

}  // namespace app
}  // namespace episervo
