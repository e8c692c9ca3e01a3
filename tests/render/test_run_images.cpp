// Images, composites and video of a run (`output.images`, `output.video`): the files a run
// writes, their number and size, the video read back by OpenCV, the frame schedule (same as the
// Simulation's camera frames), a missing or unreadable texture (exit 2, nothing written), and a
// machine without a video encoder (one warning, the PNGs kept).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>
#include <visp3/io/vpImageIo.h>

#include "episervo/app/run_command.h"
#include "episervo/app/run_images.h"
#include "episervo/sim/scenario.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;
using episervo::app::ImageSchedule;
using episervo::app::RunOptions;
using episervo::sim::OutputConfig;
using episervo::sim::Scenario;

namespace {

const std::string kSource = EPISERVO_SOURCE_DIR;
const std::string kFig2c = kSource + "/config/scenarios/fig2_c.yaml";
const std::string kScene = kSource + "/scenes/default.yaml";

struct RunResult {
  int status = -1;
  std::string out, err;
};

RunResult run(const std::string& scenario, const std::vector<std::string>& sets, const std::string& out_dir) {
  RunOptions o;
  o.scenario_path = scenario;
  o.overrides = sets;
  o.out_dir = out_dir;
  o.progress = false;
  std::ostringstream out, err;
  RunResult r;
  r.status = episervo::app::runScenario(o, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

/// The sorted names in \p dir that start with \p prefix.
std::vector<std::string> filesWith(const fs::path& dir, const std::string& prefix) {
  std::vector<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(prefix, 0) == 0) names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string frameName(const std::string& prefix, int k) {
  char b[64];
  std::snprintf(b, sizeof b, "%s_%05d.png", prefix.c_str(), k);
  return b;
}

vpImage<vpRGBa> readPng(const fs::path& p) {
  vpImage<vpRGBa> I;
  vpImageIo::read(I, p.string());
  return I;
}

/// Number of distinct colours of \p I (capped at 1000): a uniform image has 1.
std::size_t colours(const vpImage<vpRGBa>& I) {
  std::set<unsigned int> seen;
  for (unsigned int k = 0; k < I.getSize() && seen.size() < 1000; k += 7) {
    const vpRGBa& c = I.bitmap[k];
    seen.insert((unsigned(c.R) << 16) | (unsigned(c.G) << 8) | c.B);
  }
  return seen.size();
}

/// Pixels of colour (r, g, b) in columns [0, width) of \p I.
std::size_t countColour(const vpImage<vpRGBa>& I, unsigned int width, unsigned char r, unsigned char g,
                        unsigned char b) {
  std::size_t n = 0;
  for (unsigned int i = 0; i < I.getHeight(); ++i)
    for (unsigned int j = 0; j < std::min(width, I.getWidth()); ++j)
      n += (I[i][j].R == r && I[i][j].G == g && I[i][j].B == b) ? 1 : 0;
  return n;
}

/// Frames of \p path as OpenCV decodes them; \p size receives the frame size, \p fourcc the codec.
int videoFrames(const fs::path& path, cv::Size& size, std::string* fourcc = nullptr) {
  cv::VideoCapture cap(path.string());
  if (!cap.isOpened()) return -1;
  if (fourcc) {
    const int c = static_cast<int>(cap.get(cv::CAP_PROP_FOURCC));
    *fourcc = {static_cast<char>(c & 0xff), static_cast<char>((c >> 8) & 0xff), static_cast<char>((c >> 16) & 0xff),
               static_cast<char>((c >> 24) & 0xff)};
  }
  int n = 0;
  cv::Mat f;
  while (cap.read(f)) {
    size = f.size();
    ++n;
  }
  return n;
}

/// Rows of log.csv whose column \p name is 1.
int rowsWithOne(const fs::path& log, const std::string& name) {
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) header.push_back(c);
  }
  const auto col = std::find(header.begin(), header.end(), name) - header.begin();
  if (col == static_cast<long>(header.size())) return -1;
  int n = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string c;
    for (long k = 0; std::getline(ss, c, ','); ++k) {
      if (k == col) {
        n += c == "1" ? 1 : 0;
        break;
      }
    }
  }
  return n;
}

class RunImages : public episervo::test::ScratchDirTest {
 protected:
  RunImages() : ScratchDirTest("episervo_run_images_") {}

  /// Checks the layout of a run with images: target.png, cam_/view_ 0..frames-1, sizes, content.
  void expectImages(const fs::path& out, int frames, unsigned int w, unsigned int h) {
    const fs::path images = out / "images";
    ASSERT_TRUE(fs::is_regular_file(images / "target.png"));
    const std::vector<std::string> cams = filesWith(images, "cam_"), views = filesWith(images, "view_");
    ASSERT_EQ(static_cast<int>(cams.size()), frames);
    ASSERT_EQ(static_cast<int>(views.size()), frames);
    for (int k = 0; k < frames; ++k) {
      EXPECT_EQ(cams[k], frameName("cam", k));
      EXPECT_EQ(views[k], frameName("view", k));
      EXPECT_GT(fs::file_size(images / cams[k]), 1000u);
      EXPECT_GT(fs::file_size(images / views[k]), 1000u);
    }
    const vpImage<vpRGBa> target = readPng(images / "target.png");
    EXPECT_EQ(target.getWidth(), w);
    EXPECT_EQ(target.getHeight(), h);
    EXPECT_GT(colours(target), 20u);
    for (int k : {0, frames - 1}) {
      const vpImage<vpRGBa> cam = readPng(images / frameName("cam", k));
      const vpImage<vpRGBa> view = readPng(images / frameName("view", k));
      EXPECT_EQ(cam.getWidth(), w);
      EXPECT_EQ(cam.getHeight(), h);
      EXPECT_EQ(view.getWidth(), w + h) << "composite = view width + map width (= view height)";
      EXPECT_EQ(view.getHeight(), h);
      EXPECT_GT(colours(cam), 20u);
      EXPECT_GT(colours(view), 20u);
    }
  }
};

TEST(ImageScheduleTest, OffEveryNAndCameraRate) {
  Scenario s;
  s.sim.dt_s = 0.01;
  s.output.images = OutputConfig::Images::Off;
  ImageSchedule off(s);
  EXPECT_FALSE(off.due(0, 0.0));
  EXPECT_EQ(off.frameRateHz(), 0.0);

  s.output.images = OutputConfig::Images::EveryN;
  s.output.images_every_n = 20;
  ImageSchedule every(s);
  std::vector<long> steps;
  for (long k = 0; k <= 200; ++k)
    if (every.due(k, k * 0.01)) steps.push_back(k);
  EXPECT_EQ(steps, (std::vector<long>{0, 20, 40, 60, 80, 100, 120, 140, 160, 180, 200}));
  EXPECT_DOUBLE_EQ(every.frameRateHz(), 5.0);
  EXPECT_DOUBLE_EQ(every.videoFrameRate(), 5.0);

  // Camera frame j at j / rate, taken at the first control period at or after it.
  s.output.images = OutputConfig::Images::CameraRate;
  s.camera.rate_hz = 7.0;
  ImageSchedule cam(s);
  steps.clear();
  for (long k = 0; k <= 100; ++k)
    if (cam.due(k, k * 0.01)) steps.push_back(k);
  EXPECT_EQ(steps, (std::vector<long>{0, 15, 29, 43, 58, 72, 86, 100}));

  s.camera.rate_hz = 30.0;
  ImageSchedule cam30(s);
  int n = 0;
  for (long k = 0; k <= 200; ++k) n += cam30.due(k, k * 0.01) ? 1 : 0;
  EXPECT_EQ(n, 61);  // t = 0, 1/30, ..., 2 s
  EXPECT_DOUBLE_EQ(cam30.videoFrameRate(), 30.0);

  // Faster than the control loop: one frame per period; the video is capped to 30 fps.
  s.camera.rate_hz = 250.0;
  ImageSchedule fast(s);
  n = 0;
  for (long k = 0; k <= 100; ++k) n += fast.due(k, k * 0.01) ? 1 : 0;
  EXPECT_EQ(n, 101);
  EXPECT_DOUBLE_EQ(fast.frameRateHz(), 100.0);
  EXPECT_DOUBLE_EQ(fast.videoFrameRate(), 30.0);

  // Sparse frames: the video plays at least 1 fps.
  s.output.images = OutputConfig::Images::EveryN;
  s.output.images_every_n = 500;
  EXPECT_DOUBLE_EQ(ImageSchedule(s).videoFrameRate(), 1.0);
}

TEST_F(RunImages, AnalyticEveryNWritesFramesAndVideo) {
  const fs::path out = dir_ / "out";
  const RunResult r = run(kFig2c,
                    {"scene=" + kScene, "sim.duration_s=2", "output.images=every_n", "output.images_every_n=20"},
                    out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  // The only line on stderr: the disk-use estimate printed after the first frame (README, images).
  EXPECT_EQ(r.err.rfind("episervo: images: about ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(fs::is_regular_file(out / "log.csv"));
  EXPECT_TRUE(fs::is_regular_file(out / "summary.json"));
  expectImages(out, 11, 640, 480);  // steps 0, 20, ..., 200

  // The composite's view is annotated: target squares (230, 0, 0), current crosses (0, 200, 0).
  const vpImage<vpRGBa> view = readPng(out / "images" / frameName("view", 0));
  EXPECT_GT(countColour(view, 640, 230, 0, 0), 50u);
  EXPECT_GT(countColour(view, 640, 0, 200, 0), 50u);
  // ... and the map beside it has the robot (220, 0, 0) and the path (0, 90, 255).
  const vpImage<vpRGBa> last = readPng(out / "images" / frameName("view", 10));
  std::size_t robot = 0, path = 0;
  for (unsigned int i = 0; i < last.getHeight(); ++i)
    for (unsigned int j = 640; j < last.getWidth(); ++j) {
      robot += (last[i][j].R == 220 && last[i][j].G == 0 && last[i][j].B == 0) ? 1 : 0;
      path += (last[i][j].R == 0 && last[i][j].G == 90 && last[i][j].B == 255) ? 1 : 0;
    }
  EXPECT_GT(robot, 10u);
  EXPECT_GT(path, 5u);

  // H.264, which browsers play (Debian's OpenCV encodes it with FFmpeg's libx264; the run's
  // stderr is empty, so there was no fallback warning), every frame decoded back at full size.
  cv::Size size;
  std::string fourcc;
  EXPECT_EQ(videoFrames(out / "video.mp4", size, &fourcc), 11);
  EXPECT_EQ(size, cv::Size(1120, 480));
  EXPECT_EQ(fourcc, "avc1");
}

TEST_F(RunImages, EstimatedEveryNAnnotatesTheEstimatorsCorrespondences) {
  const fs::path out = dir_ / "out";
  const RunResult r = run(kFig2c,
                    {"scene=" + kScene, "epipoles.source=estimated", "camera.noise_px=1", "sim.duration_s=2",
                     "output.images=every_n", "output.images_every_n=20"},
                    out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  expectImages(out, 11, 640, 480);
  const vpImage<vpRGBa> view = readPng(out / "images" / frameName("view", 5));
  EXPECT_GT(countColour(view, 640, 230, 0, 0), 50u);
  EXPECT_GT(countColour(view, 640, 0, 200, 0), 50u);
  cv::Size size;
  EXPECT_EQ(videoFrames(out / "video.mp4", size), 11);
}

TEST_F(RunImages, CameraRateGivesOneFramePerCameraFrame) {
  // Estimated epipoles at 10 Hz over 1 s: the images are taken exactly at the Simulation's
  // camera frames (the `frame` column of log.csv). Smaller images; no video.
  const fs::path out = dir_ / "out";
  const RunResult r = run(kFig2c,
                    {"scene=" + kScene, "epipoles.source=estimated", "camera.rate_hz=10", "sim.duration_s=1",
                     "camera.image_size_px=[320, 240]", "controller.focal_mm=3", "camera.focal_mm=3",
                     "output.images=camera_rate", "output.video=false"},
                    out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(rowsWithOne(out / "log.csv", "frame"), 11);
  expectImages(out, 11, 320, 240);
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
}

TEST_F(RunImages, JpgFormatWritesJpegFramesAndThePageShowsThem) {
  // output.image_format=jpg: every file of images/ is a JPEG (magic FF D8 FF) of the right size,
  // none is a PNG, and the run page's frame pattern names them.
  const fs::path out = dir_ / "out";
  const RunResult r = run(kFig2c,
                          {"scene=" + kScene, "sim.duration_s=1", "output.images=every_n", "output.images_every_n=50",
                           "output.image_format=jpg", "output.video=false"},
                          out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(filesWith(out / "images", "target.png").empty());
  ASSERT_EQ(filesWith(out / "images", "cam_").size(), 3u);  // steps 0, 50, 100
  for (const std::string& f :
       {std::string("target.jpg"), std::string("cam_00002.jpg"), std::string("view_00002.jpg")}) {
    std::ifstream in(out / "images" / f, std::ios::binary);
    unsigned char magic[3] = {0, 0, 0};
    in.read(reinterpret_cast<char*>(magic), 3);
    EXPECT_TRUE(magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) << f;
  }
  for (const auto& name : filesWith(out / "images", "")) EXPECT_EQ(fs::path(name).extension(), ".jpg") << name;
  const vpImage<vpRGBa> view = readPng(out / "images" / "view_00002.jpg");  // (any format ViSP reads)
  EXPECT_EQ(view.getWidth(), 1120u);
  EXPECT_EQ(view.getHeight(), 480u);
  EXPECT_GT(colours(view), 20u);
  std::ifstream page(out / "index.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("images/view_%05d.jpg"), std::string::npos);
}

TEST_F(RunImages, ImagesOffWritesNoImages) {
  const fs::path out = dir_ / "out";
  const RunResult r = run(kFig2c, {"scene=" + kScene, "sim.duration_s=1"}, out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "images"));
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  EXPECT_FALSE(fs::exists(out / "index.html"));  // the run page is for runs with images
}

TEST_F(RunImages, NoSceneRendersTheGroundOnly) {
  const fs::path out = dir_ / "out";
  const RunResult r = run(kFig2c, {"sim.duration_s=1", "output.images=every_n", "output.images_every_n=50"}, out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  expectImages(out, 3, 640, 480);
}

/// A scenario (in \p dir) whose scene has a wall textured with \p texture (relative to the scene).
std::string scenarioWithTexture(const fs::path& dir, const std::string& texture) {
  std::ofstream(dir / "scene.yaml") << "name: bad_texture\n"
                                       "landmarks:\n"
                                       "  - [0, -1, 10]\n"
                                       "quads:\n"
                                       "  - {corner_m: [-4, -2, 12], u_edge_m: [8, 0, 0], v_edge_m: [0, 2.5, 0],\n"
                                       "     texture: {image: "
                                    << texture << "}}\n";
  std::ofstream(dir / "scenario.yaml") << "name: bad_texture\n"
                                          "scene: scene.yaml\n"
                                          "sim: {duration_s: 1}\n"
                                          "output: {images: every_n, images_every_n: 10}\n";
  return (dir / "scenario.yaml").string();
}

/// Nothing named out* is left in \p dir (neither the run directory nor a temporary sibling).
void expectNoOutput(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().filename().string().rfind("out", 0), 0u) << e.path();
}

TEST_F(RunImages, MissingTextureExitsWithStatus2AndWritesNothing) {
  const std::string scenario = scenarioWithTexture(dir_, "textures/missing.png");
  const RunResult r = run(scenario, {}, (dir_ / "out").string());
  EXPECT_EQ(r.status, episervo::app::kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("missing.png"), std::string::npos) << r.err;
  expectNoOutput(dir_);
}

TEST_F(RunImages, UnreadableTextureExitsWithStatus2NamingTheKey) {
  // The file exists (the scene loader accepts it) but is not an image: the renderer's
  // TextureError becomes an InputError naming the scene file, the line and the key.
  std::ofstream(dir_ / "garbage.png") << "this is not a PNG file\n";
  const std::string scenario = scenarioWithTexture(dir_, "garbage.png");
  const RunResult r = run(scenario, {}, (dir_ / "out").string());
  EXPECT_EQ(r.status, episervo::app::kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("scene.yaml:6: quads[0].texture.image: texture image cannot be read"), std::string::npos)
      << r.err;
  expectNoOutput(dir_);

  // With images off nothing is rendered, so the texture is never read: the run succeeds.
  const RunResult off = run(scenario, {"output.images=off"}, (dir_ / "out").string());
  EXPECT_EQ(off.status, 0) << off.err;
}

TEST_F(RunImages, WithoutAVideoEncoderWarnsOnceAndKeepsTheImages) {
  // OpenCV's FFmpeg and GStreamer back-ends switched off: no writer can encode avc1 or mp4v.
  const fs::path out = dir_ / "out";
  const std::string cmd = "OPENCV_VIDEOIO_PRIORITY_FFMPEG=0 OPENCV_VIDEOIO_PRIORITY_GSTREAMER=0 " +
                          std::string(EPISERVO_BINARY) + " run " + kFig2c + " --set scene=" + kScene +
                          " --set sim.duration_s=1 --set output.images=every_n --set output.images_every_n=50" +
                          " --no-progress --out " + out.string() + " 2>" + (dir_ / "stderr.txt").string() +
                          " >/dev/null";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 0);
  std::ifstream in(dir_ / "stderr.txt");
  std::string line;
  int warnings = 0;
  while (std::getline(in, line)) warnings += line.find("episervo: warning: video.mp4 not written") == 0 ? 1 : 0;
  EXPECT_EQ(warnings, 1);
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  expectImages(out, 3, 640, 480);
}

}  // namespace
