#include "decisions.h"

namespace episervo {
namespace vision {

namespace {

class FastDecisionGeometry final : public DecisionGeometry {
public:
  bool homography(const two_view::PointPairs& pairs, Eigen::Matrix3d& H) override {
    return two_view::dltHomography(pairs, buffers_, H);
  }
  void refineHomography(Eigen::Matrix3d& H) override { two_view::refineHomography(buffers_, H); }
  void reserve(std::size_t n) override {
    buffers_.current.reserve(n);
    buffers_.target.reserve(n);
  }
  bool cheirality(const Eigen::Matrix3d& E, const Eigen::Matrix3d& K, const two_view::PointPairs& pairs,
                  double max_depth, two_view::RelativePose& pose, std::uint8_t* mask) override {
    return two_view::cheirality(E, K, pairs, max_depth, pose, mask);
  }

private:
  two_view::HomographyBuffers buffers_;
};

}  // namespace

std::unique_ptr<DecisionGeometry> makeDecisionGeometry(Decisions decisions) {
  if (decisions == Decisions::OpenCv) return makeOpenCvDecisionGeometry();
  return std::make_unique<FastDecisionGeometry>();
}

}  // namespace vision
}  // namespace episervo
