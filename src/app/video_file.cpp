#include "episervo/app/video_file.h"

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <system_error>

namespace episervo {
namespace app {

struct VideoFile::Impl {
  cv::VideoWriter writer;
  cv::Mat bgr;
};

VideoFile::VideoFile(const std::string &path, double fps, unsigned int width, unsigned int height,
                     std::ostream &warnings)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  const cv::Size size(static_cast<int>(width & ~1u), static_cast<int>(height & ~1u));
  // OpenCV logs each failed attempt ("Could not find encoder ..."); the one
  // warning below says it.
  const cv::utils::logging::LogLevel level = cv::utils::logging::getLogLevel();
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  for (const char *code : {"avc1", "mp4v"}) {
    if (size.width <= 0 || size.height <= 0) break;
    const int fourcc = cv::VideoWriter::fourcc(code[0], code[1], code[2], code[3]);
    if (impl_->writer.open(path, fourcc, fps, size, true)) {
      fourcc_ = code;
      break;
    }
  }
  cv::utils::logging::setLogLevel(level);
  if (fourcc_ == "mp4v") {
    warnings << "episervo: warning: video.mp4 in MPEG-4 part 2 ('mp4v'), which "
                "browsers do not play: OpenCV's "
                "video I/O has no H.264 ('avc1') encoder here (FFmpeg with "
                "libx264)\n";
  } else if (fourcc_.empty()) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
    warnings << "episervo: warning: video.mp4 not written: OpenCV's video I/O "
                "has neither an H.264 ('avc1') nor an "
                "MPEG-4 ('mp4v') encoder here (no FFmpeg or GStreamer "
                "back-end); the frames are kept as "
                "images/view_*.png\n";
  }
}

VideoFile::~VideoFile() { close(); }

bool VideoFile::isOpen() const { return impl_->writer.isOpened(); }

void VideoFile::write(const vpImage<vpRGBa> &frame) {
  if (!isOpen()) return;
  if (frame.getWidth() != width_ || frame.getHeight() != height_)
    throw std::invalid_argument("VideoFile::write: a frame of " + std::to_string(frame.getWidth()) + " x " +
                                std::to_string(frame.getHeight()) + " px in a video of " + std::to_string(width_) +
                                " x " + std::to_string(height_) + " px");
  // vpRGBa is 4 bytes R, G, B, A; OpenCV writes BGR.
  const cv::Mat rgba(static_cast<int>(height_), static_cast<int>(width_), CV_8UC4, const_cast<vpRGBa *>(frame.bitmap));
  cv::cvtColor(rgba(cv::Rect(0, 0, static_cast<int>(width_ & ~1u), static_cast<int>(height_ & ~1u))), impl_->bgr,
               cv::COLOR_RGBA2BGR);
  impl_->writer.write(impl_->bgr);
  ++frames_;
}

void VideoFile::close() {
  if (impl_ && impl_->writer.isOpened()) impl_->writer.release();
}

}  // namespace app
}  // namespace episervo
