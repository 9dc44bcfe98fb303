#include <capsule/fluid/material_model.h>

namespace Capsule
{
  MaterialModel::MaterialModel(const double outer_viscosity,
                               const double outer_density,
                               const double viscosity_ratio,
                               const double density_ratio)
    : outer_viscosity(outer_viscosity)
    , outer_density(outer_density)
    , viscosity_ratio(viscosity_ratio)
    , density_ratio(density_ratio)
  {}



  double
  MaterialModel::viscosity(const double indicator) const
  {
    return outer_viscosity * (1. + (viscosity_ratio - 1.) * indicator);
  }



  double
  MaterialModel::density(const double indicator) const
  {
    return outer_density * (1. + (density_ratio - 1.) * indicator);
  }
} // namespace Capsule
