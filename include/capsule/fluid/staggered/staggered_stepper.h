#ifndef capsule_fluid_staggered_staggered_stepper_h
#define capsule_fluid_staggered_staggered_stepper_h

#include <capsule/base/checkpoint.h>
#include <capsule/fluid/cartesian_grid.h>
#include <capsule/fluid/staggered/cell_centred_poisson.h>
#include <capsule/fluid/fluid_parameters.h>
#include <capsule/fluid/lattice/lattice_fluid_solver.h>
#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/lattice_slabs.h>
#include <capsule/fluid/tridiagonal_factors.h>

#include <deal.II/base/timer.h>

#include <array>
#include <memory>
#include <vector>

namespace Capsule
{
  class StaggeredStokesSolver;

  /**
   * The paper's discretization (section 3, eqs. 15-20) on the staggered
   * (marker-and-cell) grid of the uniform box: u_c on the faces normal to
   * e_c, p at the cell centres.
   * 1. predictor: u**** = u^n + dt [f - rho div(u u_c) + mixed viscous
   *    derivatives + double derivatives - grad p^n] / rho at every interior
   *    face, conservative central convection (Harlow-Welch), all explicit;
   * 2. ADI in delta form, (1 - dt D_z/rho)(1 - dt D_y/rho)(1 - dt D_x/rho)
   *    (u* - u^n) = u**** - u^n along the grid lines of each component
   *    (cyclic where periodic), so a steady state has no splitting error;
   * 3.-4. -Lap phi = -(rho_c/dt) div u* on the cells with the 7-point
   *    Laplacian, Neumann at walls, solved directly (CellCentredPoisson);
   *    u = u* - (dt/rho_c) grad phi; p += phi.
   * The discrete divergence (the cell's net face flux) of the corrected
   * velocity is zero to round-off: an exact projection, so the capsule's
   * volume does not leak through it.
   *
   * Storage per component c and direction d: d = c: n faces (periodic) or
   * n + 1 with the two wall faces, Dirichlet; d != c: n cell-centred points
   * (periodic) or n + 2 with one ghost layer beyond each wall, set to
   * 2 U_wall - u_interior after each step (eq. 20), so every stencil is
   * the same. mu enters at the cell centres (normal stresses) and on the
   * cell edges (shear stresses), rho at the faces, each the mean of the
   * vertex values of set_material(). As on the collocated grid the
   * pressure operator uses the reference density rho_c.
   *
   * With 'Flow regime = Stokes' a step is instead the steady Stokes
   * solution for the current force (StaggeredStokesSolver, uniform
   * viscosity), the same discrete operators without the time derivative
   * and the convection: the projection method's steady state as Re -> 0.
   *
   * Every rank holds the whole grid. The predictor and the sweeps are split
   * into slabs of whole grid lines per rank (LatticeSlabs) and shared after
   * each; the FFT pressure solve runs whole on every rank. A line's
   * arithmetic does not depend on the rank, so 2 ranks give the serial
   * result bit for bit.
   */
  class StaggeredStepper : public LatticeFluidSolver
  {
  public:
    /** Throws InputError if the time step exceeds the convective limit of
     * the imposed flow. */
    /** @p timer: see FluidSolver's constructor. */
    StaggeredStepper(MPI_Comm               communicator,
                     const FluidParameters &parameters,
                     dealii::TimerOutput   *timer = nullptr);

    ~StaggeredStepper() override;

    const CartesianGrid &
    grid() const override;

    /** The grid vertices (material and output). */
    const LatticeLayout &
    layout() const override;

    const LatticeLayout *
    cell_layout() const override;

    const LatticeLayout &
    velocity_layout(unsigned int c) const override;

    std::array<double, 3>
    velocity_origin(unsigned int c) const override;

    const LatticeSlabs &
    velocity_slabs(unsigned int c) const override;

    std::array<std::vector<double>, 3> &
    reset_force() override;

    void
    set_material(const MaterialModel       &material,
                 const std::vector<double> &indicator) override;

    StepReport
    step() override;

    const std::array<std::vector<double>, 3> &
    velocity_field() const override;

    /** Velocity and pressure averaged to the vertices (the imposed values
     * on the walls), and the cell pressure and divergence. */
    OutputFields
    output_fields() const override;

    double
    time() const override;

    double
    convective_time_step_limit() const override;

    /** Max over the cells of |net face flux| / volume. */
    double
    max_divergence() override;

    void
    save(Checkpoint &checkpoint) const override;

    void
    load(const Checkpoint &checkpoint) override;

    /** Position of point @p s of velocity_layout(@p c). */
    std::array<double, 3>
    position(unsigned int c, const std::array<unsigned int, 3> &s) const;

  protected:
    std::array<std::vector<double>, 3> &
    velocity_storage() override;

    std::vector<double> &
    pressure_storage() override;

    /** fill_ghosts(). */
    void
    velocity_changed() override;

  private:
    /** Velocity components on their faces and the pressure on the cells. */
    std::array<std::vector<double>, 3> velocity;
    std::vector<double>                pressure;

    /** Sets the ghost values from the interior ones and the walls. */
    void
    fill_ghosts();

    /**
     * Index tables from one lattice into another: entry s of axis d is the
     * target coordinate s + shift_d (wrapped where periodic, clamped
     * elsewhere) times the target's stride, so the target index of source
     * point (i, j, k) is three lookups, with no modulo in the loops.
     */
    struct AxisMap
    {
      AxisMap() = default;
      AxisMap(const LatticeLayout      &source,
              const LatticeLayout      &target,
              const std::array<int, 3> &shift);

      long
      operator()(const unsigned int i,
                 const unsigned int j,
                 const unsigned int k) const
      {
        return axis[0][i] + axis[1][j] + axis[2][k];
      }

      std::array<std::vector<long>, 3> axis;
    };

    /** A ghost point, its interior mirror and the wall value between. */
    struct Ghost
    {
      std::size_t ghost, interior;
      double      wall_value;
    };

    void
    predictor(double dt);

    /**
     * Per interior face of this rank's k-slab of each component into
     * @p out (0 elsewhere): with @p inertia the predictor's increment
     * dt [f - rho div(u u_c) + div(mu (grad u + grad u^T))_c - G_c p] / rho
     * (G p only in the incremental form), without it the Stokes operator's
     * div(mu (grad u + grad u^T))_c - G_c p, both with the ghosts of @p u
     * as they are.
     */
    template <bool inertia>
    void
    face_terms(const std::array<std::vector<double>, 3> &u,
               const std::vector<double>                &pressure,
               std::array<std::vector<double>, 3>       &out,
               double                                    dt) const;

    /** face_terms<false>() on every face, shared between the ranks. */
    void
    stress_divergence(const std::array<std::vector<double>, 3> &u,
                      const std::vector<double>                &p,
                      std::array<std::vector<double>, 3>       &out);

    /** step() of 'Flow regime = Stokes': the direct solve for a uniform
     * viscosity, krylov_stokes() otherwise. */
    StepReport
    stokes_step();

    /** The variable-viscosity Stokes solution into #increment and #phi:
     * GMRES (right-preconditioned by the direct solve at the geometric mean
     * viscosity) for the correction of the start 2 x_n - x_(n-1) (x_n on the
     * first step and after a checkpoint without x_(n-1)), to
     * 'Stokes tolerance' times the force's norm. Returns the
     * iterations and the final residual in @p residual. */
    unsigned int
    krylov_stokes(double &residual);

    void
    sweep(unsigned int c, unsigned int d, double dt);

    /** Net face flux of @p u out of every cell, per volume, into @p out. */
    void
    compute_divergence(const std::array<std::vector<double>, 3> &u,
                       std::vector<double>                      &out) const;

    /** rho on the faces and mu on the cells and edges from the vertex
     * fields; the line factors if they are uniform. */
    void
    update_material();

    /** #line_factors[c][d] for uniform rho and mu. */
    void
    factorize(unsigned int c, unsigned int d);

    /** Index in velocity_layout(@p c) of storage coordinates @p s, wrapped
     * in periodic directions. */
    std::size_t
    wrapped(unsigned int c, std::array<int, 3> s) const;

    /** Index of cell @p cell (wrapped where periodic). */
    std::size_t
    cell_index(std::array<int, 3> cell) const;

    /** Mean of the vertex field @p v over the vertices from @p first,
     * @p count[d] (1 or 2) per direction, wrapped where periodic and
     * clamped to the box elsewhere. */
    double
    vertex_mean(const std::vector<double> &v,
                const std::array<int, 3>  &first,
                const std::array<int, 3>  &count) const;

    const MPI_Comm               communicator;
    const FluidParameters        parameters;
    const double                 reference_density;
    CartesianGrid                cartesian_grid;
    LatticeLayout                vertices;
    LatticeLayout                cells;
    std::array<LatticeLayout, 3> faces;
    /** offset[c][d]: 1 if component c has a ghost layer in direction d. */
    std::array<std::array<int, 3>, 3>    offset;
    std::array<std::array<double, 3>, 3> origin;
    std::array<std::vector<Ghost>, 3>    ghosts;
    /** Per component: the rank's k-slab (predictor, x and y sweeps) and
     * j-slab (z sweep), shared after each. */
    std::vector<LatticeSlabs> slabs;
    /** cross[c][d][m], d != c: from the faces of c to those of d on the
     * edges around a face of c; m = 0: edge above along d, cell after
     * along c; 1: above, before; 2: below, after; 3: below, before. */
    std::array<std::array<std::array<AxisMap, 4>, 3>, 3> cross;
    /** From the faces of c to the cells after (0) and before (1) along c,
     * and from the cells to their faces of c below (0) and above (1). */
    std::array<std::array<AxisMap, 2>, 3> face_to_cell, cell_to_face;
    /** 1 at the points a step updates (not a wall face, not a ghost). */
    std::array<std::vector<unsigned char>, 3> interior;

    /** The projection's pressure solve (Navier-Stokes) or the Stokes
     * solve: one of the two. */
    std::unique_ptr<CellCentredPoisson>    poisson;
    std::unique_ptr<StaggeredStokesSolver> stokes;
    struct KrylovWork;
    std::unique_ptr<KrylovWork> krylov;
    double                      current_time = 0;

    std::array<std::vector<double>, 3> force;
    /** Vertex material fields, and the derived ones: rho per face, and
     * mu_flux[c][d] at the point where the flux of u_c in direction d
     * leaves point p upwards (the cell above for d = c, the edge for
     * d != c). */
    /** rho and mu constant in space: the sweeps use #line_factors. */
    bool                                              uniform_material  = true;
    bool                                              uniform_viscosity = true;
    std::array<std::array<TridiagonalFactors, 3>, 3>  line_factors;
    std::vector<double>                               vertex_density;
    std::vector<double>                               vertex_viscosity;
    std::array<std::vector<double>, 3>                face_density;
    std::array<std::array<std::vector<double>, 3>, 3> mu_flux;
    /** Per direction d, the offset in the vertex arrays of vertex
     * coordinate i - 2 (wrapped where periodic, clamped elsewhere): the
     * material averages without modulo arithmetic. */
    std::array<std::vector<std::size_t>, 3> vertex_axis;

    std::array<std::vector<double>, 3> increment;
    std::vector<double>                divergence, phi;
    /** The tridiagonal systems of a block of interleaved lines and their
     * right-hand sides (sweeps with variable rho or mu). */
    TridiagonalFactors  line_system;
    std::vector<double> line_rhs;

    /** Output on the vertices, filled by output_fields(). */
    mutable std::array<std::vector<double>, 3> vertex_velocity;
    mutable std::vector<double>                vertex_pressure;
    mutable std::vector<double>                cell_divergence;
  };
} // namespace Capsule

#endif
