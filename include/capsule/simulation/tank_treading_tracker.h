#ifndef capsule_simulation_tank_treading_tracker_h
#define capsule_simulation_tank_treading_tracker_h

#include <capsule/base/checkpoint.h>
#include <capsule/base/resumable.h>

#include <Eigen/Dense>

#include <cstddef>
#include <vector>

namespace Capsule
{
  /**
   * The tank-treading period (paper §4.2): the time a membrane node in the
   * centre shear plane takes to leave a point and come back to it. The
   * node's angle phi about the capsule centre in the x-y plane is recorded
   * (unwrapped) every step. The period is measured over the last full turn
   * before the latest record: the time since phi was 2 pi larger, found by
   * linear interpolation between records. Before a full turn exists it is
   * twice the last half turn: the steady orbit is symmetric under the
   * half-turn (x, y) -> (-x, -y) of the shear flow, so both halves take
   * equally long.
   */
  class TankTreadingTracker : public Resumable
  {
  public:
    /** The estimate and the time interval it was measured over. */
    struct Period
    {
      /** False until the node has made half a turn. */
      bool   available = false;
      double period    = 0.;
      double from = 0., to = 0.;
      /** True if measured over a full turn, false if twice a half turn. */
      bool full_turn = false;
    };

    /** Room for @p n records, so that add() does not allocate. */
    void
    reserve(std::size_t n);

    /** Records the node at @p time; @p center is the capsule centre. */
    void
    add(double                 time,
        const Eigen::Vector3d &node,
        const Eigen::Vector3d &center);

    /** The estimate ending at the latest record. */
    Period
    period() const;

    /** Puts the state into @p checkpoint (entries named "tank_treading.*"). */
    void
    save(Checkpoint &checkpoint) const override;

    /** Restores the state saved by save(); throws if it does not fit. */
    void
    load(const Checkpoint &checkpoint) override;

  private:
    /** The time at which the recorded phase last was @p phi (phases
     * decrease: shear turns the membrane clockwise); negative if never. */
    double
    time_at(double phi) const;

    std::vector<double> times, phases;
  };
} // namespace Capsule

#endif
