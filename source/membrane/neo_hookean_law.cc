#include <capsule/membrane/neo_hookean_law.h>

namespace Capsule
{
  NeoHookeanLaw::NeoHookeanLaw(const double shear_modulus)
    : shear_modulus(shear_modulus)
  {}



  double
  NeoHookeanLaw::energy_density(const double l1, const double l2) const
  {
    return shear_modulus / 2. *
           (l1 * l1 + l2 * l2 + 1. / (l1 * l1 * l2 * l2) - 3.);
  }



  std::array<double, 2>
  NeoHookeanLaw::energy_derivatives(const double l1, const double l2) const
  {
    const double inv_j2 = 1. / (l1 * l1 * l2 * l2);
    return {
      {shear_modulus * (l1 - inv_j2 / l1), shear_modulus * (l2 - inv_j2 / l2)}};
  }



  double
  NeoHookeanLaw::modulus() const
  {
    return shear_modulus;
  }



  double
  NeoHookeanLaw::area_modulus() const
  {
    return 3. * shear_modulus;
  }



  std::string
  NeoHookeanLaw::name() const
  {
    return "neo-hookean";
  }
} // namespace Capsule
