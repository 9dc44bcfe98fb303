#ifndef capsule_simulation_capsule_layout_h
#define capsule_simulation_capsule_layout_h

#include <capsule/membrane/capsule_placement.h>
#include <capsule/membrane/contact_force.h>
#include <capsule/membrane/membrane_parameters.h>
#include <capsule/membrane/shell_mesh.h>

#include <array>
#include <string>
#include <vector>

namespace Capsule
{
  struct RunParameters;

  /**
   * Where the capsules of a run start: the single capsule of subsection
   * Membrane, the rows of a 'Capsule list', or a seeded random sequential
   * addition. Every layout is checked on the built membranes by check(),
   * each capsule taken as the sphere about its node mean through its
   * farthest node, so a red cell's disc is kept whole.
   */
  class CapsuleLayout
  {
  public:
    /** The placements @p parameters ask for; @p bounding_radius is the
     * radius of the sphere holding one capsule of subsection Membrane's
     * mesh at radius 'Radius' (the random placement's). Throws InputError
     * for a list that cannot be read or a placement that does not fit. */
    static std::vector<CapsulePlacement>
    placements(const RunParameters     &parameters,
               double                   bounding_radius,
               const ContactForce::Box &box,
               double                   gap);

    /** The rows of the CSV file @p filename: x,y,z,radius[,rx,ry,rz], or
     * the columns its header names, which may add each capsule's law and
     * capillary number (doc/suspension.md). */
    static std::vector<CapsulePlacement>
    read_csv(const std::string &filename);

    /**
     * @p n capsules of bounding radius @p bounding_radius (their placement
     * radius @p radius) at uniformly random centres, each tried until it
     * keeps @p gap to every earlier one and to their periodic images and
     * the range @p gap beyond the clearance of the walls; the same @p seed
     * gives the same centres on every machine.
     */
    static std::vector<CapsulePlacement>
    random(unsigned int             n,
           double                   radius,
           double                   bounding_radius,
           const ContactForce::Box &box,
           double                   gap,
           unsigned int             seed);

    /** Subsection Membrane's @p membrane with the law and capillary number
     * of each of @p placements where it gives its own: one per capsule.
     * Throws InputError if a capsule's own law or capillary number comes
     * with bending, whose modulus is one for all capsules. */
    static std::vector<MembraneParameters>
    membranes(const MembraneParameters            &membrane,
              const std::vector<CapsulePlacement> &placements,
              const std::string                   &source);

    /** Throws InputError naming the capsules (by @p source and row) if two
     * components of @p mesh come closer than @p gap or overlap (periodic
     * images included), one comes closer to a wall than its clearance and
     * @p gap, or one would touch its own periodic image. */
    static void
    check(const ShellMesh         &mesh,
          const ContactForce::Box &box,
          double                   gap,
          const std::string       &source);
  };
} // namespace Capsule

#endif
