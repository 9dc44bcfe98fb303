#ifndef capsule_membrane_drop_law_h
#define capsule_membrane_drop_law_h

#include <capsule/membrane/constitutive_law.h>

namespace Capsule
{
  /**
   * A drop: isotropic surface tension sigma, W = sigma lambda_1 lambda_2
   * (surface energy per reference area), so tau_1 = tau_2 = sigma whatever
   * the deformation. Unlike a capsule it has no stress-free shape: the
   * reference sphere already carries the Laplace pressure 2 sigma / R.
   */
  class DropLaw : public ConstitutiveLaw
  {
  public:
    /** @p surface_tension is sigma. */
    explicit DropLaw(double surface_tension);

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
    const double surface_tension;
  };
} // namespace Capsule

#endif
