#pragma once
/// \file random.h
/// \brief A small, portable, seeded random number generator.
///
/// The standard library's engines are portable but its distributions are not: the
/// numbers `std::normal_distribution` or `std::uniform_int_distribution` produce differ
/// between libstdc++, libc++ and MSVC. Every draw here is written out, so a run with a
/// given seed gives the same numbers everywhere:
///
/// - engine: xoshiro256** (Blackman & Vigna, 2018), 256-bit state, period 2^256 - 1;
/// - seeding: the four state words are successive outputs of splitmix64 started from a
///   mix of (seed, stream), so distinct streams of one seed are independent-looking;
/// - uniform(): the top 53 bits of a 64-bit draw times 2^-53, in [0, 1);
/// - uniformInt(n): rejection of the biased low range, then modulo (unbiased);
/// - normal(): Marsaglia's polar method (uses only std::log and std::sqrt; sqrt is
///   correctly rounded by IEEE 754, log is within an ulp on every mainstream libm).
///
/// The core has no global random state: create one generator per run (or per
/// consumer, with distinct stream ids) from the scenario's seed and pass it by reference.
///
/// \code
///   episervo::common::Random rng(scenario.sim.seed, /*stream=*/1);
///   const double noise = 0.5 * rng.normal();     // N(0, 0.5^2)
///   const std::uint64_t k = rng.uniformInt(10);  // 0..9
/// \endcode

#include <array>
#include <cstdint>
#include <limits>

namespace episervo {
namespace common {

class Random {
public:
  using result_type = std::uint64_t;  ///< so Random models UniformRandomBitGenerator

  /// A generator whose sequence depends only on (seed, stream).
  explicit Random(std::uint64_t seed = 0, std::uint64_t stream = 0);

  /// Restarts the sequence of (seed, stream), as if freshly constructed.
  void reseed(std::uint64_t seed, std::uint64_t stream = 0);

  /// The next raw 64-bit output of xoshiro256**.
  std::uint64_t next();

  /// Uniform double in [0, 1), a multiple of 2^-53.
  double uniform();

  /// Uniform double in [a, b) (a + (b - a) * uniform()); a == b returns a.
  double uniform(double a, double b);

  /// Uniform integer in [0, n), without modulo bias; n == 0 returns 0.
  std::uint64_t uniformInt(std::uint64_t n);

  /// Standard normal N(0, 1) by Marsaglia's polar method (draws come in pairs; the
  /// second of a pair is kept for the next call).
  double normal();

  /// Normal with mean \p mean and standard deviation \p stddev (stddev >= 0).
  double normal(double mean, double stddev);

  /// UniformRandomBitGenerator interface (e.g. for std::shuffle; note that std::shuffle
  /// itself is not portable across standard libraries).
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() { return next(); }

private:
  std::array<std::uint64_t, 4> state_{};
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace common
}  // namespace episervo
