#include <capsule/fluid/adaptive/adaptive_coupling.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/affine_constraints.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace Capsule
{
  using namespace dealii;

  AdaptiveCoupling::AdaptiveCoupling(const AdaptiveGrid &grid,
                                     const Kernel       &kernel)
    : grid(grid)
    , kernel(kernel)
    , width(2 * kernel.support())
  {}



  void
  AdaptiveCoupling::update(const Eigen::Matrix3Xd &positions, const bool prove)
  {
    n_nodes               = positions.cols();
    const unsigned int w3 = width * width * width;
    dofs.assign(std::size_t(n_nodes) * w3, numbers::invalid_dof_index);
    weights.assign(std::size_t(n_nodes) * w3, 0.);
    const int                        half        = kernel.support();
    const IndexSet                  &owned       = grid.locally_owned_dofs();
    const AffineConstraints<double> &constraints = grid.constraints();
    // Per node, whether some rank holds each stencil vertex.
    found.assign(std::size_t(n_nodes) * w3, 0);
    for (unsigned int j = 0; j < n_nodes; ++j)
      {
        std::array<int, 3>                   first;
        std::array<std::array<double, 4>, 3> phi;
        for (unsigned int d = 0; d < 3; ++d)
          {
            const double s = (positions(d, j) - grid.lower_corner()[d]) /
                             grid.finest_spacing(d);
            first[d] = int(std::floor(s)) - (half - 1);
            for (unsigned int m = 0; m < width; ++m)
              phi[d][m] = kernel.weight(s - (first[d] + int(m)));
          }
        for (unsigned int m = 0; m < w3; ++m)
          {
            const unsigned int a = m % width, b = (m / width) % width,
                               c = m / (width * width);
            const auto dof       = grid.finest_dof(
              {{first[0] + int(a), first[1] + int(b), first[2] + int(c)}});
            if (dof == numbers::invalid_dof_index)
              continue;
            found[std::size_t(j) * w3 + m] = 1;
            if (!owned.is_element(dof) || constraints.is_constrained(dof))
              continue;
            dofs[std::size_t(j) * w3 + m] = dof;
            weights[std::size_t(j) * w3 + m] =
              phi[0][a] * phi[1][b] * phi[2][c];
          }
      }
    if (!prove)
      return;
    const MPI_Comm comm = grid.triangulation().get_communicator();
    Utilities::MPI::max(found, comm, found);
    for (unsigned int j = 0; j < n_nodes; ++j)
      for (unsigned int m = 0; m < w3; ++m)
        if (found[std::size_t(j) * w3 + m] == 0)
          {
            std::ostringstream message;
            message << "adaptive coupling: a kernel stencil vertex of membrane "
                       "node "
                    << j << " at (" << positions(0, j) << ", "
                    << positions(1, j) << ", " << positions(2, j)
                    << ") is not a finest-level vertex: re-mesh first.";
            throw std::runtime_error(message.str());
          }
  }



  void
  AdaptiveCoupling::spread(const Eigen::Matrix3Xd &forces,
                           std::array<Vector, 3>  &density) const
  {
    const double volume =
      grid.finest_spacing(0) * grid.finest_spacing(1) * grid.finest_spacing(2);
    const unsigned int w3 = width * width * width;
    for (unsigned int j = 0; j < n_nodes; ++j)
      for (unsigned int m = 0; m < w3; ++m)
        {
          const auto dof = dofs[std::size_t(j) * w3 + m];
          if (dof == numbers::invalid_dof_index)
            continue;
          const double w = weights[std::size_t(j) * w3 + m] / volume;
          for (unsigned int c = 0; c < 3; ++c)
            density[c][dof] += w * forces(c, j);
        }
    for (auto &v : density)
      v.compress(VectorOperation::add);
  }



  void
  AdaptiveCoupling::interpolate(const std::array<Vector, 3> &u,
                                Eigen::Matrix3Xd            &velocities) const
  {
    velocities.setZero(3, n_nodes);
    const unsigned int w3 = width * width * width;
    for (unsigned int j = 0; j < n_nodes; ++j)
      for (unsigned int m = 0; m < w3; ++m)
        {
          const auto dof = dofs[std::size_t(j) * w3 + m];
          if (dof == numbers::invalid_dof_index)
            continue;
          const double w = weights[std::size_t(j) * w3 + m];
          for (unsigned int c = 0; c < 3; ++c)
            velocities(c, j) += w * u[c][dof];
        }
    Utilities::MPI::sum(
      ArrayView<const double>(velocities.data(), velocities.size()),
      grid.triangulation().get_communicator(),
      ArrayView<double>(velocities.data(), velocities.size()));
  }
} // namespace Capsule
