#ifndef capsule_membrane_membrane_partition_h
#define capsule_membrane_membrane_partition_h

#include <capsule/membrane/shell_mesh.h>

#include <deal.II/base/mpi.h>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace Capsule
{
  /**
   * Splits a membrane's work between the MPI ranks by capsule: rank r owns
   * a contiguous block of components, balanced by their node counts,
   * computes their elastic and contact forces, interpolates the velocity
   * at their nodes and moves them. share() then
   * gives every rank the owners' columns of a nodal array (one
   * MPI_Allgatherv), because every rank spreads and interpolates with
   * the whole membrane: the lattice fluids hold whole arrays on every rank.
   * A rank may own no capsule (more ranks than capsules); with one rank
   * share() does nothing.
   */
  class MembranePartition
  {
  public:
    /** Splits the components of @p mesh over @p communicator. */
    MembranePartition(const ShellMesh &mesh, MPI_Comm communicator);

    /** This rank's nodes: [first, second). */
    std::pair<unsigned int, unsigned int>
    owned_nodes() const;

    /** The triangles of this rank's capsules: [first, second). */
    std::pair<unsigned int, unsigned int>
    owned_triangles() const;

    /** This rank's capsules: [first, second). */
    std::pair<unsigned int, unsigned int>
    owned_capsules() const;

    /** Overwrites the columns of @p nodal (3 x nodes) that other ranks own
     * with their values; collective. */
    void
    share(Eigen::Matrix3Xd &nodal) const;

  private:
    MPI_Comm communicator;
    /** First capsule of each rank, then the number of capsules. */
    std::vector<unsigned int>             capsule_begin;
    std::pair<unsigned int, unsigned int> nodes, triangles;
    /** Per rank: 3 x its node count, and 3 x its first node. */
    std::vector<int> counts, offsets;
  };
} // namespace Capsule

#endif
