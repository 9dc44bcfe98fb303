#include <capsule/membrane/skalak_law.h>

namespace Capsule
{
  SkalakLaw::SkalakLaw(const double shear_modulus, const double c)
    : shear_modulus(shear_modulus)
    , c(c)
  {}



  double
  SkalakLaw::energy_density(const double l1, const double l2) const
  {
    const double a = l1 * l1, b = l2 * l2, i2 = a * b - 1.;
    return shear_modulus / 4. *
           (a * a + b * b - 2. * a - 2. * b + 2. + c * i2 * i2);
  }



  std::array<double, 2>
  SkalakLaw::energy_derivatives(const double l1, const double l2) const
  {
    const double a = l1 * l1, b = l2 * l2, i2 = a * b - 1.;
    return {{shear_modulus * (l1 * (a - 1.) + c * i2 * l1 * b),
             shear_modulus * (l2 * (b - 1.) + c * i2 * l2 * a)}};
  }



  double
  SkalakLaw::modulus() const
  {
    return shear_modulus;
  }



  double
  SkalakLaw::area_modulus() const
  {
    return (1. + 2. * c) * shear_modulus;
  }



  std::string
  SkalakLaw::name() const
  {
    return "skalak";
  }
} // namespace Capsule
