// The two preconditioners issue 11 names for the pressure CG on the
// adaptive mesh, measured on the same system: Trilinos ML AMG (what
// FiniteElementPressure builds) and deal.II's geometric multigrid over the
// refinement levels, matrix-based as in step-50 (Trilinos level matrices
// with the refinement-edge and periodicity level constraints, Chebyshev
// smoothing of DEGREE, on the coarse level CG + AMG to 1e-10 or one AMG
// V-cycle (COARSE = cg or vcycle), local smoothing). The mesh is
// the study's: box 10 x 10 x 5, walls in y, periodic in x and z, coarse
// N x N x N/2 cells, the band (margin 2) of a sphere of radius 1 with 2562
// nodes refined to LEVEL. The right-hand side is the weak divergence of a
// radial field on the shell r ~ 1, as a capsule's force makes it. Prints
// per preconditioner: set-up time, CG iterations and time of a solve from
// zero to 1e-8, and how far its solution is from the other's.
//
//   pressure_multigrid N LEVEL [SOLVES [DEGREE [COARSE]]]
#include <capsule/fluid/adaptive/adaptive_grid.h>
#include <capsule/fluid/finite_element_pressure.h>
#include <capsule/membrane/shell_mesh.h>
#include <capsule/membrane/shell_mesh_factory.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_cartesian.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/precondition.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/multigrid/mg_coarse.h>
#include <deal.II/multigrid/mg_constrained_dofs.h>
#include <deal.II/multigrid/mg_matrix.h>
#include <deal.II/multigrid/mg_smoother.h>
#include <deal.II/multigrid/mg_tools.h>
#include <deal.II/multigrid/mg_transfer.h>
#include <deal.II/multigrid/multigrid.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <unordered_map>

namespace
{
  using namespace dealii;
  using Vector = TrilinosWrappers::MPI::Vector;
  using Matrix = TrilinosWrappers::SparseMatrix;

  /** The smallest DoF of @p owned that @p c leaves free, over all ranks:
   * the pin of a singular Neumann-periodic operator, chosen as
   * FiniteElementPressure chooses it. */
  types::global_dof_index
  smallest_free_dof(const IndexSet                  &owned,
                    const AffineConstraints<double> &c,
                    const MPI_Comm                   comm)
  {
    types::global_dof_index first = numbers::invalid_dof_index;
    for (const auto dof : owned)
      if (!c.is_constrained(dof))
        {
          first = dof;
          break;
        }
    return Utilities::MPI::min(first, comm);
  }



  /**
   * Periodicity among level @p l's DoFs, oriented as the active DoFs'
   * (DoFTools::make_periodicity_constraints: a vertex on an upper face
   * follows its image on the lower one), every copy tied to the vertex
   * wrapped in all periodic directions at once. deal.II 9.4's
   * MGConstrainedDoFs ties the copies in the order it meets the cells:
   * on some faces the other way round from the active constraints, so a
   * residual on an active master lands on a constrained level DoF and is
   * lost (at one level, with the coarse solve exact, 59 CG iterations
   * instead of one, the error on the face z = -2.5).
   */
  AffineConstraints<double>
  level_periodicity(const DoFHandler<3>         &dofs,
                    const unsigned int           l,
                    const IndexSet              &relevant,
                    const Capsule::AdaptiveGrid &grid,
                    const std::array<bool, 3>   &periodic)
  {
    std::array<long, 3> n;
    for (unsigned int d = 0; d < 3; ++d)
      n[d] = std::lround(-2. * grid.lower_corner()[d] / grid.finest_spacing(d));
    const auto key = [&n](const std::array<long, 3> &i) {
      return i[0] + (n[0] + 1) * (i[1] + (n[1] + 1) * i[2]);
    };
    std::unordered_map<long, types::global_dof_index> by_position;
    std::vector<std::pair<std::array<long, 3>, types::global_dof_index>>
      vertices;
    for (const auto &cell : dofs.mg_cell_iterators_on_level(l))
      if (cell->level_subdomain_id() != numbers::artificial_subdomain_id)
        for (const unsigned int v : cell->vertex_indices())
          {
            std::array<long, 3> i;
            for (unsigned int d = 0; d < 3; ++d)
              i[d] = std::lround((cell->vertex(v)[d] - grid.lower_corner()[d]) /
                                 grid.finest_spacing(d));
            const auto dof      = cell->mg_vertex_dof_index(l, v, 0);
            by_position[key(i)] = dof;
            vertices.emplace_back(i, dof);
          }
    AffineConstraints<double> c(relevant);
    for (const auto &[i, dof] : vertices)
      {
        std::array<long, 3> image = i;
        for (unsigned int d = 0; d < 3; ++d)
          if (periodic[d] && i[d] == n[d])
            image[d] = 0;
        if (image == i || c.is_constrained(dof))
          continue;
        const auto master = by_position.find(key(image));
        if (master != by_position.end())
          {
            c.add_line(dof);
            c.add_entry(dof, master->second, 1.);
          }
      }
    c.close();
    return c;
  }



  /** The V-cycle over the mesh's levels for K = (grad phi_i, grad phi_j),
   * built once; apply() is FiniteElementPressure's preconditioner. */
  class GeometricMultigrid
  {
  public:
    GeometricMultigrid(const Capsule::AdaptiveGrid     &grid,
                       const std::array<bool, 3>       &periodic,
                       const AffineConstraints<double> &active_constraints,
                       const unsigned int               chebyshev_degree,
                       const bool                       coarse_cycles_only)
      : dofs(grid.dof_handler())
      , active_constraints(active_constraints)
      , coarse_cycles_only(coarse_cycles_only)
    {
      const MPI_Comm     comm     = dofs.get_triangulation().get_communicator();
      const unsigned int n_levels = dofs.get_triangulation().n_global_levels();
      mg_constrained.initialize(dofs); // refinement edges
      matrices.resize(0, n_levels - 1);
      interface.resize(0, n_levels - 1);
      std::vector<AffineConstraints<double>> level_constraints(n_levels);
      for (unsigned int l = 0; l < n_levels; ++l)
        {
          const IndexSet relevant =
            DoFTools::extract_locally_relevant_level_dofs(dofs, l);
          const IndexSet &owned = dofs.locally_owned_mg_dofs(l);
          auto           &c     = level_constraints[l];
          c.reinit(relevant);
          c.add_lines(mg_constrained.get_refinement_edge_indices(l));
          c.merge(level_periodicity(dofs, l, relevant, grid, periodic),
                  AffineConstraints<double>::left_object_wins,
                  true);
          // The level-0 operator is the whole box's Neumann-periodic
          // Laplacian: pinning one DoF makes the coarse solve definite.
          if (l == 0)
            {
              coarse_pin = smallest_free_dof(owned, c, comm);
              if (relevant.is_element(coarse_pin))
                c.add_line(coarse_pin);
            }
          c.close();
          DynamicSparsityPattern pattern(relevant);
          MGTools::make_sparsity_pattern(dofs, pattern, l, c, false);
          SparsityTools::distribute_sparsity_pattern(pattern,
                                                     owned,
                                                     comm,
                                                     relevant);
          matrices[l].reinit(owned, owned, pattern, comm);
          DynamicSparsityPattern edge_pattern(relevant);
          MGTools::make_interface_sparsity_pattern(dofs,
                                                   mg_constrained,
                                                   edge_pattern,
                                                   l);
          SparsityTools::distribute_sparsity_pattern(edge_pattern,
                                                     owned,
                                                     comm,
                                                     relevant);
          interface[l].reinit(owned, owned, edge_pattern, comm);
        }

      const MappingCartesian<3>            mapping;
      const QGauss<3>                      quadrature(2);
      FEValues<3>                          fe_values(mapping,
                            dofs.get_fe(),
                            quadrature,
                            update_gradients | update_JxW_values);
      const unsigned int                   n = dofs.get_fe().n_dofs_per_cell();
      FullMatrix<double>                   cell_k(n, n), cell_edge(n, n);
      std::vector<types::global_dof_index> indices(n);
      const AffineConstraints<double>      none;
      for (const auto &cell : dofs.cell_iterators())
        if (cell->level_subdomain_id() ==
            dofs.get_triangulation().locally_owned_subdomain())
          {
            fe_values.reinit(cell);
            cell_k = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  cell_k(i, j) += fe_values.shape_grad(i, q) *
                                  fe_values.shape_grad(j, q) * fe_values.JxW(q);
            cell->get_mg_dof_indices(indices);
            const unsigned int l = cell->level();
            level_constraints[l].distribute_local_to_global(cell_k,
                                                            indices,
                                                            matrices[l]);
            bool any = false;
            for (unsigned int i = 0; i < n; ++i)
              for (unsigned int j = 0; j < n; ++j)
                {
                  const bool edge =
                    mg_constrained.is_interface_matrix_entry(l,
                                                             indices[i],
                                                             indices[j]);
                  cell_edge(i, j) = edge ? cell_k(i, j) : 0.;
                  any             = any || edge;
                }
            if (any)
              none.distribute_local_to_global(cell_edge, indices, interface[l]);
          }
      for (unsigned int l = 0; l < n_levels; ++l)
        {
          matrices[l].compress(VectorOperation::add);
          interface[l].compress(VectorOperation::add);
        }

      transfer = std::make_unique<MGTransferPrebuilt<Vector>>(mg_constrained);
      transfer->build(dofs);

      TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
      amg_data.elliptic              = true;
      amg_data.higher_order_elements = false;
      amg_data.smoother_sweeps       = 1;
      amg_data.aggregation_threshold = 0.02;
      coarse_amg.initialize(matrices[0], amg_data);
      coarse = std::make_unique<PinnedCoarseSolve>(*this);

      MGLevelObject<Smoother::AdditionalData> smoother_data(0, n_levels - 1);
      for (unsigned int l = 0; l < n_levels; ++l)
        {
          auto jacobi =
            std::make_shared<TrilinosWrappers::PreconditionJacobi>();
          jacobi->initialize(matrices[l]);
          smoother_data[l].preconditioner      = jacobi;
          smoother_data[l].smoothing_range     = 15.;
          smoother_data[l].degree              = chebyshev_degree;
          smoother_data[l].eig_cg_n_iterations = 12;
        }
      smoother.initialize(matrices, smoother_data);

      level_matrix = std::make_unique<mg::Matrix<Vector>>(matrices);
      edge_matrix  = std::make_unique<mg::Matrix<Vector>>(interface);
      multigrid    = std::make_unique<Multigrid<Vector>>(
        *level_matrix, *coarse, *transfer, smoother, smoother);
      multigrid->set_edge_matrices(*edge_matrix, *edge_matrix);
      preconditioner =
        std::make_unique<PreconditionMG<3, Vector, MGTransferPrebuilt<Vector>>>(
          dofs, *multigrid, *transfer);
      free.reinit(dofs.locally_owned_dofs(), comm);
      for (const auto dof : dofs.locally_owned_dofs())
        free[dof] = active_constraints.is_constrained(dof) ? 0. : 1.;
      free.compress(VectorOperation::insert);
      work.reinit(free);
      pin =
        smallest_free_dof(dofs.locally_owned_dofs(), active_constraints, comm);
      unit_pin.reinit(free);
      if (unit_pin.in_local_range(pin))
        unit_pin[pin] = 1.;
      unit_pin.compress(VectorOperation::insert);
    }

    /**
     * dst = R^T V R src, the V-cycle V of the singular Neumann-periodic
     * operator made an approximate inverse of FiniteElementPressure's
     * pinned one: R src = src - (sum of src) e_pin is consistent
     * (mean-free), and R^T shifts the result by a constant so that it
     * vanishes at the pin. With an exact V this is the pinned inverse
     * (one CG iteration at a single level); without R the level-0 solve
     * of an inconsistent right-hand side would put a point source at its
     * own pin. Zero on constrained DoFs.
     */
    void
    apply(Vector &dst, const Vector &src) const
    {
      work = src;
      work.add(-(work * free), unit_pin);
      preconditioner->vmult(dst, work);
      active_constraints.set_zero(dst);
      double value = dst.in_local_range(pin) ? dst[pin] : 0.;
      value        = Utilities::MPI::sum(value, dst.get_mpi_communicator());
      dst.add(-value, free);
    }

    unsigned int
    coarse_iterations() const
    {
      return coarse_control.last_step();
    }

  private:
    using Smoother =
      PreconditionChebyshev<Matrix,
                            Vector,
                            TrilinosWrappers::PreconditionJacobi>;

    const DoFHandler<3>                        &dofs;
    const AffineConstraints<double>            &active_constraints;
    MGConstrainedDoFs                           mg_constrained;
    MGLevelObject<Matrix>                       matrices, interface;
    std::unique_ptr<MGTransferPrebuilt<Vector>> transfer;
    /** The level-0 solve, CG + AMG to 1e-10 on the pinned level-0
     * matrix, with the right-hand side's pin entry zeroed: for a
     * consistent right-hand side the solution is then the singular
     * system's up to a constant, its pin entry included. */
    class PinnedCoarseSolve : public MGCoarseGridBase<Vector>
    {
    public:
      PinnedCoarseSolve(const GeometricMultigrid &mg)
        : mg(mg)
      {}

      void
      operator()(const unsigned int,
                 Vector       &dst,
                 const Vector &src) const override
      {
        rhs = src;
        if (rhs.in_local_range(mg.coarse_pin))
          rhs[mg.coarse_pin] = 0.;
        rhs.compress(VectorOperation::insert);
        if (mg.coarse_cycles_only)
          mg.coarse_amg.vmult(dst, rhs);
        else
          {
            dst = 0.;
            SolverCG<Vector> cg(mg.coarse_control);
            cg.solve(mg.matrices[0], dst, rhs, mg.coarse_amg);
          }
      }

    private:
      const GeometricMultigrid &mg;
      mutable Vector            rhs;
    };

    /** Whether the level-0 solve is one AMG V-cycle instead of CG. */
    const bool                        coarse_cycles_only;
    types::global_dof_index           coarse_pin;
    TrilinosWrappers::PreconditionAMG coarse_amg;
    mutable ReductionControl          coarse_control{200, 1e-300, 1e-10};
    std::unique_ptr<MGCoarseGridBase<Vector>> coarse;
    mg::SmootherRelaxation<Smoother, Vector>  smoother;
    std::unique_ptr<mg::Matrix<Vector>>       level_matrix, edge_matrix;
    std::unique_ptr<Multigrid<Vector>>        multigrid;
    std::unique_ptr<PreconditionMG<3, Vector, MGTransferPrebuilt<Vector>>>
      preconditioner;
    /** 1 on the unconstrained DoFs; FiniteElementPressure's pinned DoF
     * (the smallest unconstrained one) and its unit vector; a work
     * vector. */
    Vector                  free;
    types::global_dof_index pin;
    Vector                  unit_pin;
    mutable Vector          work;
  };
} // namespace



int
main(int argc, char **argv)
{
  using Vector = TrilinosWrappers::MPI::Vector;
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 3 || argc > 6 ||
      (argc == 6 && std::string(argv[5]) != "cg" &&
       std::string(argv[5]) != "vcycle"))
    {
      std::cerr << "usage: pressure_multigrid N LEVEL [SOLVES "
                   "[DEGREE [cg|vcycle]]]\n";
      return 2;
    }
  const unsigned int n      = std::stoi(argv[1]);
  const unsigned int level  = std::stoi(argv[2]);
  const unsigned int solves = argc > 3 ? std::stoi(argv[3]) : 3;
  const unsigned int degree = argc > 4 ? std::stoi(argv[4]) : 3;
  const bool         vcycle = argc > 5 && std::string(argv[5]) == "vcycle";
  const MPI_Comm     comm   = MPI_COMM_WORLD;
  const bool         root   = Utilities::MPI::this_mpi_process(comm) == 0;

  Timer                     mesh_timer;
  const std::array<bool, 3> periodic = {{true, false, true}};
  Capsule::AdaptiveGrid     grid(comm,
                             {{10., 10., 5.}},
                             {{n, n, n / 2}},
                             periodic,
                             level,
                             2,
                             2,
                             /*multigrid_levels=*/true);
  grid.adapt(Capsule::ShellMeshFactory::icosphere(4, 1.).reference_positions());
  mesh_timer.stop();
  const auto &dofs = grid.dof_handler();

  // b = sum_d B_d u_d for u = g(r) x, g = exp(-((r - 1)/0.2)^2) / r.
  std::array<Vector, 3> u;
  for (auto &v : u)
    v.reinit(grid.locally_owned_dofs(), comm);
  for (const auto &cell : dofs.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const unsigned int v : cell->vertex_indices())
        {
          const auto dof = cell->vertex_dof_index(v, 0);
          if (!grid.locally_owned_dofs().is_element(dof))
            continue;
          const Point<3> &x = cell->vertex(v);
          const double    r = x.norm();
          const double    g =
            r > 0 ? std::exp(-std::pow((r - 1.) / 0.2, 2)) / r : 0.;
          for (unsigned int c = 0; c < 3; ++c)
            u[c][dof] = g * x[c];
        }
  for (auto &v : u)
    v.compress(VectorOperation::insert);

  Timer                          ml_timer;
  Capsule::FiniteElementPressure ml(dofs, grid.constraints(), comm);
  ml_timer.stop();

  Timer              mg_timer;
  GeometricMultigrid gmg(grid, periodic, grid.constraints(), degree, vcycle);
  mg_timer.stop();
  Timer                          assembly_timer;
  Capsule::FiniteElementPressure with_gmg(
    dofs, grid.constraints(), comm, [&gmg](Vector &dst, const Vector &src) {
      gmg.apply(dst, src);
    });
  assembly_timer.stop();

  Vector b(grid.locally_owned_dofs(), comm);
  ml.weak_divergence({{&u[0], &u[1], &u[2]}}, b);
  const auto run = [&](Capsule::FiniteElementPressure &pressure, Vector &phi) {
    Timer        t;
    unsigned int its = 0;
    for (unsigned int s = 0; s < solves; ++s)
      {
        Vector rhs = b;
        phi        = 0;
        its        = pressure.solve(rhs, phi, 1e-8).iterations;
      }
    return std::make_pair(its, t.wall_time() / solves);
  };
  Vector     phi_ml(grid.locally_owned_dofs(), comm);
  Vector     phi_mg(grid.locally_owned_dofs(), comm);
  const auto ml_result  = run(ml, phi_ml);
  const auto mg_result  = run(with_gmg, phi_mg);
  Vector     difference = phi_mg;
  difference -= phi_ml;
  const double relative = difference.linfty_norm() / phi_ml.linfty_norm();

  const unsigned int cells = grid.triangulation().n_global_active_cells();
  if (root)
    {
      std::cout << std::setprecision(3) << "mesh: coarse " << n << "x" << n
                << "x" << n / 2 << ", finest level " << level << ", a/Delta "
                << n * (1u << level) / 10. << ", " << cells << " active cells, "
                << dofs.n_dofs() << " DoFs, "
                << grid.triangulation().n_global_levels() << " levels, "
                << Utilities::MPI::n_mpi_processes(comm) << " ranks ("
                << mesh_timer.wall_time() << " s)\n"
                << "ML AMG: assembly of K, B_d, M and set-up "
                << ml_timer.wall_time() << " s (assembly alone "
                << assembly_timer.wall_time() << " s), " << ml_result.first
                << " CG iterations, " << ml_result.second << " s per solve\n"
                << "GMG (Chebyshev degree " << degree << ", coarse "
                << (vcycle ? std::string("one AMG V-cycle") :
                             "CG + AMG, " +
                               std::to_string(gmg.coarse_iterations()) + " its")
                << "): set-up " << mg_timer.wall_time() << " s, "
                << mg_result.first << " CG iterations, " << mg_result.second
                << " s per solve\n"
                << "max |phi_GMG - phi_ML| / max |phi_ML| = " << relative
                << "\n";
    }
  return 0;
}
