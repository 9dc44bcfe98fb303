#ifndef capsule_fluid_lattice_finite_element_projection_h
#define capsule_fluid_lattice_finite_element_projection_h

#include <capsule/fluid/fft_pressure.h>
#include <capsule/fluid/finite_element_pressure.h>
#include <capsule/fluid/lattice_transfer.h>
#include <capsule/fluid/pressure_projection.h>
#include <capsule/fluid/uniform_q1_operators.h>

namespace Capsule
{
  /**
   * The finite-element projection on the lattice: the pressure solves
   * K phi = -(rho/dt) sum_d B_d u*_d, the gradient is M^-1 B_d phi. K is
   * FiniteElementPressure's assembled Trilinos matrix, solved by CG with
   * AMG or with FftPressure's exact inverse of K as preconditioner; B_d
   * and M act on the lattice fields directly as tensor products
   * (UniformQ1Operators, the same numbers as the assembled B_d, which
   * FiniteElementPressure keeps for meshes with hanging nodes).
   */
  class FiniteElementProjection : public PressureProjection
  {
  public:
    /** @p fft_preconditioner: CG preconditioned by the FFT inverse of
     * the uniform-mesh operator (z periodic) instead of AMG. */
    FiniteElementProjection(const CartesianGrid &grid,
                            const LatticeLayout &layout,
                            double               relative_tolerance,
                            bool                 fft_preconditioner = false);

    SolveReport
    project(double                              dt,
            double                              density,
            const std::vector<unsigned char>   &on_wall,
            std::array<std::vector<double>, 3> &u,
            std::vector<double>                &pressure) override;

    /** The lumped-mass gradient M^-1 B_d p of the lattice field p. */
    void
    subtract_gradient(const std::vector<double>          &pressure,
                      double                              factor,
                      const double                       *weight,
                      const std::vector<unsigned char>   &on_wall,
                      std::array<std::vector<double>, 3> &u) override;

    /** The weak divergence per lumped mass, M^-1 sum_d B_d u_d. */
    double
    max_divergence(const std::array<std::vector<double>, 3> &u,
                   const std::vector<unsigned char>         &on_wall) override;

  private:
    LatticeTransfer                       transfer;
    const double                          tolerance;
    std::unique_ptr<FftPressure>          fft;
    std::vector<double>                   fft_buffer;
    FiniteElementPressure                 operators;
    UniformQ1Operators                    q1;
    dealii::TrilinosWrappers::MPI::Vector weak, phi;
    std::vector<double>                   point_values;
  };
} // namespace Capsule

#endif
