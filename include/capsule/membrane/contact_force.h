#ifndef capsule_membrane_contact_force_h
#define capsule_membrane_contact_force_h

#include <capsule/membrane/shell_mesh.h>

#include <Eigen/Core>

#include <array>
#include <utility>
#include <vector>

namespace Capsule
{
  /**
   * The short-range repulsion that keeps membranes apart: every pair of
   * nodes of different components closer than the range d carries the
   * spring energy (k/2)(d - r)^2, so the pair's forces are equal and
   * opposite and the total momentum is kept; a node within d of the band a
   * wall must keep clear (the kernel support) carries (k/2)(d - s)^2, s its
   * distance to that band, and the wall takes the reaction. The force is
   * the exact gradient of that energy.
   *
   * Pairs are found through a cell list of cells at least d wide (periodic
   * directions by the nearest image), so the cost is linear in the number
   * of nodes; the lists are allocated once and every call only refills
   * them.
   */
  class ContactForce
  {
  public:
    /** The box the nodes live in: walls in the non-periodic directions. */
    struct Box
    {
      std::array<double, 3> lower, extent;
      std::array<bool, 3>   periodic;
      /** The band along each wall that the membrane must keep clear. */
      std::array<double, 3> wall_clearance;
    };

    /** Springs of stiffness @p stiffness (force per length) and range
     * @p range between the components of @p mesh, which must outlive
     * this. */
    ContactForce(const ShellMesh &mesh,
                 double           stiffness,
                 double           range,
                 const Box       &box);

    /** Adds the contact forces of @p positions to @p forces and returns the
     * contact energy. */
    double
    add_force(const Eigen::Matrix3Xd &positions, Eigen::Matrix3Xd &forces);

    /** The same for nodes [first, second) alone (one rank's capsules):
     * each takes its side of every pair, the other nodes nothing; the
     * energy is half of each such pair's and the owned nodes' wall terms,
     * so that the ranks' energies sum to the whole. With every node this
     * is add_force() above. */
    double
    add_force(const Eigen::Matrix3Xd                      &positions,
              Eigen::Matrix3Xd                            &forces,
              const std::pair<unsigned int, unsigned int> &nodes);

    /** The contact energy alone. */
    double
    energy(const Eigen::Matrix3Xd &positions);

    /** The number of node pairs within range in the last call (with some
     * nodes: the pairs seen from their side). */
    unsigned int
    n_pairs() const;

  private:
    /** The pair and wall terms; forces only if @p forces is not null. */
    double
    evaluate(const Eigen::Matrix3Xd                      &positions,
             Eigen::Matrix3Xd                            *forces,
             const std::pair<unsigned int, unsigned int> &nodes);

    /** Fills the cell list with @p positions. */
    void
    bin(const Eigen::Matrix3Xd &positions);

    /** The cell index of node @p i along @p d. */
    int
    cell_of(const Eigen::Matrix3Xd &positions,
            unsigned int            i,
            unsigned int            d) const;

    const ShellMesh          &mesh;
    const double              stiffness, range;
    const Box                 box;
    std::vector<unsigned int> component;
    std::array<int, 3>        n_cells;
    std::array<double, 3>     cell_width;
    /** The first node of each cell and the next node of each node (-1:
     * none). */
    std::vector<int> head, next;
    /** The cells that hold a node. */
    std::vector<std::size_t> occupied;
    unsigned int             pairs = 0;
  };
} // namespace Capsule

#endif
