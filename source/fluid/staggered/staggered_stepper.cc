#include <capsule/base/input_error.h>
#include <capsule/base/linear_map.h>
#include <capsule/fluid/staggered/staggered_stepper.h>
#include <capsule/fluid/staggered/staggered_stokes_solver.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace Capsule
{
  using namespace dealii;

  namespace
  {
    /** Faces of component @p c: n (periodic) or n + 1 (walls) along c, n
     * (periodic) or n + 2 (one ghost layer beyond each wall) across. */
    LatticeLayout
    face_layout(const unsigned int c, const FluidParameters &p)
    {
      const auto                  periodic = p.periodic();
      std::array<unsigned int, 3> points;
      for (unsigned int d = 0; d < 3; ++d)
        points[d] = p.n_cells[d] + (periodic[d] ? 0 : d == c ? 1 : 2);
      return LatticeLayout::with_points(points, periodic, p.spacing());
    }
  } // namespace



  StaggeredStepper::AxisMap::AxisMap(const LatticeLayout      &source,
                                     const LatticeLayout      &target,
                                     const std::array<int, 3> &shift)
  {
    for (unsigned int d = 0; d < 3; ++d)
      {
        const int n = target.n_points(d);
        axis[d].resize(source.n_points(d));
        for (unsigned int s = 0; s < source.n_points(d); ++s)
          {
            const int t = int(s) + shift[d];
            axis[d][s]  = long(target.is_periodic(d) ? (t % n + n) % n :
                                                       std::clamp(t, 0, n - 1)) *
                         long(target.stride(d));
          }
      }
  }



  StaggeredStepper::StaggeredStepper(MPI_Comm               communicator,
                                     const FluidParameters &parameters,
                                     dealii::TimerOutput   *timer)
    : LatticeFluidSolver(communicator, timer)
    , communicator(communicator)
    , parameters(checked_time_step(parameters))
    , reference_density(parameters.density())
    , cartesian_grid(communicator,
                     parameters.extent,
                     parameters.n_cells,
                     parameters.periodic())
    , vertices(parameters.n_cells, parameters.periodic(), parameters.spacing())
    , cells(LatticeLayout::with_points(parameters.n_cells,
                                       parameters.periodic(),
                                       parameters.spacing()))
    , faces{{face_layout(0, parameters),
             face_layout(1, parameters),
             face_layout(2, parameters)}}
    , poisson(parameters.stokes() ?
                nullptr :
                CellCentredPoisson::create(parameters.pressure_solver,
                                           cells,
                                           communicator,
                                           parameters.pressure_tolerance))
  {
    const auto  periodic = parameters.periodic();
    const auto  h        = parameters.spacing();
    const auto &lower    = cartesian_grid.lower_corner();
    for (unsigned int d = 0; d < 3; ++d)
      {
        const int n = vertices.n_points(d);
        for (int i = -2; i <= n + 2; ++i)
          vertex_axis[d].push_back(std::size_t(periodic[d] ?
                                                 (i % n + n) % n :
                                                 std::clamp(i, 0, n - 1)) *
                                   vertices.stride(d));
      }
    slabs.reserve(3);
    for (unsigned int c = 0; c < 3; ++c)
      slabs.emplace_back(faces[c], communicator);
    for (unsigned int c = 0; c < 3; ++c)
      for (unsigned int d = 0; d < 3; ++d)
        {
          offset[c][d] = !periodic[d] && d != c ? 1 : 0;
          origin[c][d] = lower[d] + (d == c ? 0. : (0.5 - offset[c][d]) * h[d]);
        }

    for (unsigned int c = 0; c < 3; ++c)
      {
        const LatticeLayout &f = faces[c];
        const std::size_t    n = f.size();
        velocity[c].assign(n, 0.);
        force[c].assign(n, parameters.body_force[c]);
        increment[c].assign(n, 0.);
        face_density[c].assign(n, reference_density);
        interior[c].assign(n, 0);
        for (unsigned int d = 0; d < 3; ++d)
          mu_flux[c][d].assign(n, parameters.viscosity);
        for (unsigned int k = 0; k < f.n_points(2); ++k)
          for (unsigned int j = 0; j < f.n_points(1); ++j)
            for (unsigned int i = 0; i < f.n_points(0); ++i)
              {
                const std::array<unsigned int, 3> s = {{i, j, k}};
                const std::size_t                 q = f.index(i, j, k);
                velocity[c][q] = parameters.imposed_velocity(position(c, s))[c];
                interior[c][q] = !f.on_wall(s);
                // A ghost across one wall, interior along the others:
                // the stencils of the interior points reach it.
                for (unsigned int d = 0; d < 3; ++d)
                  if (offset[c][d] == 1 && f.on_wall(d, s[d]))
                    {
                      bool others_interior = true;
                      for (unsigned int e = 0; e < 3; ++e)
                        if (e != d && f.on_wall(e, s[e]))
                          others_interior = false;
                      if (!others_interior)
                        continue;
                      auto mirror = s;
                      mirror[d]   = s[d] == 0 ? 1 : s[d] - 1;
                      auto wall   = position(c, s);
                      wall[d] =
                        lower[d] + (s[d] == 0 ? 0. : parameters.extent[d]);
                      ghosts[c].push_back(
                        {q,
                         f.index(mirror[0], mirror[1], mirror[2]),
                         parameters.imposed_velocity(wall)[c]});
                    }
              }
      }
    pressure.assign(cells.size(), 0.);
    divergence.assign(cells.size(), 0.);
    phi.assign(cells.size(), 0.);
    vertex_density.assign(vertices.size(), reference_density);
    vertex_viscosity.assign(vertices.size(), parameters.viscosity);
    for (unsigned int c = 0; c < 3; ++c)
      {
        std::array<int, 3> to_cell;
        for (unsigned int d = 0; d < 3; ++d)
          to_cell[d] = -offset[c][d];
        face_to_cell[c][0] = AxisMap(faces[c], cells, to_cell);
        to_cell[c] -= 1;
        face_to_cell[c][1] = AxisMap(faces[c], cells, to_cell);
        cell_to_face[c][0] = AxisMap(cells, faces[c], offset[c]);
        auto above         = offset[c];
        above[c] += 1;
        cell_to_face[c][1] = AxisMap(cells, faces[c], above);
        for (unsigned int d = 0; d < 3; ++d)
          if (d != c)
            for (unsigned int m = 0; m < 4; ++m)
              {
                std::array<int, 3> shift = {{0, 0, 0}};
                shift[c]                 = offset[d][c] - int(m % 2);
                shift[d]                 = 1 - offset[c][d] - int(m / 2);
                cross[c][d][m]           = AxisMap(faces[c], faces[d], shift);
              }
      }
    const std::size_t longest =
      std::max({faces[0].size(), faces[1].size(), faces[2].size()});
    // Room for every block's systems, so that the sweeps allocate nothing.
    line_system.reserve(longest, longest);
    line_rhs.resize(longest);
    update_material();
    fill_ghosts();
    if (parameters.stokes())
      {
        std::array<std::vector<double>, 3> wall_velocity;
        for (unsigned int c = 0; c < 3; ++c)
          {
            wall_velocity[c] = velocity[c];
            for (const Ghost &g : ghosts[c])
              wall_velocity[c][g.ghost] = g.wall_value;
          }
        stokes = std::make_unique<StaggeredStokesSolver>(
          faces, cells, parameters.viscosity, wall_velocity, communicator);
        krylov = std::make_unique<KrylovWork>();
      }
  }



  /** The Krylov Stokes solve's vectors (u, v, w, p stacked) and fields. */
  struct StaggeredStepper::KrylovWork
  {
    Vector<double>                     correction, rhs;
    std::array<std::vector<double>, 3> velocity, terms;
    std::vector<double>                pressure, divergence;
    /** The solution of the step before the last (with its ghosts), for
     * the extrapolated start; valid once has_last. */
    std::array<std::vector<double>, 3> last_velocity;
    std::vector<double>                last_pressure;
    bool                               has_last = false;
    /** Where u, v, w and p start in the stacked vectors. */
    std::array<std::size_t, 4> start;

    void
    unpack(const Vector<double> &x)
    {
      for (unsigned int c = 0; c < 3; ++c)
        std::copy_n(x.begin() + start[c],
                    velocity[c].size(),
                    velocity[c].begin());
      std::copy_n(x.begin() + start[3], pressure.size(), pressure.begin());
    }
  };



  namespace
  {
    /** x <- 2 x - last and last <- x (the old x) if @p has_last, else only
     * last <- x. */
    void
    extrapolate_start(std::vector<double> &x,
                      std::vector<double> &last,
                      const bool           has_last)
    {
      if (!has_last)
        {
          last = x;
          return;
        }
      for (std::size_t q = 0; q < x.size(); ++q)
        {
          const double now = x[q];
          x[q]             = 2. * now - last[q];
          last[q]          = now;
        }
    }
  } // namespace



  StaggeredStepper::~StaggeredStepper() = default;



  std::array<double, 3>
  StaggeredStepper::position(const unsigned int                 c,
                             const std::array<unsigned int, 3> &s) const
  {
    return {{origin[c][0] + s[0] * faces[c].spacing(0),
             origin[c][1] + s[1] * faces[c].spacing(1),
             origin[c][2] + s[2] * faces[c].spacing(2)}};
  }



  std::size_t
  StaggeredStepper::wrapped(const unsigned int c, std::array<int, 3> s) const
  {
    for (unsigned int d = 0; d < 3; ++d)
      if (faces[c].is_periodic(d))
        {
          const int n = faces[c].n_points(d);
          s[d]        = (s[d] % n + n) % n;
        }
    return faces[c].index(s[0], s[1], s[2]);
  }



  std::size_t
  StaggeredStepper::cell_index(std::array<int, 3> cell) const
  {
    for (unsigned int d = 0; d < 3; ++d)
      {
        const int n = cells.n_points(d);
        cell[d]     = cells.is_periodic(d) ? (cell[d] % n + n) % n :
                                             std::clamp(cell[d], 0, n - 1);
      }
    return cells.index(cell[0], cell[1], cell[2]);
  }



  double
  StaggeredStepper::vertex_mean(const std::vector<double> &v,
                                const std::array<int, 3>  &first,
                                const std::array<int, 3>  &count) const
  {
    double sum = 0;
    for (int c = 0; c < count[2]; ++c)
      {
        const std::size_t z = vertex_axis[2][first[2] + c + 2];
        for (int b = 0; b < count[1]; ++b)
          {
            const std::size_t zy = z + vertex_axis[1][first[1] + b + 2];
            for (int a = 0; a < count[0]; ++a)
              sum += v[zy + vertex_axis[0][first[0] + a + 2]];
          }
      }
    return sum / (count[0] * count[1] * count[2]);
  }



  void
  StaggeredStepper::update_material()
  {
    for (unsigned int c = 0; c < 3; ++c)
      {
        const LatticeLayout &f = faces[c];
        for (unsigned int k = 0; k < f.n_points(2); ++k)
          for (unsigned int j = 0; j < f.n_points(1); ++j)
            for (unsigned int i = 0; i < f.n_points(0); ++i)
              {
                const std::size_t  q = f.index(i, j, k);
                std::array<int, 3> s = {{int(i), int(j), int(k)}};
                // The vertices of the face: one along c, the cell's two
                // across.
                std::array<int, 3> first, count;
                for (unsigned int d = 0; d < 3; ++d)
                  {
                    first[d] = d == c ? s[d] : s[d] - offset[c][d];
                    count[d] = d == c ? 1 : 2;
                  }
                face_density[c][q] = vertex_mean(vertex_density, first, count);
                // The cell above along c: two vertices along c as well.
                auto cell_count = count;
                cell_count[c]   = 2;
                mu_flux[c][c][q] =
                  vertex_mean(vertex_viscosity, first, cell_count);
                // The edge above along d != c: one vertex along c and d,
                // the cell's two along the third direction.
                for (unsigned int d = 0; d < 3; ++d)
                  if (d != c)
                    {
                      auto edge_first = first;
                      auto edge_count = count;
                      edge_first[d] += 1;
                      edge_count[d] = 1;
                      mu_flux[c][d][q] =
                        vertex_mean(vertex_viscosity, edge_first, edge_count);
                    }
              }
      }
    uniform_viscosity =
      std::all_of(vertex_viscosity.begin(),
                  vertex_viscosity.end(),
                  [&](const double m) { return m == vertex_viscosity[0]; });
    uniform_material =
      uniform_viscosity &&
      std::all_of(vertex_density.begin(),
                  vertex_density.end(),
                  [&](const double r) { return r == vertex_density[0]; });
    if (uniform_material && !parameters.stokes())
      for (unsigned int c = 0; c < 3; ++c)
        for (unsigned int d = 0; d < 3; ++d)
          factorize(c, d);
  }



  void
  StaggeredStepper::factorize(const unsigned int c, const unsigned int d)
  {
    // One line's system serves all lines of component c along d (rho and
    // mu uniform): the interior rows, or all of a periodic line.
    const LatticeLayout &f        = faces[c];
    TridiagonalFactors  &lu       = line_factors[c][d];
    const bool           periodic = f.is_periodic(d);
    const unsigned int   m = periodic ? f.n_points(d) : f.n_points(d) - 2;
    const double         h = f.spacing(d);
    const double         a = (d == c ? 2. : 1.) * parameters.time_step *
                     vertex_viscosity[0] / (vertex_density[0] * h * h);
    lu.reinit(m, 1, periodic, d == 0 ? 1 : f.stride(d));
    double *const lower = lu.lower(), *const diag = lu.diagonal(),
                  *const upper = lu.upper();
    for (unsigned int r = 0; r < m; ++r)
      {
        lower[r] = upper[r] = -a;
        diag[r]             = 1. + 2. * a;
      }
    if (offset[c][d] == 1) // ghosts: minus the mirror's increment
      {
        diag[0] += a;
        diag[m - 1] += a;
      }
    lu.factorize();
  }



  std::array<std::vector<double>, 3> &
  StaggeredStepper::velocity_storage()
  {
    return velocity;
  }



  std::vector<double> &
  StaggeredStepper::pressure_storage()
  {
    return pressure;
  }



  void
  StaggeredStepper::velocity_changed()
  {
    fill_ghosts();
  }



  void
  StaggeredStepper::fill_ghosts()
  {
    for (unsigned int c = 0; c < 3; ++c)
      for (const Ghost &g : ghosts[c])
        velocity[c][g.ghost] = 2. * g.wall_value - velocity[c][g.interior];
  }



  void
  StaggeredStepper::predictor(const double dt)
  {
    face_terms<true>(velocity, pressure, increment, dt);
  }



  void
  StaggeredStepper::stress_divergence(
    const std::array<std::vector<double>, 3> &u,
    const std::vector<double>                &p,
    std::array<std::vector<double>, 3>       &out)
  {
    face_terms<false>(u, p, out, 0.);
    for (unsigned int c = 0; c < 3; ++c)
      slabs[c].share_k_slab(out[c].data());
  }



  template <bool inertia>
  void
  StaggeredStepper::face_terms(const std::array<std::vector<double>, 3> &u,
                               const std::vector<double>          &pressure,
                               std::array<std::vector<double>, 3> &out,
                               const double                        dt) const
  {
    const bool incremental =
      parameters.pressure_form == PressureForm::incremental;
    std::array<double, 3> inv_h;
    for (unsigned int d = 0; d < 3; ++d)
      inv_h[d] = 1. / cells.spacing(d);

    // Component c and direction d as compile-time constants: the loop over
    // d unrolls and its branches fold.
    const auto component = [&](auto c_constant) {
      constexpr unsigned int c  = decltype(c_constant)::value;
      const LatticeLayout   &f  = faces[c];
      const double          *uc = u[c].data();
      double                *r  = out[c].data();
      for (unsigned int k = slabs[c].k_begin; k < slabs[c].k_end; ++k)
        for (unsigned int j = 0; j < f.n_points(1); ++j)
          {
            // Per row (j, k): the row's part of every index map and the
            // neighbour offsets along y and z.
            std::array<std::array<long, 4>, 3> edge_row;
            for (unsigned int d = 0; d < 3; ++d)
              if (d != c)
                for (unsigned int m = 0; m < 4; ++m)
                  edge_row[d][m] =
                    cross[c][d][m].axis[1][j] + cross[c][d][m].axis[2][k];
            const long cell_plus_row =
              face_to_cell[c][0].axis[1][j] + face_to_cell[c][0].axis[2][k];
            const long cell_minus_row =
              face_to_cell[c][1].axis[1][j] + face_to_cell[c][1].axis[2][k];
            const std::array<unsigned int, 3> row = {{0, j, k}};
            for (unsigned int i = 0; i < f.n_points(0); ++i)
              {
                const std::size_t p = f.index(i, j, k);
                if (!interior[c][p])
                  {
                    r[p] = 0.;
                    continue;
                  }
                double     rate = inertia ? force[c][p] : 0., convection = 0;
                const auto term = [&](auto d_constant) {
                  constexpr unsigned int d     = decltype(d_constant)::value;
                  const unsigned int     s     = d == 0 ? i : row[d];
                  const std::size_t      a     = p + f.plus_offset(d, s);
                  const std::size_t      b     = p + f.minus_offset(d, s);
                  const double          *mu    = mu_flux[c][d].data();
                  const double           upper = 0.5 * (uc[p] + uc[a]);
                  const double           lower = 0.5 * (uc[b] + uc[p]);
                  // d/dx_d (mu (1 + delta_cd) du_c/dx_d): the part the ADI
                  // sweeps treat implicitly, here at t^n (delta form).
                  rate += (d == c ? 2. : 1.) * inv_h[d] * inv_h[d] *
                          (mu[p] * (uc[a] - uc[p]) - mu[b] * (uc[p] - uc[b]));
                  if constexpr (d == c)
                    convection += inv_h[d] * (upper * upper - lower * lower);
                  else
                    {
                      // u_d on the edges above and below along d, on the
                      // cells after (+) and before (-) the face along c.
                      const auto   &edges = cross[c][d];
                      const double *ud    = u[d].data();
                      const double  up_plus =
                        ud[edge_row[d][0] + edges[0].axis[0][i]];
                      const double up_minus =
                        ud[edge_row[d][1] + edges[1].axis[0][i]];
                      const double down_plus =
                        ud[edge_row[d][2] + edges[2].axis[0][i]];
                      const double down_minus =
                        ud[edge_row[d][3] + edges[3].axis[0][i]];
                      convection += 0.5 * inv_h[d] *
                                    ((up_plus + up_minus) * upper -
                                     (down_plus + down_minus) * lower);
                      // Mixed viscous term d/dx_d (mu du_d/dx_c) on the
                      // same edges.
                      rate += inv_h[c] * inv_h[d] *
                              (mu[p] * (up_plus - up_minus) -
                               mu[b] * (down_plus - down_minus));
                    }
                };
                term(std::integral_constant<unsigned int, 0>());
                term(std::integral_constant<unsigned int, 1>());
                term(std::integral_constant<unsigned int, 2>());
                const double gradient =
                  inv_h[c] *
                  (pressure[cell_plus_row + face_to_cell[c][0].axis[0][i]] -
                   pressure[cell_minus_row + face_to_cell[c][1].axis[0][i]]);
                if constexpr (inertia)
                  {
                    const double rho = face_density[c][p];
                    rate -= rho * convection;
                    if (incremental)
                      rate -= gradient;
                    r[p] = dt * rate / rho;
                  }
                else
                  r[p] = rate - gradient;
              }
          }
    };
    component(std::integral_constant<unsigned int, 0>());
    component(std::integral_constant<unsigned int, 1>());
    component(std::integral_constant<unsigned int, 2>());
  }



  void
  StaggeredStepper::sweep(const unsigned int c,
                          const unsigned int d,
                          const double       dt)
  {
    const LatticeLayout &f        = faces[c];
    const LatticeSlabs  &slab     = slabs[c];
    const bool           periodic = f.is_periodic(d);
    const bool           ghost    = offset[c][d] == 1;
    const unsigned int   begin    = periodic ? 0 : 1;
    const unsigned int   end    = periodic ? f.n_points(d) : f.n_points(d) - 1;
    const unsigned int   m      = end - begin;
    const double         h      = f.spacing(d);
    const double         factor = (d == c ? 2. : 1.) * dt / (h * h);
    auto                &r      = increment[c];
    // The lines along d side by side in blocks: row l of line b at
    // l * stride + b from the block's start. x: one line per block (line
    // o = j + n_y k); y: the lines of the z plane o; z: one block, its
    // lines (i, j) at b = i + n_x j. This rank's lines: its k-slab for x
    // and y, its j-slab for z.
    const std::size_t stride  = d == 0 ? 1 : f.stride(d);
    const std::size_t block   = stride * f.n_points(d);
    std::size_t       o_begin = 0, o_end = 1, b_begin = 0, b_end = stride;
    if (d == 0)
      {
        o_begin = std::size_t(slab.k_begin) * f.n_points(1);
        o_end   = std::size_t(slab.k_end) * f.n_points(1);
      }
    else if (d == 1)
      {
        o_begin = slab.k_begin;
        o_end   = slab.k_end;
      }
    else
      {
        b_begin = std::size_t(slab.j_begin) * f.n_points(0);
        b_end   = std::size_t(slab.j_end) * f.n_points(0);
      }
    const std::size_t count = b_end - b_begin;
    for (std::size_t o = o_begin; o < o_end; ++o)
      {
        const std::size_t first = o * block + begin * stride + b_begin;
        if (uniform_material)
          {
            // Every line has the same factors; the lines through walls or
            // ghosts hold a zero increment, which the solve keeps.
            line_factors[c][d].solve(&r[first], stride, count);
            continue;
          }
        line_system.reinit(m, count, periodic, count);
        double *const        lower = line_system.lower(),
                      *const diag  = line_system.diagonal(),
                      *const upper = line_system.upper();
        for (unsigned int l = 0; l < m; ++l)
          for (std::size_t b = 0; b < count; ++b)
            {
              const std::size_t p = first + l * stride + b;
              const std::size_t q = l * count + b;
              line_rhs[q]         = r[p];
              if (!interior[c][p])
                {
                  lower[q] = upper[q] = 0.;
                  diag[q]             = 1.;
                  continue;
                }
              const std::size_t below       = p + f.minus_offset(d, begin + l);
              const double      coefficient = factor / face_density[c][p];
              const double      a_plus      = coefficient * mu_flux[c][d][p];
              const double      a_minus = coefficient * mu_flux[c][d][below];
              lower[q]                  = -a_minus;
              upper[q]                  = -a_plus;
              // A ghost's increment is minus its mirror's (the wall value
              // is fixed); a wall face's is zero.
              diag[q] = 1. + a_plus + a_minus +
                        (ghost && l == 0 ? a_minus : 0.) +
                        (ghost && l + 1 == m ? a_plus : 0.);
            }
        line_system.factorize();
        line_system.solve(line_rhs.data(), count, count);
        for (unsigned int l = 0; l < m; ++l)
          for (std::size_t b = 0; b < count; ++b)
            r[first + l * stride + b] = line_rhs[l * count + b];
      }
  }



  void
  StaggeredStepper::compute_divergence(
    const std::array<std::vector<double>, 3> &u,
    std::vector<double>                      &out) const
  {
    std::array<double, 3> inv_h;
    for (unsigned int d = 0; d < 3; ++d)
      inv_h[d] = 1. / cells.spacing(d);
    for (unsigned int k = 0; k < cells.n_points(2); ++k)
      for (unsigned int j = 0; j < cells.n_points(1); ++j)
        for (unsigned int i = 0; i < cells.n_points(0); ++i)
          {
            double div = 0;
            for (unsigned int c = 0; c < 3; ++c)
              div += inv_h[c] * (u[c][cell_to_face[c][1](i, j, k)] -
                                 u[c][cell_to_face[c][0](i, j, k)]);
            out[cells.index(i, j, k)] = div;
          }
  }



  unsigned int
  StaggeredStepper::krylov_stokes(double &residual)
  {
    KrylovWork &w = *krylov;
    if (w.rhs.size() == 0)
      {
        std::size_t n = 0;
        for (unsigned int c = 0; c < 3; ++c)
          {
            w.start[c] = n;
            n += faces[c].size();
            w.velocity[c].resize(faces[c].size());
            w.terms[c].resize(faces[c].size());
          }
        w.start[3] = n;
        w.pressure.resize(cells.size());
        w.divergence.resize(cells.size());
        w.rhs.reinit(n + cells.size());
        w.correction.reinit(n + cells.size());
      }
    // Start from 2 x_n - x_(n-1), which is O(dt^2) from the new solution
    // where x_n is O(dt): a third fewer iterations or more (doc/fluid.md).
    // Both satisfy the walls' ghost relation, so their extrapolation does.
    for (unsigned int c = 0; c < 3; ++c)
      extrapolate_start(velocity[c], w.last_velocity[c], w.has_last);
    extrapolate_start(pressure, w.last_pressure, w.has_last);
    w.has_last = true;
    const auto [low, high] =
      std::minmax_element(vertex_viscosity.begin(), vertex_viscosity.end());
    // The direct solve is for mu_c; for mu_ref its velocity is scaled by
    // mu_c / mu_ref. The geometric mean balances the two phases.
    const double scale = parameters.viscosity / std::sqrt(*low * *high);

    // L (du, dp) = (-div(mu (grad du + grad du^T)) + G dp, D du) with the
    // walls at rest; the identity on ghosts and wall faces.
    const auto stokes_operator =
      linear_map([&](Vector<double> &dst, const Vector<double> &src) {
        w.unpack(src);
        for (unsigned int c = 0; c < 3; ++c)
          for (const Ghost &g : ghosts[c])
            w.velocity[c][g.ghost] = -w.velocity[c][g.interior];
        stress_divergence(w.velocity, w.pressure, w.terms);
        compute_divergence(w.velocity, w.divergence);
        for (unsigned int c = 0; c < 3; ++c)
          for (std::size_t q = 0; q < w.terms[c].size(); ++q)
            dst[w.start[c] + q] =
              interior[c][q] ? -w.terms[c][q] : src[w.start[c] + q];
        std::copy(w.divergence.begin(),
                  w.divergence.end(),
                  dst.begin() + w.start[3]);
      });
    // The uniform-viscosity direct solve at mu_ref.
    const auto preconditioner = linear_map([&](Vector<double>       &dst,
                                               const Vector<double> &src) {
      w.unpack(src);
      for (std::size_t q = 0; q < w.pressure.size(); ++q)
        w.divergence[q] = w.pressure[q] / scale;
      for (unsigned int c = 0; c < 3; ++c)
        w.terms[c] = w.velocity[c];
      stokes->solve(w.velocity, w.terms, w.pressure, &w.divergence, false);
      for (unsigned int c = 0; c < 3; ++c)
        for (std::size_t q = 0; q < w.terms[c].size(); ++q)
          dst[w.start[c] + q] =
            interior[c][q] ? scale * w.terms[c][q] : src[w.start[c] + q];
      std::copy(w.pressure.begin(), w.pressure.end(), dst.begin() + w.start[3]);
    });

    // The residual of the previous step's solution: the correction's
    // right-hand side.
    stress_divergence(velocity, pressure, w.terms);
    compute_divergence(velocity, w.divergence);
    double force_norm = 0;
    for (unsigned int c = 0; c < 3; ++c)
      for (std::size_t q = 0; q < w.terms[c].size(); ++q)
        if (interior[c][q])
          {
            w.rhs[w.start[c] + q] = force[c][q] + w.terms[c][q];
            force_norm += force[c][q] * force[c][q];
          }
        else
          w.rhs[w.start[c] + q] = 0.;
    for (std::size_t q = 0; q < w.divergence.size(); ++q)
      w.rhs[w.start[3] + q] = -w.divergence[q];
    SolverControl               control(500,
                          parameters.stokes_tolerance *
                            std::max(std::sqrt(force_norm), w.rhs.l2_norm()));
    SolverGMRES<Vector<double>> gmres(
      control, SolverGMRES<Vector<double>>::AdditionalData(50, true));
    w.correction = 0.;
    try
      {
        gmres.solve(stokes_operator, w.correction, w.rhs, preconditioner);
      }
    catch (const SolverControl::NoConvergence &)
      {
        // Back to the last solution, not the extrapolated start.
        for (unsigned int c = 0; c < 3; ++c)
          velocity[c] = w.last_velocity[c];
        pressure = w.last_pressure;
        throw std::runtime_error(
          "the Stokes GMRES did not converge in 500 iterations (t = " +
          std::to_string(current_time + parameters.time_step) +
          "); try a smaller time step or a larger 'Stokes tolerance'.");
      }
    w.unpack(w.correction);
    for (unsigned int c = 0; c < 3; ++c)
      for (std::size_t q = 0; q < velocity[c].size(); ++q)
        increment[c][q] = velocity[c][q] + w.velocity[c][q];
    for (std::size_t q = 0; q < pressure.size(); ++q)
      phi[q] = pressure[q] + w.pressure[q];
    residual = control.last_value();
    return control.last_step();
  }



  FluidSolver::StepReport
  StaggeredStepper::stokes_step()
  {
    StepReport report = {0, 0.};
    {
      TimerOutput::Scope scope(timer_output, "Stokes solve");
      if (uniform_viscosity)
        {
          for (unsigned int c = 0; c < 3; ++c)
            increment[c] = velocity[c];
          stokes->solve(force, increment, phi);
        }
      else
        report.pressure_iterations = krylov_stokes(report.pressure_residual);
    }
    double sum = std::accumulate(phi.begin(), phi.end(), 0.);
    for (const auto &component : increment)
      sum += std::accumulate(component.begin(), component.end(), 0.);
    if (!std::isfinite(Utilities::MPI::sum(sum, communicator)))
      throw std::runtime_error(
        "the Stokes velocity or pressure is not finite (NaN or Inf): the "
        "membrane force is (t = " +
        std::to_string(current_time + parameters.time_step) +
        "); try a smaller time step.");
    pressure.swap(phi);
    for (unsigned int c = 0; c < 3; ++c)
      velocity[c].swap(increment[c]);
    fill_ghosts();
    current_time += parameters.time_step;
    return report;
  }



  FluidSolver::StepReport
  StaggeredStepper::step()
  {
    if (stokes)
      return stokes_step();
    const double dt = parameters.time_step;
    const bool   incremental =
      parameters.pressure_form == PressureForm::incremental;
    SolveReport solve;
    {
      TimerOutput::Scope scope(timer_output, "predictor (explicit terms)");
      predictor(dt);
      for (unsigned int c = 0; c < 3; ++c)
        slabs[c].share_k_slab(increment[c].data());
    }
    {
      TimerOutput::Scope scope(timer_output, "viscous (implicit part)");
      for (unsigned int c = 0; c < 3; ++c)
        {
          sweep(c, 2, dt);
          slabs[c].share_j_slab(increment[c].data());
          sweep(c, 1, dt);
          sweep(c, 0, dt);
          slabs[c].share_k_slab(increment[c].data());
          // u* = u^n + increment; wall faces and ghosts keep u^n.
          auto &u_star = increment[c];
          for (std::size_t p = 0; p < u_star.size(); ++p)
            u_star[p] += velocity[c][p];
        }
    }
    {
      TimerOutput::Scope scope(timer_output, "pressure and correction");
      compute_divergence(increment, divergence);
      const double scale = -reference_density / dt;
      for (std::size_t q = 0; q < phi.size(); ++q)
        phi[q] = scale * divergence[q];
      try
        {
          solve = poisson->solve(phi);
        }
      catch (const dealii::ExceptionBase &)
        {
          throw std::runtime_error("the pressure solve did not converge (t = " +
                                   std::to_string(current_time + dt) +
                                   "); try a smaller time step.");
        }
      const double factor = dt / reference_density;
      for (unsigned int c = 0; c < 3; ++c)
        {
          const LatticeLayout &f      = faces[c];
          auto                &u_star = increment[c];
          const double         g      = factor / f.spacing(c);
          for (unsigned int k = 0; k < f.n_points(2); ++k)
            for (unsigned int j = 0; j < f.n_points(1); ++j)
              for (unsigned int i = 0; i < f.n_points(0); ++i)
                {
                  const std::size_t p = f.index(i, j, k);
                  if (!interior[c][p])
                    continue;
                  u_star[p] -= g * (phi[face_to_cell[c][0](i, j, k)] -
                                    phi[face_to_cell[c][1](i, j, k)]);
                }
        }
      // One sum finds a NaN or Inf anywhere; the reduction makes every
      // rank stop together, with the previous state unchanged.
      double sum = std::accumulate(phi.begin(), phi.end(), 0.);
      for (const auto &component : increment)
        sum += std::accumulate(component.begin(), component.end(), 0.);
      if (!std::isfinite(Utilities::MPI::sum(sum, communicator)))
        throw std::runtime_error(
          "the velocity or pressure is not finite (NaN or Inf): the run is "
          "unstable (t = " +
          std::to_string(current_time + dt) + "); try a smaller time step.");
      if (incremental)
        for (std::size_t q = 0; q < pressure.size(); ++q)
          pressure[q] += phi[q];
      else
        pressure.swap(phi);
      for (unsigned int c = 0; c < 3; ++c)
        velocity[c].swap(increment[c]);
      fill_ghosts();
    }
    current_time += dt;
    return {solve.iterations, solve.residual};
  }



  double
  StaggeredStepper::max_divergence()
  {
    compute_divergence(velocity, divergence);
    double m = 0;
    for (const double d : divergence)
      m = std::max(m, std::abs(d));
    return m;
  }



  double
  StaggeredStepper::convective_time_step_limit() const
  {
    if (stokes)
      return std::numeric_limits<double>::infinity();
    double speed2 = 0;
    for (unsigned int c = 0; c < 3; ++c)
      {
        double m = 0;
        for (std::size_t p = 0; p < velocity[c].size(); ++p)
          if (interior[c][p])
            m = std::max(m, std::abs(velocity[c][p]));
        speed2 += m * m;
      }
    const auto h = parameters.spacing();
    return convective_limit(std::min({h[0], h[1], h[2]}),
                            std::sqrt(speed2),
                            parameters.viscosity,
                            reference_density);
  }



  LatticeFluidSolver::OutputFields
  StaggeredStepper::output_fields() const
  {
    const auto &lower = cartesian_grid.lower_corner();
    for (unsigned int c = 0; c < 3; ++c)
      vertex_velocity[c].resize(vertices.size());
    vertex_pressure.resize(vertices.size());
    for (unsigned int k = 0; k < vertices.n_points(2); ++k)
      for (unsigned int j = 0; j < vertices.n_points(1); ++j)
        for (unsigned int i = 0; i < vertices.n_points(0); ++i)
          {
            const std::array<unsigned int, 3> v  = {{i, j, k}};
            const std::size_t                 q  = vertices.index(i, j, k);
            const std::array<int, 3>          vi = {{int(i), int(j), int(k)}};
            // The mean of the eight cells around the vertex.
            double p = 0;
            for (unsigned int corner = 0; corner < 8; ++corner)
              p += pressure[cell_index({{vi[0] - int(corner & 1),
                                         vi[1] - int((corner >> 1) & 1),
                                         vi[2] - int((corner >> 2) & 1)}})];
            vertex_pressure[q] = p / 8.;
            if (vertices.on_wall(v))
              {
                const auto u = parameters.imposed_velocity(
                  {{lower[0] + i * vertices.spacing(0),
                    lower[1] + j * vertices.spacing(1),
                    lower[2] + k * vertices.spacing(2)}});
                for (unsigned int c = 0; c < 3; ++c)
                  vertex_velocity[c][q] = u[c];
                continue;
              }
            // The mean of the four faces of component c around the
            // vertex.
            for (unsigned int c = 0; c < 3; ++c)
              {
                const unsigned int d = (c + 1) % 3, e = (c + 2) % 3;
                double             sum = 0;
                for (int b = 0; b < 2; ++b)
                  for (int a = 0; a < 2; ++a)
                    {
                      std::array<int, 3> s;
                      s[c] = vi[c];
                      s[d] = vi[d] - a + offset[c][d];
                      s[e] = vi[e] - b + offset[c][e];
                      sum += velocity[c][wrapped(c, s)];
                    }
                vertex_velocity[c][q] = 0.25 * sum;
              }
          }
    cell_divergence.resize(cells.size());
    compute_divergence(velocity, cell_divergence);
    return {vertex_velocity,
            vertex_pressure,
            vertex_viscosity,
            vertex_density,
            &pressure,
            &cell_divergence};
  }



  void
  StaggeredStepper::save(Checkpoint &checkpoint) const
  {
    for (unsigned int c = 0; c < 3; ++c)
      checkpoint.set("fluid.velocity_" + std::to_string(c), velocity[c]);
    checkpoint.set("fluid.pressure", pressure);
    checkpoint.set("fluid.density", vertex_density);
    checkpoint.set("fluid.viscosity", vertex_viscosity);
    checkpoint.set_scalar("fluid.time", current_time);
    // The Krylov Stokes solve's extrapolated start, so that a resumed run
    // takes the same first step.
    if (krylov && krylov->has_last)
      {
        for (unsigned int c = 0; c < 3; ++c)
          checkpoint.set("fluid.last_velocity_" + std::to_string(c),
                         krylov->last_velocity[c]);
        checkpoint.set("fluid.last_pressure", krylov->last_pressure);
      }
  }



  void
  StaggeredStepper::load(const Checkpoint &checkpoint)
  {
    const auto take = [&](const std::string &name, std::vector<double> &field) {
      const auto &v = checkpoint.get(name, field.size());
      std::copy(v.begin(), v.end(), field.begin());
    };
    for (unsigned int c = 0; c < 3; ++c)
      take("fluid.velocity_" + std::to_string(c), velocity[c]);
    take("fluid.pressure", pressure);
    take("fluid.density", vertex_density);
    take("fluid.viscosity", vertex_viscosity);
    current_time = checkpoint.get_scalar("fluid.time");
    if (krylov)
      {
        const auto names = checkpoint.array_names();
        krylov->has_last =
          std::find(names.begin(), names.end(), "fluid.last_pressure") !=
          names.end();
        if (krylov->has_last)
          {
            for (unsigned int c = 0; c < 3; ++c)
              krylov->last_velocity[c] =
                checkpoint.get("fluid.last_velocity_" + std::to_string(c),
                               velocity[c].size());
            krylov->last_pressure =
              checkpoint.get("fluid.last_pressure", pressure.size());
          }
      }
    update_material();
    fill_ghosts();
  }



  void
  StaggeredStepper::set_material(const MaterialModel       &material,
                                 const std::vector<double> &indicator)
  {
    AssertDimension(indicator.size(), vertices.size());
    for (std::size_t q = 0; q < indicator.size(); ++q)
      {
        vertex_viscosity[q] = material.viscosity(indicator[q]);
        vertex_density[q]   = material.density(indicator[q]);
      }
    update_material();
  }



  std::array<std::vector<double>, 3> &
  StaggeredStepper::reset_force()
  {
    for (unsigned int c = 0; c < 3; ++c)
      std::fill(force[c].begin(), force[c].end(), parameters.body_force[c]);
    return force;
  }



  const std::array<std::vector<double>, 3> &
  StaggeredStepper::velocity_field() const
  {
    return velocity;
  }



  const CartesianGrid &
  StaggeredStepper::grid() const
  {
    return cartesian_grid;
  }



  const LatticeLayout &
  StaggeredStepper::layout() const
  {
    return vertices;
  }



  const LatticeLayout *
  StaggeredStepper::cell_layout() const
  {
    return &cells;
  }



  const LatticeLayout &
  StaggeredStepper::velocity_layout(const unsigned int c) const
  {
    return faces[c];
  }



  std::array<double, 3>
  StaggeredStepper::velocity_origin(const unsigned int c) const
  {
    return origin[c];
  }



  const LatticeSlabs &
  StaggeredStepper::velocity_slabs(const unsigned int c) const
  {
    return slabs[c];
  }



  double
  StaggeredStepper::time() const
  {
    return current_time;
  }
} // namespace Capsule
