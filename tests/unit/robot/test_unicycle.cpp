// Unicycle (4): exact zero-order-hold integration and per-axis actuator limits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "episervo/robot/unicycle.h"

using episervo::geometry::Pose2;
using episervo::robot::ActuatorLimits;
using episervo::robot::integrate;
using episervo::robot::Twist;

TEST(Unicycle, StraightLineWhenOmegaIsZero) {
  const Pose2 p{1.0, -2.0, 0.3};
  const Pose2 q = integrate(p, {0.8, 0.0}, 2.5);
  EXPECT_NEAR(q.x, 1.0 - 0.8 * 2.5 * std::sin(0.3), 1e-14);
  EXPECT_NEAR(q.z, -2.0 + 0.8 * 2.5 * std::cos(0.3), 1e-14);
  EXPECT_DOUBLE_EQ(q.phi, 0.3);
}

TEST(Unicycle, ClosedFormArc) {
  // Constant (v, w): a circle of radius v / w. Centre: p + R (-cos phi, -sin phi) for (4).
  const double v = 0.7, w = 0.4, dt = 3.0;
  const Pose2 p{-1.0, -5.0, -0.2};
  const Pose2 q = integrate(p, {v, w}, dt);
  const double R = v / w;
  const double cx = p.x - R * std::cos(p.phi), cz = p.z - R * std::sin(p.phi);
  const double phi1 = p.phi + w * dt;
  EXPECT_NEAR(q.x, cx + R * std::cos(phi1), 1e-12);
  EXPECT_NEAR(q.z, cz + R * std::sin(phi1), 1e-12);
  EXPECT_NEAR(q.phi, phi1, 1e-15);
}

TEST(Unicycle, ArcEqualsFineEulerIntegration) {
  const Twist u{1.1, -0.9};
  const Pose2 p{0.5, -3.0, 0.7};
  Pose2 e = p;
  const int n = 200000;
  const double dt = 1.5, h = dt / n;
  for (int i = 0; i < n; ++i) {  // midpoint rule, O(h^2) global error
    const double phim = e.phi + 0.5 * u.w * h;
    e.x -= u.v * std::sin(phim) * h;
    e.z += u.v * std::cos(phim) * h;
    e.phi += u.w * h;
  }
  const Pose2 q = integrate(p, u, dt);
  EXPECT_NEAR(q.x, e.x, 1e-9);
  EXPECT_NEAR(q.z, e.z, 1e-9);
}

TEST(Unicycle, SmallOmegaSeriesEqualsTheArc) {
  // Below |w dt| = 1e-6 the series replaces sin(dphi)/dphi; compare with the arc in long double.
  const Pose2 p{0.0, -1.0, 0.4};
  for (double w : {0.0, 3e-7, -8e-7}) {
    const Pose2 q = integrate(p, {1.0, w}, 1.0);
    long double x, z;
    if (w == 0.0) {
      x = p.x - std::sin(0.4L);
      z = p.z + std::cos(0.4L);
    } else {
      const long double R = 1.0L / w;
      x = p.x - R * (std::cos(0.4L) - std::cos(0.4L + w));
      z = p.z + R * (std::sin(0.4L + w) - std::sin(0.4L));
    }
    EXPECT_NEAR(q.x, static_cast<double>(x), 1e-11);
    EXPECT_NEAR(q.z, static_cast<double>(z), 1e-11);
  }
}

TEST(Unicycle, HeadingIsWrapped) {
  const Pose2 q = integrate({0.0, 0.0, 3.0}, {0.0, 1.0}, 1.0);
  EXPECT_NEAR(q.phi, 4.0 - 2.0 * M_PI, 1e-12);
}

TEST(ActuatorLimits, ClipsEachAxisOnItsOwn) {
  const ActuatorLimits lim{1.2, 2.0};
  const Twist a = lim.apply({3.0, 0.5});
  EXPECT_DOUBLE_EQ(a.v, 1.2);
  EXPECT_DOUBLE_EQ(a.w, 0.5);  // unlike a common scale factor, w is untouched
  const Twist b = lim.apply({-0.3, -7.0});
  EXPECT_DOUBLE_EQ(b.v, -0.3);
  EXPECT_DOUBLE_EQ(b.w, -2.0);
}

TEST(ActuatorLimits, NonFiniteCommandsBecomeZero) {
  const ActuatorLimits lim{1.2, 2.0};
  const Twist a = lim.apply({std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()});
  EXPECT_EQ(a.v, 0.0);
  EXPECT_EQ(a.w, 0.0);
}
