#ifndef capsule_membrane_skalak_law_h
#define capsule_membrane_skalak_law_h

#include <capsule/membrane/constitutive_law.h>

namespace Capsule
{
  /**
   * Skalak membrane (paper eq. 6), for red-cell-like membranes:
   * W = G_s/4 [(I_1^2 + 2 I_1 - 2 I_2) + C I_2^2] with I_1 = lambda_1^2 +
   * lambda_2^2 - 2 and I_2 = lambda_1^2 lambda_2^2 - 1. Its tensions are
   * tau_1 = G_s/(lambda_1 lambda_2) [lambda_1^2 (lambda_1^2 - 1) + C J^2
   * (J^2 - 1)], J = lambda_1 lambda_2; the printed eq. 7 has (J^2)^2 where
   * J^2 belongs. Strain-hardening; small-strain area modulus (1 + 2C) G_s.
   */
  class SkalakLaw : public ConstitutiveLaw
  {
  public:
    /** @p shear_modulus is G_s, @p c the area-dilatation parameter C. */
    SkalakLaw(double shear_modulus, double c);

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
    const double c;
  };
} // namespace Capsule

#endif
