// The tank-treading period from a tracked node: a node on an inclined
// ellipse, off-centre capsule, non-uniform speed along the orbit (with the
// half-turn symmetry of shear), sampled at a fixed step. The period is
// recovered from half a turn and from a full turn, and is not reported
// before half a turn.
#include <capsule/simulation/tank_treading_tracker.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace Capsule;

namespace
{
  const double          T = 13.7;
  const Eigen::Vector3d center(0.4, -0.2, 0.1);

  /** Clockwise orbit starting at the top, period T. */
  Eigen::Vector3d
  node(const double t)
  {
    const double psi =
      M_PI / 2. - 2. * M_PI * t / T + 0.3 * std::sin(4. * M_PI * t / T);
    const double    a = 1.4, b = 0.7, incline = 0.5;
    const double    x = a * std::cos(psi), y = b * std::sin(psi);
    Eigen::Vector3d p = center;
    p[0] += std::cos(incline) * x - std::sin(incline) * y;
    p[1] += std::sin(incline) * x + std::cos(incline) * y;
    return p;
  }
} // namespace

TEST(TankTreadingTracker, PeriodOfAKnownOrbit)
{
  const double        dt = 1e-3;
  TankTreadingTracker tracker;
  tracker.reserve(static_cast<std::size_t>(2. * T / dt) + 1);
  unsigned int n = 0;
  for (; n * dt < 0.45 * T; ++n)
    tracker.add(n * dt, node(n * dt), center);
  EXPECT_FALSE(tracker.period().available);
  for (; n * dt < 0.8 * T; ++n)
    tracker.add(n * dt, node(n * dt), center);
  TankTreadingTracker::Period half = tracker.period();
  ASSERT_TRUE(half.available);
  EXPECT_FALSE(half.full_turn);
  EXPECT_NEAR(half.period, T, 1e-5 * T);
  EXPECT_NEAR(half.to - half.from, T / 2., 1e-5 * T);
  for (; n * dt < 1.9 * T; ++n)
    tracker.add(n * dt, node(n * dt), center);
  TankTreadingTracker::Period full = tracker.period();
  ASSERT_TRUE(full.available);
  EXPECT_TRUE(full.full_turn);
  EXPECT_NEAR(full.period, T, 1e-5 * T);
}
