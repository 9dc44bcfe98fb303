#include <capsule/membrane/drop_law.h>

namespace Capsule
{
  DropLaw::DropLaw(const double surface_tension)
    : surface_tension(surface_tension)
  {}



  double
  DropLaw::energy_density(const double l1, const double l2) const
  {
    return surface_tension * l1 * l2;
  }



  std::array<double, 2>
  DropLaw::energy_derivatives(const double l1, const double l2) const
  {
    return {{surface_tension * l2, surface_tension * l1}};
  }



  double
  DropLaw::modulus() const
  {
    return surface_tension;
  }



  double
  DropLaw::area_modulus() const
  {
    return 0.;
  }



  std::string
  DropLaw::name() const
  {
    return "drop";
  }
} // namespace Capsule
