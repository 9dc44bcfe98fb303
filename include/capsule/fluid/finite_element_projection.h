#ifndef capsule_fluid_finite_element_projection_h
#define capsule_fluid_finite_element_projection_h

#include <capsule/fluid/lattice_transfer.h>
#include <capsule/fluid/pressure_projection.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

namespace Capsule
{
  /**
   * Finite-element projection with Q1 for velocity and pressure: the
   * stiffness matrix K_ij = (grad phi_i, grad phi_j), the weak divergence
   * B_d,ij = (phi_i, d phi_j / dx_d), and the lumped mass M_i = (phi_i, 1).
   * The pressure solves K phi = -(rho/dt) sum_d B_d u*_d, and the gradient
   * is the lumped-mass projection M^-1 B_d phi. All of them are assembled
   * once through the grid's AffineConstraints (periodicity, hanging nodes),
   * so this form works on adaptively refined meshes; one DoF is pinned as a
   * constraint to make K definite. CG with ML AMG built once, warm started.
   */
  class FiniteElementProjection : public PressureProjection
  {
  public:
    FiniteElementProjection(const CartesianGrid &grid,
                            const LatticeLayout &layout,
                            double               relative_tolerance);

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
    /** rhs = sum_d B_d u_d for lattice fields @p u, into #weak. */
    void
    weak_divergence(const std::array<std::vector<double>, 3> &u);

    /** u -= factor * weight * M^-1 B_d p for the DoF vector @p p. */
    void
    subtract_dof_gradient(const dealii::TrilinosWrappers::MPI::Vector &p,
                          double                                       factor,
                          const double                                *weight,
                          const std::vector<unsigned char>            &on_wall,
                          std::array<std::vector<double>, 3>          &u);

    const CartesianGrid                                  &grid;
    const LatticeLayout                                  &layout;
    LatticeTransfer                                       transfer;
    const double                                          tolerance;
    dealii::AffineConstraints<double>                     pinned_constraints;
    dealii::TrilinosWrappers::SparseMatrix                stiffness;
    std::array<dealii::TrilinosWrappers::SparseMatrix, 3> weak_derivative;
    dealii::TrilinosWrappers::PreconditionAMG             amg;
    dealii::TrilinosWrappers::MPI::Vector lumped_mass, inverse_mass;
    dealii::TrilinosWrappers::MPI::Vector component, weak, phi, old_pressure;
    std::vector<double>                   point_values;
  };
} // namespace Capsule

#endif
