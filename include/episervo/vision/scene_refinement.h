#pragma once
/// \file scene_refinement.h
/// \brief Bundle adjustment of the near-goal hand-over's scene over keyframes of the path.
///
/// The hand-over's scene (vision/planar_reconstruction.h) is triangulated once, from the pair (initial, target): each
/// point carries the initial and the target image's noise, drawn once, for the whole run, and the initial camera's
/// pose C0 carries the planar F's. Near the goal the resected camera inherits those errors as a bias that no averaging
/// over frames removes (measured on the room at sigma = 1 px: 1 cm standard deviation of the lateral position at the
/// goal across seeds; with the true landmark positions the same runs end within 1.5 cm, README "Near the goal").
/// The path itself sees the scene from many places: every frame whose camera was resected can become a keyframe, and
/// the keyframes, C0 and the points are refined together (sparse Levenberg-Marquardt on the reprojection errors in
/// every view, the points eliminated by their Schur complement), the target camera held at the origin and |C0| at 1
/// (the unit of length). Each image weighs one view, as its noise does. After the refinement the scene's points and
/// C0 are replaced; the resection of the next frames uses them.
///
/// Fixed-size storage, reserved by reset(): no allocation afterwards.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "episervo/geometry/pose.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/planar_reconstruction.h"

namespace episervo {
namespace vision {

struct RefinementOptions {
  /// Keyframes kept (0: no refinement); at most SceneRefinement::kMaxKeyframes.
  int keyframes = 16;
  /// A resected frame becomes a keyframe when its centre is farther from C0 and from every keyframe than this
  /// fraction of its distance to the target (on a straight approach: a keyframe each time the distance has shrunk by
  /// this fraction, so that the keyframes span the path down to the goal) [1], >= 0.
  double min_spacing = 0.2;
  /// Observations whose reprojection error exceeds this at the start of a refinement are left out of it [px], > 0.
  double threshold_px = 4.0;
  /// Levenberg-Marquardt iterations per refinement, > 0.
  int iterations = 4;
  /// \throws std::invalid_argument naming the first offending field.
  void validate() const;
};

struct RefinementStats {
  int keyframes = 0;             ///< keyframes in the last refinement
  int refinements = 0;           ///< refinements since reset()
  std::size_t observations = 0;  ///< observations used in the last refinement
  double rms_before_px = -1.0;   ///< their RMS reprojection error before it [px]
  double rms_after_px = -1.0;    ///< and after it [px]
};

class SceneRefinement {
 public:
  static constexpr int kMaxKeyframes = 16;
  /// Forgets every keyframe. \p frame0: the correspondences of the pair (initial, target) the scene was
  /// reconstructed from (their pixels are the initial and the target views' observations); \p capacity: the
  /// landmarks that can ever be observed (e.g. the target image's points): no allocation later.
  void reset(const RefinementOptions &options, const Correspondences &frame0, std::size_t capacity);
  /// A frame whose camera was resected at \p pose [initial distances, rad] (\p frame: ids increasing, current = this
  /// image, target = the target image). When it is a keyframe (RefinementOptions::min_spacing), it is stored and
  /// \p scene (points and C0) is refined; returns true then. \p pose is refined with it.
  bool observe(geometry::Pose2 &pose, const Correspondences &frame, const CameraModel &camera, Reconstruction &scene);
  const RefinementStats &stats() const { return stats_; }

 private:
  /// Slot of landmark \p id (a column of the observation tables), -1 if none and none can be added.
  int slot(int id, bool add);
  void refine(const CameraModel &camera, Reconstruction &scene);

  RefinementOptions options_;
  std::size_t capacity_ = 0;
  std::vector<int> slot_ids_;                            ///< ids with a slot, increasing
  std::vector<int> slot_of_;                             ///< the slot of slot_ids_[k]
  std::vector<Eigen::Vector2d> target_px_, initial_px_;  ///< by slot
  std::vector<std::uint8_t> has_target_, has_initial_;
  int keyframes_ = 0;
  std::array<Eigen::Vector3d, kMaxKeyframes> keyframe_pose_;  ///< (x, z, phi) of each keyframe
  std::vector<Eigen::Vector2d> keyframe_px_;    ///< [keyframe * capacity + slot]
  std::vector<std::uint8_t> keyframe_has_;
  // Work buffers of refine(), sized by reset().
  std::vector<int> point_slot_;
  std::vector<std::uint8_t> used_;  ///< [point * (kMaxKeyframes + 2) + view]
  std::vector<Eigen::Matrix3d> W_;  ///< Jc^T Jx of each used observation, same index, of the last normal equations
  std::vector<Eigen::Matrix3d> Hpp_inv_;
  std::vector<Eigen::Vector3d> gp_;
  std::vector<Eigen::Vector3d> trial_points_;
  std::array<Eigen::Vector3d, kMaxKeyframes> trial_pose_;
  RefinementStats stats_;
};

}  // namespace vision
}  // namespace episervo
