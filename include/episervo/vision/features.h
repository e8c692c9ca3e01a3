#pragma once
/// \file features.h
/// \brief Image features: detection, description and matching to the target image
///        (`epipoles.source: images`). OpenCV features2d is used only in src/vision/features.cpp.
///
/// The target image is described once (setTarget()); each current image is described (detect())
/// and matched to it (match()): for every current descriptor its two nearest target descriptors
/// (brute force, one distance matrix: Hamming distance for ORB and AKAZE's binary descriptors, L2 for SIFT), kept when
/// the nearest is closer than `ratio` times the second (Lowe's ratio test), and only if the target descriptor's own
/// nearest current descriptor is that one (cross-check). Each target feature is then matched at most once; the
/// correspondences are given in increasing target index, which serves as the correspondence's id
/// (vision::Correspondences::ids): the target features play the landmarks' part, with no knowledge of the scene.

#include <visp3/core/vpImage.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "episervo/vision/camera.h"

namespace episervo {
namespace vision {

enum class FeatureDetector { Orb, Akaze, Sift };

/// The name of \p d as the key `features.detector` spells it (`orb`, `akaze`, `sift`).
const char* toString(FeatureDetector d);

/// Options of the detector and the matcher (`features.*`).
struct FeatureOptions {
  FeatureDetector detector = FeatureDetector::Orb;  ///< `features.detector`
  int max_features = 1000;  ///< `features.max_features`: at most this many features per image (the strongest), >= 8
  double ratio = 0.8;       ///< `features.ratio`: Lowe's ratio test, nearest < ratio * second nearest, in (0, 1]
  /// \throws ConfigError naming the member's key.
  void validate() const;
};

/// Counts of one current image (log columns `features`, `matches`).
struct MatchStats {
  int features = 0;  ///< features detected and described in the current image
  int matches = 0;   ///< matches kept (ratio test and cross-check)
};

/// Detector, descriptor and matcher of one run. Not copyable; not thread-safe.
class FeatureMatcher {
 public:
  explicit FeatureMatcher(const FeatureOptions& options);
  ~FeatureMatcher();
  FeatureMatcher(const FeatureMatcher&) = delete;
  FeatureMatcher& operator=(const FeatureMatcher&) = delete;

  /// Detects and describes the target image; returns the number of target features.
  int setTarget(const vpImage<unsigned char>& image);
  /// The target features' positions, absolute pixels (u, v), indexed by target feature id.
  const std::vector<Eigen::Vector2d>& targetKeypoints() const;

  /// Detects and describes \p image as the current image; returns the number of features.
  int detect(const vpImage<unsigned char>& image);
  /// Matches the last detect()'s features to the target's: fills \p out (ids = target feature index,
  /// increasing; is_outlier 0) and returns the counts.
  /// \throws std::logic_error before setTarget().
  MatchStats match(Correspondences& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vision
}  // namespace episervo
