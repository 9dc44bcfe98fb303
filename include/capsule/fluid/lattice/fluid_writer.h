#ifndef capsule_fluid_lattice_fluid_writer_h
#define capsule_fluid_lattice_fluid_writer_h

#include <capsule/base/checkpoint.h>
#include <capsule/fluid/lattice_layout.h>

#include <array>
#include <string>
#include <tuple>
#include <vector>

namespace Capsule
{
  /**
   * Writes the fluid fields for ParaView as an XDMF time series over HDF5
   * files: one basename_NNNN.h5 per output with the datasets velocity
   * (n_z x n_y x n_x x 3), pressure, viscosity and, when given, indicator
   * (n_z x n_y x n_x) on all grid vertices, periodic copies included, and
   * basename.xdmf, a temporal collection of 3DCoRectMesh grids (origin and
   * spacing only: the uniform grid needs no coordinate arrays). Given the
   * cell lattice of a staggered grid, every file also holds cell_pressure
   * and divergence (n_z x n_y x n_x cells), cell data of the same mesh:
   * the pressure unknowns and the projection's divergence, where the
   * vertex pressure is an average. Open the
   * .xdmf in ParaView ("Xdmf3 Reader"). Every file is written to a
   * temporary name and renamed when complete.
   */
  class FluidWriter
  {
  public:
    FluidWriter(const std::string           &folder,
                const std::string           &basename,
                const LatticeLayout         &layout,
                const std::array<double, 3> &lower_corner,
                const LatticeLayout         *cells = nullptr);

    /** Writes one output at @p time and rewrites the collection;
     * @p indicator may be empty; @p cell_pressure and @p cell_divergence
     * are required with a cell lattice and ignored without. Throws
     * std::runtime_error if a file cannot be written. */
    void
    write(double                                    time,
          const std::array<std::vector<double>, 3> &velocity,
          const std::vector<double>                &pressure,
          const std::vector<double>                &viscosity,
          const std::vector<double>                &indicator,
          const std::vector<double>                *cell_pressure   = nullptr,
          const std::vector<double>                *cell_divergence = nullptr);

    /** Puts the state into @p checkpoint (entries named "fluid_writer.*"). */
    void
    save(Checkpoint &checkpoint) const;

    /** Restores the state saved by save(); throws if it does not fit. */
    void
    load(const Checkpoint &checkpoint);

  private:
    /** The file name of output number @p n. */
    std::string
    file_name(std::size_t n) const;

    /** Lattice field -> all vertices, z slowest, x fastest, @p
     * components per vertex, starting at @p component. */
    void
    expand(const std::vector<double> &field,
           unsigned int               components,
           unsigned int               component,
           std::vector<double>       &out) const;

    void
    write_collection() const;

    std::string           folder, basename;
    const LatticeLayout  &layout;
    const LatticeLayout  *cells;
    std::array<double, 3> origin;
    /** Vertices per direction: the stored points plus a periodic copy. */
    std::array<unsigned int, 3> n_vertices;
    std::vector<double>         vector_buffer, scalar_buffer;
    /** Per output: time, file name, whether it holds an indicator. */
    std::vector<std::tuple<double, std::string, bool>> written;
  };
} // namespace Capsule

#endif
