#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/simulation/run_parameters.h>

namespace Capsule
{
  using namespace dealii;



  void
  RunParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Problem",
                      "capsule in flow",
                      Patterns::Selection(
                        "capsule in flow|membrane demonstration|fluid only"),
                      "What to run. 'capsule in flow': the front-tracking "
                      "simulation of the capsule (subsection Membrane) in "
                      "the fluid (subsection Fluid). "
                      "'membrane demonstration': the capsule "
                      "membrane under a prescribed deformation map, without "
                      "fluid (see subsection 'Prescribed deformation'). "
                      "'fluid only': the fluid of subsection 'Fluid' without "
                      "a capsule, to the end time.");
    prm.declare_entry("Output folder",
                      "results",
                      Patterns::FileName(Patterns::FileName::output),
                      "Folder for all output (created if missing). Files of "
                      "an earlier run there are replaced one by one, each "
                      "only once its new version is complete.");
    prm.declare_entry("Write VTU",
                      "true",
                      Patterns::Bool(),
                      "Membrane demonstration only: write the membrane with "
                      "per-element stretches and tensions for ParaView "
                      "(membrane_*.vtu, membrane.pvd). A capsule run uses "
                      "'Membrane output interval' in subsection 'Front "
                      "tracking'.");
    prm.declare_entry("Log every",
                      "100",
                      Patterns::Integer(1),
                      "Time steps between progress lines (and rows of the "
                      "time-series CSV).");
    MembraneParameters::declare_parameters(prm);
    FluidParameters::declare_parameters(prm);
    FrontTrackingParameters::declare_parameters(prm);

    prm.enter_subsection("Prescribed deformation");
    prm.declare_entry("Map",
                      "simple shear",
                      Patterns::Selection(
                        "simple shear|planar extension|uniaxial"),
                      "Deformation applied to the reference capsule: simple "
                      "shear x -> x + a y; planar extension x -> e^a x, y -> "
                      "e^-a y; uniaxial x -> (1 + a) x. Positions are taken "
                      "relative to the capsule centre.");
    prm.declare_entry("Amplitudes",
                      "0, 0.1, 0.2, 0.4, 0.8",
                      Patterns::List(Patterns::Double(-0.9, 5.), 1, 1000),
                      "The amplitudes a of the map (dimensionless), one "
                      "state per amplitude.");
    prm.leave_subsection();
  }



  void
  RunParameters::parse_parameters(ParameterHandler &prm)
  {
    problem       = prm.get("Problem");
    output_folder = prm.get("Output folder");
    write_vtu     = prm.get_bool("Write VTU");
    if (output_folder.empty())
      throw InputError(ParameterReader::entry_error("(top level)",
                                                    "Output folder",
                                                    "must not be empty."));
    log_every = prm.get_integer("Log every");
    membrane.parse_parameters(prm);
    fluid.parse_parameters(prm);
    front_tracking.parse_parameters(prm);

    prm.enter_subsection("Prescribed deformation");
    deformation.map        = prm.get("Map");
    deformation.amplitudes = ParameterReader::get_doubles(prm, "Amplitudes");
    prm.leave_subsection();
  }
} // namespace Capsule
