#ifndef capsule_simulation_membrane_writer_h
#define capsule_simulation_membrane_writer_h

#include <capsule/base/checkpoint.h>
#include <capsule/base/resumable.h>
#include <capsule/membrane/elastic_force.h>
#include <capsule/membrane/shell_mesh.h>

#include <string>
#include <utility>
#include <vector>

namespace Capsule
{
  /**
   * Writes the membrane for ParaView: one VTU file per output (triangles in
   * the current configuration, with per-element stretches lambda_1,
   * lambda_2, tensions tau_1, tau_2, the principal directions as 3-vectors,
   * and the compressive flag) and a PVD collection indexing them
   * by time. The VTU is written directly rather than through deal.II's
   * DataOut, because DataOut in 9.4 has no vector-valued cell data. Every
   * file is written atomically.
   */
  class MembraneWriter : public Resumable
  {
  public:
    /** Files go to @p folder, named @p basename_NNNN.vtu and
     * @p basename.pvd. */
    MembraneWriter(const std::string &folder, const std::string &basename);

    /** Writes one output at @p time and rewrites the collection. */
    void
    write(double                                         time,
          const ShellMesh                               &mesh,
          const std::vector<ElasticForce::ElementState> &states);

    /** Puts the state into @p checkpoint (entries named "membrane_writer.*").
     */
    void
    save(Checkpoint &checkpoint) const override;

    /** Restores the state saved by save(); throws if it does not fit. */
    void
    load(const Checkpoint &checkpoint) override;

  private:
    /** The file name of output number @p n. */
    std::string
    file_name(std::size_t n) const;

    /** Rewrites the PVD collection of the outputs written. */
    void
    write_collection() const;

    std::string                                 folder;
    std::string                                 basename;
    std::vector<std::pair<double, std::string>> written;
  };
} // namespace Capsule

#endif
