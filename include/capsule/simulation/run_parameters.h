#ifndef capsule_simulation_run_parameters_h
#define capsule_simulation_run_parameters_h

#include <capsule/fluid/fluid_parameters.h>
#include <capsule/membrane/membrane_parameters.h>
#include <capsule/simulation/front_tracking_parameters.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace Capsule
{
  /**
   * All parameters of one run: the top-level entries (what to run, where to
   * write) and one struct per module. declare_parameters() builds the
   * complete, documented file that --print-parameters writes.
   */
  struct RunParameters
  {
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Reads every section; throws InputError on conditions between
     * entries. */
    void
    parse_parameters(dealii::ParameterHandler &prm);

    /** "capsule in flow": the front-tracking simulation; "membrane
     * demonstration": a prescribed deformation of the capsule, no fluid;
     * "fluid only": the fluid solver on the imposed flow. */
    std::string problem = "capsule in flow";
    /** Folder for every output file; created if missing. */
    std::string output_folder = "results";
    /** Write ParaView files of the membrane (membrane demonstration). */
    bool write_vtu = true;
    /** Steps between progress lines and CSV rows. */
    unsigned int log_every = 100;

    MembraneParameters      membrane;
    FluidParameters         fluid;
    FrontTrackingParameters front_tracking;

    /** Subsection "Prescribed deformation". */
    struct PrescribedDeformation
    {
      /** "simple shear" (x += a y), "planar extension" (x *= e^a, y *=
       * e^-a) or "uniaxial" (x *= 1 + a). */
      std::string         map = "simple shear";
      std::vector<double> amplitudes;
    } deformation;
  };
} // namespace Capsule

#endif
