#include <capsule/simulation/tank_treading_tracker.h>

#include <cmath>

namespace Capsule
{
  void
  TankTreadingTracker::reserve(const std::size_t n)
  {
    times.reserve(n);
    phases.reserve(n);
  }



  void
  TankTreadingTracker::add(const double           time,
                           const Eigen::Vector3d &node,
                           const Eigen::Vector3d &center)
  {
    double phi = std::atan2(node[1] - center[1], node[0] - center[0]);
    // Unwrap: the node moves less than half a turn between records.
    if (!phases.empty())
      phi += 2. * M_PI * std::round((phases.back() - phi) / (2. * M_PI));
    times.push_back(time);
    phases.push_back(phi);
  }



  double
  TankTreadingTracker::time_at(const double phi) const
  {
    for (std::size_t i = phases.size() - 1; i > 0; --i)
      if (phases[i] <= phi && phases[i - 1] > phi)
        return times[i - 1] + (times[i] - times[i - 1]) *
                                (phases[i - 1] - phi) /
                                (phases[i - 1] - phases[i]);
    return -1.;
  }



  TankTreadingTracker::Period
  TankTreadingTracker::period() const
  {
    Period p;
    if (phases.size() < 2)
      return p;
    p.to = times.back();
    for (const bool full : {true, false})
      {
        const double t = time_at(phases.back() + (full ? 2. : 1.) * M_PI);
        if (t >= 0.)
          {
            p.available = true;
            p.full_turn = full;
            p.from      = t;
            p.period    = (full ? 1. : 2.) * (p.to - t);
            return p;
          }
      }
    return p;
  }



  void
  TankTreadingTracker::save(Checkpoint &checkpoint) const
  {
    checkpoint.set("tank_treading.times", times);
    checkpoint.set("tank_treading.phases", phases);
  }



  void
  TankTreadingTracker::load(const Checkpoint &checkpoint)
  {
    const auto &t = checkpoint.get("tank_treading.times");
    const auto &p = checkpoint.get("tank_treading.phases", t.size());
    // Within the reserved capacity: no allocation in the time loop later.
    times.assign(t.begin(), t.end());
    phases.assign(p.begin(), p.end());
  }
} // namespace Capsule
