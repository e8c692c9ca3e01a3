#pragma once
/// \file run_images.h
/// \brief Images, composites and video of a run (`output.images`, `output.video`).
///
/// With `output.images` on, a run directory also holds
/// \code
///   images/target.png        the target view: the camera at (0, 0, 0 deg), the teach-by-showing image
///   images/cam_00000.png     the current view at output frame 0, 1, 2, ...
///   images/view_00000.png    the composite of that frame: annotated view | top-down map
///   video.mp4                the composites as a video (output.video: true; H.264 `avc1`, or
///                            MPEG-4 part 2 `mp4v` where OpenCV has no H.264 encoder: VideoFile)
///   index.html               the run page (run_page.h; written by runToFolder())
/// \endcode
/// Which control periods give a frame (ImageSchedule):
///  - `every_n`: steps 0, N, 2N, ... (N = `output.images_every_n`);
///  - `camera_rate`: camera frame j is due at t = j / `camera.rate_hz` and taken at the first
///    control period at or after it, as Simulation does for estimated epipoles (several frames
///    due within one period give one output frame).
///
/// The view is rendered with the TRUE camera (alpha_x = camera.focal_mm / camera.pixel_mm,
/// camera.image_size_px, principal point at the centre) by one OsmesaRenderer per run, and
/// composed by one render::FrameComposer. The annotation shows the current points, the target
/// points and the lines joining them (estimated epipoles: the correspondences the estimator
/// used at its last frame, noise and outliers included; analytic epipoles: the scene's
/// landmarks projected at the current and target poses and matched by id), the epipole e_cx
/// the task received (an arrow at the border when outside the image), the law in force and the
/// time; below them, the epipoles with their references (18), the applied command (v, w) and the
/// true pose, and with estimated epipoles the estimator's inliers / points (and its refusal);
/// a legend of the glyphs at the bottom. The map shows the scene, the target, the path so far
/// and the robot's heading, with a small legend in its least busy corner; its bounds are fixed
/// for the run (scene, initial pose).
///
/// The video's frame rate is the output frame rate (1 / (N dt) or camera.rate_hz), clamped to
/// [1, 30] fps (1 fps: a slide show of sparse frames; 30 fps: slower than real time). Video
/// frames have even sizes: with an odd image size the last row or column is dropped (the PNGs
/// are exact). The codec is H.264 (`avc1`); where OpenCV has no H.264 encoder, MPEG-4 part 2
/// (`mp4v`) with one warning; with neither, one warning and the PNGs are kept; the run still
/// succeeds (VideoFile).
///
/// The writer lives in a module loaded on demand, libepiservo_media.so (next to the episervo
/// executable; src/app/CMakeLists.txt): rendering (OSMesa), image files (ViSP's io, OpenCV's
/// imgcodecs) and the video (OpenCV's videoio) bring about 220 shared libraries, which a run
/// without images does not load (README, "Performance": start-up).
///
/// Usage (what `episervo run` does):
/// \code
///   auto images = episervo::app::openRunImageWriter(scenario, scene, dir.tempPath(), scenario.scene, std::cerr);
///   simulation.run([&](const episervo::sim::StepRecord& r) {
///     images->record(r, simulation.source().lastCorrespondences());
///   });
///   images->finish();
/// \endcode

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "episervo/sim/scenario.h"
#include "episervo/sim/step_record.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace app {

/// "png" or "jpg": the extension of the files of images/ (`output.image_format`).
const char* imageExtension(sim::OutputConfig::ImageFormat format);

/// Which control periods produce an output frame, from `output.images`.
class ImageSchedule {
 public:
  /// \param scenario uses output.images, output.images_every_n, camera.rate_hz and sim.dt_s.
  explicit ImageSchedule(const sim::Scenario& scenario);

  /// True if the control period \p step (at time \p t_s = step dt) gives a frame. Stateful for
  /// `camera_rate`: call it once per step, in increasing order. Always false with `off`.
  bool due(long step, double t_s);

  /// Output frames per simulated second [Hz] (0 with `off`).
  double frameRateHz() const { return rate_hz_; }

  /// Frame rate of video.mp4 [fps]: frameRateHz() clamped to [1, 30].
  double videoFrameRate() const;

 private:
  sim::OutputConfig::Images mode_;
  long every_n_ = 1;
  double period_s_ = 0.0;   ///< camera period (camera_rate)
  long next_frame_ = 0;     ///< index j of the next camera frame, at t = j / rate
  double rate_hz_ = 0.0;
};

/// Writes images/, the composites and video.mp4 of one run. Not copyable; one per run.
/// An interface: openRunImageWriter() gives the implementation, which the media module holds.
class RunImageWriter {
 public:
  RunImageWriter() = default;
  virtual ~RunImageWriter() = default;
  RunImageWriter(const RunImageWriter&) = delete;
  RunImageWriter& operator=(const RunImageWriter&) = delete;

  /// Called for every step, in order: extends the path and, when the schedule says so, renders,
  /// annotates and writes cam_%05d.png, view_%05d.png and a video frame.
  /// \param used the correspondences the estimator used (Simulation::source().lastCorrespondences()),
  ///             or nullptr with analytic epipoles (the scene's landmarks are projected instead).
  /// \throws std::runtime_error if a PNG cannot be written.
  virtual void record(const sim::StepRecord& record, const vision::Correspondences* used = nullptr) = 0;

  /// Closes the video (the file is complete only after this). Idempotent.
  virtual void finish() = 0;

  /// Output frames written so far.
  virtual long frames() const = 0;
  /// True once a video frame was written (false: output.video off, no frame yet, or no codec).
  virtual bool videoWritten() const = 0;
  /// The video's codec: "avc1" (H.264), "mp4v" (MPEG-4 part 2, the fallback) or "" (no video).
  virtual std::string videoFourcc() const = 0;
  /// Frame rate of video.mp4 [fps] (ImageSchedule::videoFrameRate()).
  virtual double videoFrameRate() const = 0;
  /// Simulated time of each output frame written so far [s]: frame k is images/view_%05d.png
  /// and the video's frame k.
  virtual const std::vector<double>& frameTimes() const = 0;
  /// Width and height of the composites [px]: view width + map width (= view height) by view height.
  virtual unsigned int compositeWidth() const = 0;
  virtual unsigned int compositeHeight() const = 0;
};

/// Loads the media module (once per process; it stays loaded) and builds the writer of one run: the
/// renderer (OSMesa context, textures) and the composer; creates \p run_dir/images and writes
/// images/target.png.
/// \param scenario    the run's configuration (camera, output, initial pose)
/// \param scene       the loaded scene, or a Scene with only the ground when none is set; copied
/// \param run_dir     directory of the run (e.g. AtomicOutputDir::tempPath())
/// \param scene_file  the scene file as `scene` names it, for error messages ("" if none)
/// \param warnings    where the one-line "no video codec" warning goes
/// \throws InputError (file \p scene_file, key such as `quads[3].texture.image`) if a texture
///         image cannot be read; std::runtime_error if the module cannot be loaded (the message
///         names the files tried and the loader's error), or if the directory, the OSMesa context
///         or a PNG cannot be written.
std::unique_ptr<RunImageWriter> openRunImageWriter(const sim::Scenario& scenario, const vision::Scene& scene,
                                                   const std::string& run_dir, const std::string& scene_file,
                                                   std::ostream& warnings);

/// The media module's file, found next to the running executable, else in the build tree; "" if
/// neither exists.
std::string mediaModulePath();

}  // namespace app
}  // namespace episervo

/// The media module's one entry point (C linkage, looked up by dlsym): the writer of one run, with
/// the arguments of openRunImageWriter(); ownership goes to the caller.
extern "C" episervo::app::RunImageWriter* episervo_media_open_run_images(const episervo::sim::Scenario& scenario,
                                                                         const episervo::vision::Scene& scene,
                                                                         const std::string& run_dir,
                                                                         const std::string& scene_file,
                                                                         std::ostream& warnings);
