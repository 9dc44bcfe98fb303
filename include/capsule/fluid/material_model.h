#ifndef capsule_fluid_material_model_h
#define capsule_fluid_material_model_h

namespace Capsule
{
  /**
   * Viscosity and density as functions of the indicator I (0 outside the
   * capsule, 1 inside), linear between the suspending fluid's values:
   * mu = mu_c (1 + (lambda - 1) I), rho = rho_c (1 + (rho_d / rho_c - 1)
   * I) (paper eq. 12). Kept apart from the fluid so that each
   * discretization evaluates it where its equations need mu and rho
   * (vertices, cell centres, faces).
   */
  class MaterialModel
  {
  public:
    MaterialModel(double outer_viscosity,
                  double outer_density,
                  double viscosity_ratio,
                  double density_ratio);

    double
    viscosity(double indicator) const;

    double
    density(double indicator) const;

  private:
    const double outer_viscosity, outer_density, viscosity_ratio, density_ratio;
  };
} // namespace Capsule

#endif
