#pragma once
/// \file video_file.h
/// \brief video.mp4 of a run: H.264 (`avc1`) that browsers play, MPEG-4 part 2
/// (`mp4v`) where
///        OpenCV has no H.264 encoder. OpenCV stays inside video_file.cpp.

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <memory>
#include <ostream>
#include <string>

namespace episervo {
namespace app {

/// An .mp4 file written frame by frame (OpenCV's cv::VideoWriter).
///
/// The constructor tries H.264 (`avc1`, through FFmpeg's libx264), then MPEG-4
/// part 2 (`mp4v`). At most one warning line goes to \p warnings: "video.mp4 in
/// MPEG-4 part 2" when only the fallback encoder exists, "video.mp4 not
/// written" when neither does (isOpen() is false then and no file is left).
/// Frames are cropped to even sizes (4:2:0 chroma needs them: an odd last row
/// or column is dropped).
class VideoFile {
 public:
  /// \param path   the file (written only if an encoder opens; any older file
  /// is replaced) \param fps    frames per second of the video \param width,
  /// height  size of every frame written [px]
  VideoFile(const std::string &path, double fps, unsigned int width, unsigned int height, std::ostream &warnings);
  ~VideoFile();  ///< closes the file (close())
  VideoFile(const VideoFile &) = delete;
  VideoFile &operator=(const VideoFile &) = delete;

  bool isOpen() const;
  /// The four-character code of the stream: "avc1", "mp4v", or "" when no
  /// encoder opened.
  const std::string &fourcc() const { return fourcc_; }
  /// Appends \p frame (of the size given to the constructor). Nothing if
  /// !isOpen(). \throws std::invalid_argument for a frame of another size.
  void write(const vpImage<vpRGBa> &frame);
  /// Finalises the file (it is playable only after this). Idempotent.
  void close();
  long frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string fourcc_;
  unsigned int width_ = 0, height_ = 0;
  long frames_ = 0;
};

}  // namespace app
}  // namespace episervo
