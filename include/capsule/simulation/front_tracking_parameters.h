#ifndef capsule_simulation_front_tracking_parameters_h
#define capsule_simulation_front_tracking_parameters_h

#include <capsule/coupling/kernel.h>
#include <capsule/membrane/node_advection.h>

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace Capsule
{
  /** Parameters of subsection "Front tracking": the coupling between the
   * membrane and the fluid, and the output cadence of a capsule run. */
  struct FrontTrackingParameters
  {
    /** Declares the entries of the subsection, each bound to its member
     * (ParameterHandler::add_parameter); the initial values are the
     * defaults. */
    void
    add_parameters(dealii::ParameterHandler &prm);

    Option<KernelType> kernel = KernelType::cosine;
    /** Forward Euler as the paper, or Adams-Bashforth 2. */
    Option<NodeAdvectionScheme> node_advection =
      NodeAdvectionScheme::forward_euler;
    /** lambda = mu_d / mu_c, the viscosity ratio of the inner fluid. */
    double viscosity_ratio = 1.;
    /** rho_d / rho_c, the density ratio of the inner fluid. */
    double density_ratio = 1.;
    /** Steps between updates of the indicator function and the material
     * fields (viscosity or density ratio not 1). */
    unsigned int indicator_interval = 1;

    /** Whether the inner fluid differs from the outer one. */
    bool
    has_material_contrast() const
    {
      return viscosity_ratio != 1. || density_ratio != 1.;
    }
    /** Simulated time between ParaView outputs of the membrane (0: none). */
    double vtu_interval = 0.5;
    /** Simulated time between XDMF/HDF5 outputs of the fluid (0: none). */
    double fluid_output_interval = 1.;
    /** Fraction of the run at its end over which the steady D_xy and
     * theta are averaged. */
    double averaging_window = 0.25;
  };
} // namespace Capsule

#endif
