#include "episervo/common/random.h"

#include <cmath>

namespace episervo {
namespace common {

namespace {

/// splitmix64 (Steele, Lea & Flood, 2014): advances \p x and returns a well-mixed output.
std::uint64_t splitmix64(std::uint64_t& x) {
  x += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = x;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

Random::Random(std::uint64_t seed, std::uint64_t stream) { reseed(seed, stream); }

void Random::reseed(std::uint64_t seed, std::uint64_t stream) {
  // Mix the stream id through splitmix64 first, so (seed, stream) and (seed', stream')
  // with seed ^ stream == seed' ^ stream' still start far apart.
  std::uint64_t s = stream ^ 0x6A09E667F3BCC909ULL;
  std::uint64_t x = seed ^ splitmix64(s);
  for (auto& word : state_) word = splitmix64(x);
  // xoshiro's only forbidden state is all zeros; splitmix64 cannot produce four zeros
  // in a row, but stay safe.
  if ((state_[0] | state_[1] | state_[2] | state_[3]) == 0) state_[0] = 1;
  has_spare_normal_ = false;
  spare_normal_ = 0.0;
}

std::uint64_t Random::next() {
  const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
  const std::uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = rotl(state_[3], 45);
  return result;
}

double Random::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Random::uniform(double a, double b) { return a + (b - a) * uniform(); }

std::uint64_t Random::uniformInt(std::uint64_t n) {
  if (n == 0) return 0;
  // 2^64 mod n: outputs below it would make the low residues more likely.
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t r = next();
    if (r >= threshold) return r % n;
  }
}

double Random::normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  double u = 0.0, v = 0.0, s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_normal_ = v * factor;
  has_spare_normal_ = true;
  return u * factor;
}

double Random::normal(double mean, double stddev) { return mean + stddev * normal(); }

}  // namespace common
}  // namespace episervo
