#ifndef capsule_fluid_lattice_vertex_projection_h
#define capsule_fluid_lattice_vertex_projection_h

#include <capsule/fluid/pressure_projection.h>

#include <memory>

namespace Capsule
{
  /** The projection of 'Pressure solver' @p solver on the vertex lattice
   * @p layout (finite element with @p fft_preconditioner: CG
   * preconditioned by the FFT inverse instead of AMG). A new pressure
   * discretization of the collocated grid is one file and one case here. */
  std::unique_ptr<PressureProjection>
  make_vertex_projection(const Option<PressureSolver> &solver,
                         const CartesianGrid          &grid,
                         const LatticeLayout          &layout,
                         double                        relative_tolerance,
                         bool fft_preconditioner = false);
} // namespace Capsule

#endif
