#ifndef capsule_fluid_finite_difference_projection_h
#define capsule_fluid_finite_difference_projection_h

#include <capsule/fluid/finite_difference_pressure.h>
#include <capsule/fluid/lattice_transfer.h>
#include <capsule/fluid/pressure_projection.h>

namespace Capsule
{
  /**
   * Finite-difference projection on the uniform lattice: dual-cell
   * divergence (central differences inside, one-sided half cells on the
   * walls), the 7-point Laplacian of FiniteDifferencePressure, and central
   * differences for the gradient.
   */
  class FiniteDifferenceProjection : public PressureProjection
  {
  public:
    FiniteDifferenceProjection(const CartesianGrid &grid,
                               const LatticeLayout &layout,
                               double               relative_tolerance);

    unsigned int
    project(double                              dt,
            double                              density,
            const std::vector<unsigned char>   &on_wall,
            std::array<std::vector<double>, 3> &u,
            std::vector<double>                &pressure) override;

    double
    max_divergence(const std::array<std::vector<double>, 3> &u,
                   const std::vector<unsigned char>         &on_wall) override;

    /** The dual-cell divergence of @p u at every lattice point. */
    void
    divergence(const std::array<std::vector<double>, 3> &u,
               std::vector<double>                      &div) const;

  private:
    const LatticeLayout                  &layout;
    FiniteDifferencePressure              laplacian;
    LatticeTransfer                       transfer;
    const double                          tolerance;
    std::vector<double>                   point_values;
    dealii::TrilinosWrappers::MPI::Vector rhs, phi;
  };
} // namespace Capsule

#endif
