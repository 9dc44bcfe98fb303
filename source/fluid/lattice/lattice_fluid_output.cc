#include <capsule/fluid/lattice/lattice_capsule_indicator.h>
#include <capsule/fluid/lattice/lattice_fluid_solver.h>
#include <capsule/fluid/lattice/lattice_fluid_output.h>

#include <deal.II/base/mpi.h>

namespace Capsule
{
  LatticeFluidOutput::LatticeFluidOutput(
    const LatticeFluidSolver      &fluid,
    const LatticeCapsuleIndicator *indicator,
    const std::string             &folder,
    const std::string             &file_base)
    : fluid(fluid)
    , indicator(indicator)
    , root(dealii::Utilities::MPI::this_mpi_process(fluid.get_communicator()) ==
           0)
    , writer(folder,
             file_base,
             fluid.layout(),
             fluid.grid().lower_corner(),
             fluid.cell_layout())
  {}



  void
  LatticeFluidOutput::write()
  {
    if (!root)
      return;
    const auto fields = fluid.output_fields();
    writer.write(fluid.time(),
                 fields.velocity,
                 fields.pressure,
                 fields.viscosity,
                 indicator->values(),
                 fields.cell_pressure,
                 fields.cell_divergence);
  }



  void
  LatticeFluidOutput::save(Checkpoint &checkpoint) const
  {
    writer.save(checkpoint);
  }



  void
  LatticeFluidOutput::load(const Checkpoint &checkpoint)
  {
    if (root)
      writer.load(checkpoint);
  }
} // namespace Capsule
