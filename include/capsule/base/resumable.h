#ifndef capsule_base_resumable_h
#define capsule_base_resumable_h

namespace Capsule
{
  class Checkpoint;

  /**
   * State kept across time steps that a checkpoint holds: each part writes
   * and reads entries under its own prefix. FrontTrackingSimulation saves
   * and resumes its parts through one list of these, so a new stateful
   * part is one entry of that list.
   */
  class Resumable
  {
  public:
    virtual ~Resumable() = default;

    /** The state as entries of @p checkpoint (on the root). */
    virtual void
    save(Checkpoint &checkpoint) const = 0;

    /** Restores what save() stored; throws if it does not fit. */
    virtual void
    load(const Checkpoint &checkpoint) = 0;
  };
} // namespace Capsule

#endif
