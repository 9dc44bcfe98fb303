#include <capsule/membrane/membrane_partition.h>

#include <algorithm>

namespace Capsule
{
  MembranePartition::MembranePartition(const ShellMesh &mesh,
                                       const MPI_Comm   communicator)
    : communicator(communicator)
  {
    const unsigned int n_ranks =
      dealii::Utilities::MPI::n_mpi_processes(communicator);
    const unsigned int rank =
      dealii::Utilities::MPI::this_mpi_process(communicator);
    const unsigned int n_capsules = mesh.n_components();
    const double       n_nodes    = mesh.n_nodes();
    // Capsule k goes to the rank whose share of the nodes holds its middle
    // node: contiguous blocks, balanced to within one capsule.
    std::vector<unsigned int> owner(n_capsules);
    for (unsigned int k = 0; k < n_capsules; ++k)
      {
        const auto   range  = mesh.component_nodes(k);
        const double middle = 0.5 * (range.first + range.second);
        owner[k] =
          std::min<unsigned int>(n_ranks - 1, middle * n_ranks / n_nodes);
      }
    capsule_begin.resize(n_ranks + 1);
    for (unsigned int r = 0; r <= n_ranks; ++r)
      capsule_begin[r] =
        std::lower_bound(owner.begin(), owner.end(), r) - owner.begin();

    const auto first_node = [&mesh, n_capsules](const unsigned int k) {
      return k < n_capsules ? mesh.component_nodes(k).first : mesh.n_nodes();
    };
    const auto first_triangle = [&mesh, n_capsules](const unsigned int k) {
      return k < n_capsules ? mesh.component_triangles(k).first :
                              mesh.n_triangles();
    };
    counts.resize(n_ranks);
    offsets.resize(n_ranks);
    for (unsigned int r = 0; r < n_ranks; ++r)
      {
        offsets[r] = 3 * first_node(capsule_begin[r]);
        counts[r]  = 3 * first_node(capsule_begin[r + 1]) - offsets[r];
      }
    nodes     = {first_node(capsule_begin[rank]),
                 first_node(capsule_begin[rank + 1])};
    triangles = {first_triangle(capsule_begin[rank]),
                 first_triangle(capsule_begin[rank + 1])};
  }



  std::pair<unsigned int, unsigned int>
  MembranePartition::owned_nodes() const
  {
    return nodes;
  }



  std::pair<unsigned int, unsigned int>
  MembranePartition::owned_triangles() const
  {
    return triangles;
  }



  std::pair<unsigned int, unsigned int>
  MembranePartition::owned_capsules() const
  {
    const unsigned int rank =
      dealii::Utilities::MPI::this_mpi_process(communicator);
    return {capsule_begin[rank], capsule_begin[rank + 1]};
  }



  void
  MembranePartition::share(Eigen::Matrix3Xd &nodal) const
  {
    // Even a rank that owns everything sends: the others need it.
    if (counts.size() == 1)
      return;
    AssertDimension(nodal.size(), std::size_t(counts.back() + offsets.back()));
    const int ierr = MPI_Allgatherv(MPI_IN_PLACE,
                                    0,
                                    MPI_DATATYPE_NULL,
                                    nodal.data(),
                                    counts.data(),
                                    offsets.data(),
                                    MPI_DOUBLE,
                                    communicator);
    AssertThrowMPI(ierr);
  }
} // namespace Capsule
