/// \file features.cpp
/// \brief FeatureMatcher: OpenCV features2d (ORB, AKAZE, SIFT) and brute-force matching (cv::batchDistance)
///        with the ratio test and the cross-check. The only file of the vision layer that uses features2d.

#include "episervo/vision/features.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <stdexcept>
#include <utility>
#include <vector>

#include "episervo/common/config_error.h"

namespace episervo {
namespace vision {

const char* toString(FeatureDetector d) {
  switch (d) {
    case FeatureDetector::Orb:
      return "orb";
    case FeatureDetector::Akaze:
      return "akaze";
    case FeatureDetector::Sift:
      return "sift";
  }
  return "?";
}

void FeatureOptions::validate() const {
  using namespace common;
  if (detector != FeatureDetector::Orb && detector != FeatureDetector::Akaze && detector != FeatureDetector::Sift)
    throw ConfigError(&detector, "FeatureOptions::detector", "expected orb, akaze or sift");
  requireAtLeast(max_features, 8, "FeatureOptions::max_features", " (eight correspondences at least)");
  requirePositive(ratio, "FeatureOptions::ratio");
  if (!(ratio <= 1.0))
    throw ConfigError(&ratio, "FeatureOptions::ratio", "expected a value in (0, 1], got " + show(ratio));
}

namespace {

/// A view of a ViSP grey image as an OpenCV matrix (no copy).
cv::Mat view(const vpImage<unsigned char>& image) {
  return cv::Mat(static_cast<int>(image.getHeight()), static_cast<int>(image.getWidth()), CV_8UC1,
                 const_cast<unsigned char*>(image.bitmap));
}

/// Hamming distances of binary descriptors (rows of \p a against rows of \p b, CV_8U) into \p out (CV_32F),
/// with the CPU's popcount instruction: OpenCV's kernel of this build counts bits by table (about 10x slower).
__attribute__((target("popcnt"))) void hammingPopcnt(const cv::Mat& a, const cv::Mat& b, cv::Mat& out) {
  const int n = a.cols, words = n / 8;
  out.create(a.rows, b.rows, CV_32F);
  std::vector<std::uint64_t> bw(static_cast<std::size_t>(b.rows) * static_cast<std::size_t>(words));
  for (int j = 0; j < b.rows; ++j) std::memcpy(&bw[static_cast<std::size_t>(j) * words], b.ptr(j), 8u * words);
  std::vector<std::uint64_t> aw(static_cast<std::size_t>(words));
  for (int i = 0; i < a.rows; ++i) {
    std::memcpy(aw.data(), a.ptr(i), 8u * words);
    const unsigned char* ai = a.ptr(i);
    float* row = out.ptr<float>(i);
    for (int j = 0; j < b.rows; ++j) {
      const std::uint64_t* bj = &bw[static_cast<std::size_t>(j) * words];
      int d = 0;
      for (int w = 0; w < words; ++w) d += __builtin_popcountll(aw[static_cast<std::size_t>(w)] ^ bj[w]);
      const unsigned char* bb = b.ptr(j);
      for (int k = 8 * words; k < n; ++k) d += __builtin_popcount(static_cast<unsigned>(ai[k] ^ bb[k]));
      row[j] = static_cast<float>(d);
    }
  }
}

/// The CPU has AVX-512's 64-bit popcount (hammingAvx512()).
bool hasAvx512Popcount() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vpopcntdq");
  return yes;
}

/// The target descriptors \p b, of whole 64-bit words, transposed for hammingAvx512(): word w of descriptor j at
/// words[w * stride + j], stride = b.rows rounded up to 8 (the padding zero). Done once per target image.
void transposeWords(const cv::Mat& b, std::vector<std::uint64_t>& words, int& stride) {
  const int n = b.cols / 8;
  stride = (b.rows + 7) / 8 * 8;
  words.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(stride), 0);
  for (int j = 0; j < b.rows; ++j) {
    for (int w = 0; w < n; ++w) std::memcpy(&words[static_cast<std::size_t>(w) * stride + j], b.ptr(j) + 8 * w, 8);
  }
}

/// The same distances as hammingPopcnt with AVX-512's 64-bit popcount, eight target descriptors at a time, against
/// the target's words transposed once (transposeWords(): \p nb descriptors, \p stride): 1 M distances (1000 x 1000
/// ORB features) in about a fifth of the scalar loop's time. Descriptors of whole 64-bit words only (ORB: 32 bytes);
/// the same integers as hammingPopcnt, so the same matches. \p row_words: scratch, reused between frames.
__attribute__((target("avx512f,avx512vpopcntdq"))) void hammingAvx512(const cv::Mat& a,
                                                                      const std::vector<std::uint64_t>& soa, int nb,
                                                                      int stride, std::vector<std::uint64_t>& row_words,
                                                                      cv::Mat& out) {
  const int words = a.cols / 8;
  out.create(a.rows, nb, CV_32F);
  row_words.resize(static_cast<std::size_t>(words));
  alignas(64) std::uint64_t sums[8];
  for (int i = 0; i < a.rows; ++i) {
    std::memcpy(row_words.data(), a.ptr(i), 8u * words);
    float* row = out.ptr<float>(i);
    for (int j = 0; j < stride; j += 8) {
      __m512i acc = _mm512_setzero_si512();
      for (int w = 0; w < words; ++w) {
        const __m512i t = _mm512_loadu_si512(&soa[static_cast<std::size_t>(w) * stride + j]);
        const __m512i x =
            _mm512_xor_si512(t, _mm512_set1_epi64(static_cast<long long>(row_words[static_cast<std::size_t>(w)])));
        acc = _mm512_add_epi64(acc, _mm512_popcnt_epi64(x));
      }
      _mm512_store_si512(sums, acc);
      for (int k = 0; k < 8 && j + k < nb; ++k) row[j + k] = static_cast<float>(sums[k]);
    }
  }
}

}  // namespace

struct FeatureMatcher::Impl {
  FeatureOptions options;
  cv::Ptr<cv::Feature2D> feature;
  std::vector<cv::KeyPoint> target_keys, current_keys;
  cv::Mat target_desc, current_desc;
  std::vector<Eigen::Vector2d> target_points;
  bool has_target = false;
  int norm = cv::NORM_HAMMING;
  cv::Mat raw_distances, distances;  // current x target descriptor distances
  std::vector<int> best_current;     // per target: its nearest current descriptor
  std::vector<float> best_current_distance;
  std::vector<std::pair<int, int>> candidates;  // (target, current) after the ratio test
  std::vector<std::pair<int, int>> kept;        // ... and the cross-check
  /// The target's descriptors transposed for hammingAvx512() (empty when that kernel is not used).
  std::vector<std::uint64_t> target_words, row_words;
  int target_stride = 0;

  explicit Impl(const FeatureOptions& o) : options(o) {
    options.validate();
    switch (options.detector) {
      case FeatureDetector::Orb:
        feature = cv::ORB::create(options.max_features);
        break;
      case FeatureDetector::Akaze:
        feature = cv::AKAZE::create();
        break;
      case FeatureDetector::Sift:
        feature = cv::SIFT::create(options.max_features);
        norm = cv::NORM_L2;
        break;
    }
  }

  void describe(const vpImage<unsigned char>& image, std::vector<cv::KeyPoint>& keys, cv::Mat& desc) {
    const cv::Mat m = view(image);
    keys.clear();
    if (options.detector != FeatureDetector::Akaze) {
      // ORB and SIFT keep the strongest max_features themselves; one pass builds the pyramid once.
      feature->detectAndCompute(m, cv::noArray(), keys, desc);
      return;
    }
    // AKAZE has no cap of its own: the strongest max_features, then their descriptors.
    feature->detect(m, keys);
    if (static_cast<int>(keys.size()) > options.max_features)
      cv::KeyPointsFilter::retainBest(keys, options.max_features);
    if (static_cast<int>(keys.size()) > options.max_features)
      keys.resize(static_cast<std::size_t>(options.max_features));
    feature->compute(m, keys, desc);
  }
};

FeatureMatcher::FeatureMatcher(const FeatureOptions& options) : impl_(std::make_unique<Impl>(options)) {}
FeatureMatcher::~FeatureMatcher() = default;

int FeatureMatcher::setTarget(const vpImage<unsigned char>& image) {
  Impl& d = *impl_;
  d.describe(image, d.target_keys, d.target_desc);
  d.target_points.clear();
  for (const cv::KeyPoint& k : d.target_keys) d.target_points.emplace_back(k.pt.x, k.pt.y);
  d.target_words.clear();
  if (d.norm == cv::NORM_HAMMING && hasAvx512Popcount() && d.target_desc.cols % 8 == 0)
    transposeWords(d.target_desc, d.target_words, d.target_stride);
  d.has_target = true;
  return static_cast<int>(d.target_keys.size());
}

const std::vector<Eigen::Vector2d>& FeatureMatcher::targetKeypoints() const { return impl_->target_points; }

int FeatureMatcher::detect(const vpImage<unsigned char>& image) {
  impl_->describe(image, impl_->current_keys, impl_->current_desc);
  return static_cast<int>(impl_->current_keys.size());
}

MatchStats FeatureMatcher::match(Correspondences& out) {
  Impl& d = *impl_;
  if (!d.has_target) throw std::logic_error("FeatureMatcher::match: no target image (setTarget)");
  out.clear();
  MatchStats stats;
  stats.features = static_cast<int>(d.current_keys.size());
  if (d.current_keys.size() < 2 || d.target_keys.size() < 2) return stats;
  // One distance matrix (rows: current, columns: target) serves both directions: the two nearest
  // target descriptors of each current one (ratio test) and the nearest current one of each target
  // (cross-check); OpenCV's BFMatcher would compute it twice (knnMatch both ways).
  // Hamming distances come as integers (OpenCV has no float Hamming kernel), L2 as floats.
  if (!d.target_words.empty() && d.current_desc.cols == d.target_desc.cols) {
    hammingAvx512(d.current_desc, d.target_words, d.target_desc.rows, d.target_stride, d.row_words, d.distances);
  } else if (d.norm == cv::NORM_HAMMING && __builtin_cpu_supports("popcnt")) {
    hammingPopcnt(d.current_desc, d.target_desc, d.distances);
  } else {
    cv::batchDistance(d.current_desc, d.target_desc, d.raw_distances, -1, cv::noArray(), d.norm, 0);
    d.raw_distances.convertTo(d.distances, CV_32F);
  }
  const int nc = d.distances.rows, nt = d.distances.cols;
  d.best_current.assign(static_cast<std::size_t>(nt), -1);
  d.best_current_distance.assign(static_cast<std::size_t>(nt), std::numeric_limits<float>::infinity());
  d.kept.clear();
  d.candidates.clear();
  for (int c = 0; c < nc; ++c) {
    const float* row = d.distances.ptr<float>(c);
    float first = std::numeric_limits<float>::infinity(), second = first;
    int best = -1;
    for (int t = 0; t < nt; ++t) {
      const float x = row[t];
      if (x < first) {
        second = first;
        first = x;
        best = t;
      } else if (x < second) {
        second = x;
      }
      if (x < d.best_current_distance[static_cast<std::size_t>(t)]) {
        d.best_current_distance[static_cast<std::size_t>(t)] = x;
        d.best_current[static_cast<std::size_t>(t)] = c;
      }
    }
    if (best >= 0 && first < d.options.ratio * second) d.candidates.emplace_back(best, c);  // ratio test
  }
  for (const auto& [t, c] : d.candidates) {
    if (d.best_current[static_cast<std::size_t>(t)] == c) d.kept.emplace_back(t, c);  // cross-check
  }
  std::sort(d.kept.begin(), d.kept.end());  // increasing target index; unique by the cross-check
  for (const auto& [t, c] : d.kept) {
    out.ids.push_back(t);
    out.current.emplace_back(d.current_keys[static_cast<std::size_t>(c)].pt.x,
                             d.current_keys[static_cast<std::size_t>(c)].pt.y);
    out.target.push_back(d.target_points[static_cast<std::size_t>(t)]);
    out.is_outlier.push_back(0);
  }
  stats.matches = static_cast<int>(out.size());
  return stats;
}

}  // namespace vision
}  // namespace episervo
