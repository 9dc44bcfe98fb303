#ifndef capsule_membrane_capsule_placement_h
#define capsule_membrane_capsule_placement_h

#include <array>
#include <optional>
#include <string>

namespace Capsule
{
  /** Where one capsule of a suspension starts: its centre, radius and
   * rotation (degrees about x, then y, then z), as the entries of
   * subsection Membrane place a single one; and, where a capsule list
   * gives them, its own law and capillary number. */
  struct CapsulePlacement
  {
    CapsulePlacement() = default;

    CapsulePlacement(const std::array<double, 3> &center,
                     const double                 radius,
                     const std::array<double, 3> &rotation = {{0., 0., 0.}})
      : center(center)
      , radius(radius)
      , rotation(rotation)
    {}

    std::array<double, 3> center   = {{0., 0., 0.}};
    double                radius   = 1.;
    std::array<double, 3> rotation = {{0., 0., 0.}};
    /** The 'Constitutive law' name; none: subsection Membrane's. */
    std::optional<std::string> law;
    /** none: subsection Membrane's 'Capillary number'. */
    std::optional<double> capillary_number;
  };
} // namespace Capsule

#endif
