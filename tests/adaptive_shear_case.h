// The small shear case the adaptive-mesh tests share, on the adaptive mesh
// and on the uniform Q1 grid of its finest spacing.
#ifndef capsule_tests_adaptive_shear_case_h
#define capsule_tests_adaptive_shear_case_h

#include <capsule/simulation/run_parameters.h>

#include <filesystem>
#include <string>

#include "scratch_folder.h"

namespace CapsuleTest
{
  /** NH epsilon = 0.2 in shear, 642 nodes, box 8 x 8 x 4, gamma_dot dt =
   * 4e-3, finite element pressure and viscous solve; @p adaptive: 8 x 8 x
   * 4 coarse cells of 1, two levels in the band (finest h = 0.25), margin
   * 1 so that the capsule's top re-meshes every 0.25 of strain; else the
   * collocated 32 x 32 x 16 grid. Output under the temporary folder
   * @p folder. */
  inline Capsule::RunParameters
  adaptive_shear_case(const bool adaptive, const std::string &folder)
  {
    Capsule::RunParameters p;
    p.output_folder                 = CapsuleTest::scratch_folder(folder);
    p.membrane.icosphere_level      = 3;
    p.membrane.capillary_number     = 0.2;
    p.fluid.imposed_flow            = "simple shear";
    p.fluid.extent                  = {{8., 8., 4.}};
    p.fluid.time_step               = 4e-3;
    p.fluid.viscous_solver          = "implicit finite element";
    p.fluid.pressure_solver         = "finite element";
    p.front_tracking.kernel         = "cosine";
    p.front_tracking.node_advection = "Adams-Bashforth 2";
    if (adaptive)
      {
        p.fluid.grid_arrangement = "adaptive";
        p.fluid.n_cells          = {{8, 8, 4}};
        p.fluid.finest_level     = 2;
        p.fluid.band_margin      = 1;
      }
    else
      p.fluid.n_cells = {{32, 32, 16}};
    return p;
  }
} // namespace CapsuleTest

#endif
