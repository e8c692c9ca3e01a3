// common::Random: reproducible across platforms (fixed known values) and statistically sane.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "episervo/common/random.h"

using episervo::common::Random;

// The first values for a few seeds, computed once with this implementation (xoshiro256**
// seeded by splitmix64). They must never change: scenario results depend on them.
TEST(Random, KnownFirstValues) {
  Random r(42, 0);
  EXPECT_EQ(r.next(), 0xb41e7a2844af093aULL);
  EXPECT_EQ(r.next(), 0x6c511d2ca502a669ULL);
  EXPECT_EQ(r.next(), 0x95f2c8633d239000ULL);
  EXPECT_EQ(r.next(), 0x28f5523366e81808ULL);

  Random s(42, 1);  // another stream of the same seed
  EXPECT_EQ(s.next(), 0x20f0ed1603a64f1bULL);
  EXPECT_EQ(s.next(), 0xd317c38a21938913ULL);

  // Derived draws are exact functions of the raw ones (uniform: multiples of 2^-53, so exact;
  // normal: one log and one sqrt, compared to 1e-15).
  Random t(7, 0);
  EXPECT_EQ(t.uniform(), 0.43342803638740557);
  EXPECT_EQ(t.uniform(), 0.21781038612512105);
  EXPECT_EQ(t.uniform(), 0.34405304190620889);
  EXPECT_NEAR(t.normal(), 0.34905943679031753, 1e-15);
  EXPECT_NEAR(t.normal(), -0.65274060236799303, 1e-15);
  EXPECT_NEAR(t.normal(), -0.6695675926394199, 1e-15);
  EXPECT_EQ(t.uniformInt(10), 1u);
  EXPECT_EQ(t.uniformInt(10), 7u);
  EXPECT_EQ(t.uniformInt(10), 3u);
}

TEST(Random, SameSeedSameSequenceAndReseed) {
  Random a(123, 5), b(123, 5), c(123, 6), d(124, 5);
  bool differs_stream = false, differs_seed = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs_stream |= x != c.next();
    differs_seed |= x != d.next();
  }
  EXPECT_TRUE(differs_stream);
  EXPECT_TRUE(differs_seed);

  Random e(9, 2);
  const double first = e.normal();
  e.normal();
  e.reseed(9, 2);  // also drops the cached second normal of the pair
  EXPECT_EQ(e.normal(), first);
}

TEST(Random, UniformMoments) {
  // n = 200000 draws: the standard error of the mean is sqrt(1/12/n) = 6.5e-4, of the
  // variance about 1/sqrt(180 n) = 1.7e-4; tolerances are ~5 standard errors.
  Random r(1, 0);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0, lo = 1.0, hi = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 3e-3);
  EXPECT_NEAR(var, 1.0 / 12.0, 1e-3);
  EXPECT_LT(lo, 1e-4);
  EXPECT_GT(hi, 1.0 - 1e-4);

  Random s(2, 0);
  for (int i = 0; i < 1000; ++i) {
    const double u = s.uniform(-3.0, 5.0);
    ASSERT_GE(u, -3.0);
    ASSERT_LT(u, 5.0);
  }
  EXPECT_EQ(s.uniform(2.5, 2.5), 2.5);
}

TEST(Random, NormalMoments) {
  // n = 200000: standard errors of mean 2.2e-3, of variance sqrt(2/n) = 3.2e-3, of the
  // third moment sqrt(15/n) = 8.7e-3, of the fourth sqrt(96/n) = 2.2e-2; tolerances ~4-5 s.e.
  Random r(3, 0);
  const int n = 200000;
  double m1 = 0.0, m2 = 0.0, m3 = 0.0, m4 = 0.0;
  int within_one = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    m1 += x;
    m2 += x * x;
    m3 += x * x * x;
    m4 += x * x * x * x;
    within_one += std::fabs(x) < 1.0;
  }
  EXPECT_NEAR(m1 / n, 0.0, 1e-2);
  EXPECT_NEAR(m2 / n, 1.0, 1.5e-2);
  EXPECT_NEAR(m3 / n, 0.0, 4e-2);
  EXPECT_NEAR(m4 / n, 3.0, 1e-1);
  EXPECT_NEAR(static_cast<double>(within_one) / n, 0.682689, 5e-3);  // P(|X| < 1)

  Random s(4, 0);
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = s.normal(10.0, 2.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 10.0, 2e-2);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 2.0, 2e-2);
}

TEST(Random, UniformIntIsUnbiasedAndInRange) {
  // 7 buckets, 70000 draws: expected 10000 each, s.d. sqrt(10000 * 6/7) = 93; tolerance 5 s.d.
  Random r(5, 0);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const auto k = r.uniformInt(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 470);
  EXPECT_EQ(r.uniformInt(0), 0u);
  EXPECT_EQ(r.uniformInt(1), 0u);
  // A range that is not a power of two and close to 2^64 exercises the rejection step.
  const std::uint64_t big = (std::uint64_t{1} << 63) + 12345;
  for (int i = 0; i < 1000; ++i) ASSERT_LT(r.uniformInt(big), big);
}
