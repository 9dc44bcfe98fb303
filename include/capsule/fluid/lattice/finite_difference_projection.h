#ifndef capsule_fluid_lattice_finite_difference_projection_h
#define capsule_fluid_lattice_finite_difference_projection_h

#include <capsule/fluid/fft_pressure.h>
#include <capsule/fluid/finite_difference_pressure.h>
#include <capsule/fluid/lattice_transfer.h>
#include <capsule/fluid/pressure_projection.h>

namespace Capsule
{
  /**
   * Finite-difference projection on the uniform lattice: dual-cell
   * divergence (central differences inside, one-sided half cells on the
   * walls), the 7-point dual-cell Laplacian, and central differences for
   * the gradient. The Laplacian is solved either by CG with AMG on the
   * distributed DoFs (FiniteDifferencePressure) or directly by FFT on the
   * lattice (FftPressure; z periodic): the same discrete operator.
   */
  class FiniteDifferenceProjection : public PressureProjection
  {
  public:
    /** With @p use_fft the FFT direct solve, else CG + AMG to
     * @p relative_tolerance. */
    FiniteDifferenceProjection(const CartesianGrid &grid,
                               const LatticeLayout &layout,
                               double               relative_tolerance,
                               bool                 use_fft);

    SolveReport
    project(double                              dt,
            double                              density,
            const std::vector<unsigned char>   &on_wall,
            std::array<std::vector<double>, 3> &u,
            std::vector<double>                &pressure) override;

    void
    subtract_gradient(const std::vector<double>          &pressure,
                      double                              factor,
                      const double                       *weight,
                      const std::vector<unsigned char>   &on_wall,
                      std::array<std::vector<double>, 3> &u) override;

    double
    max_divergence(const std::array<std::vector<double>, 3> &u,
                   const std::vector<unsigned char>         &on_wall) override;

    /** The dual-cell divergence of @p u at every lattice point. */
    void
    divergence(const std::array<std::vector<double>, 3> &u,
               std::vector<double>                      &div) const;

  private:
    const LatticeLayout                      &layout;
    std::unique_ptr<FiniteDifferencePressure> cg_solver;
    std::unique_ptr<FftPressure>              fft_solver;
    LatticeTransfer                           transfer;
    const double                              tolerance;
    std::vector<double>                       point_values;
    dealii::TrilinosWrappers::MPI::Vector     rhs, phi;
  };
} // namespace Capsule

#endif
