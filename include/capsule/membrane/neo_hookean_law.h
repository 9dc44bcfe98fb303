#ifndef capsule_membrane_neo_hookean_law_h
#define capsule_membrane_neo_hookean_law_h

#include <capsule/membrane/constitutive_law.h>

namespace Capsule
{
  /**
   * Neo-Hookean membrane (paper eq. 4), a thin sheet of incompressible
   * rubber: W = G_s/2 (lambda_1^2 + lambda_2^2 + 1/(lambda_1 lambda_2)^2 - 3).
   * The -3 makes W vanish in the reference state and changes no force.
   * Strain-softening; small-strain area modulus 3 G_s.
   */
  class NeoHookeanLaw : public ConstitutiveLaw
  {
  public:
    /** @p shear_modulus is G_s. */
    explicit NeoHookeanLaw(double shear_modulus);

    double
    energy_density(double lambda_1, double lambda_2) const override;

    std::array<double, 2>
    energy_derivatives(double lambda_1, double lambda_2) const override;

    double
    modulus() const override;

    double
    area_modulus() const override;

    std::string
    name() const override;

  private:
    const double shear_modulus;
  };
} // namespace Capsule

#endif
