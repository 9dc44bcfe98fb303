#ifndef capsule_fluid_lattice_implicit_viscous_step_h
#define capsule_fluid_lattice_implicit_viscous_step_h

#include <capsule/fluid/cartesian_grid.h>
#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/lattice_transfer.h>
#include <capsule/fluid/lattice/viscous_solve.h>

#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <vector>

namespace Capsule
{
  /**
   * The alternative to AdiViscousStep: the same implicit operator, unsplit,
   *   (rho/dt - sum_d D_dd) u_new = (rho/dt) u_old,
   * D_dd u = d/dx_d (mu (1 + delta_cd) du/dx_d), as one assembled Trilinos
   * matrix per component on the grid's DoFs (7-point, dual-cell scaled so
   * it is symmetric; wall points are eliminated into the right-hand side,
   * periodic copies are identity rows), solved by CG with a Jacobi
   * preconditioner (the operator is mass dominated). It needs no whole grid
   * lines, and it is the reference the ADI splitting is compared with.
   *
   * The matrix values depend on rho, mu and dt: assemble() sets them on the
   * fixed sparsity pattern and must be called again when those change (a
   * moving capsule with a viscosity ratio), not every step otherwise.
   */
  class ImplicitViscousStep : public ViscousSolve
  {
  public:
    ImplicitViscousStep(const CartesianGrid &grid, const LatticeLayout &layout);

    /** assemble() (`Viscous solver = implicit`). */
    void
    set_material(double dt, const double *rho, const double *mu) override;

    /** apply() for each component. */
    void
    apply(std::array<std::vector<double>, 3>       &u_star,
          const std::array<std::vector<double>, 3> &old) override;

    /** Sets the matrix values for lattice fields @p rho and @p mu. */
    void
    assemble(double dt, const double *rho, const double *mu);

    /**
     * Solves for component @p component of @p u (lattice array; in: the
     * predicted velocity with wall values, out: the result) to relative
     * tolerance @p tolerance; returns the CG iteration count.
     */
    unsigned int
    apply(unsigned int component, double *u, double tolerance = 1e-10);

  private:
    /** The DoF @p step points from @p point along @p d. */
    dealii::types::global_dof_index
    neighbour_dof(const std::array<unsigned int, 3> &point,
                  unsigned int                       d,
                  int                                step) const;

    const CartesianGrid                                        &grid;
    const LatticeLayout                                        &layout;
    LatticeTransfer                                             transfer;
    std::array<dealii::TrilinosWrappers::SparseMatrix, 3>       matrix;
    std::array<dealii::TrilinosWrappers::PreconditionJacobi, 3> jacobi;
    /** Per owned DoF: its lattice point, or -1 for identity rows. */
    std::vector<long> row_point;
    /** (i, j, k) of each owned DoF, periodic copies wrapped to point 0. */
    std::vector<std::array<unsigned int, 3>> row_ijk;
    /** 1 on the wall (Dirichlet) lattice points. */
    std::vector<unsigned char>            wall;
    dealii::TrilinosWrappers::MPI::Vector rhs, solution;
    std::vector<double>                   point_values;
    double                                mass_factor = 0;
    const double                         *density     = nullptr;
    const double                         *viscosity   = nullptr;
  };
} // namespace Capsule

#endif
