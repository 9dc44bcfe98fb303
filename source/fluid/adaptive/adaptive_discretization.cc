#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/fluid/adaptive/adaptive_fluid_solver.h>
#include <capsule/fluid/discretization.h>

namespace Capsule
{
  namespace
  {
    /** 'Grid arrangement = adaptive': AdaptiveFluidSolver, with its entries
     * in 'subsection Adaptive mesh'. */
    class AdaptiveDiscretization : public Discretization
    {
    public:
      std::string
      name() const override
      {
        return "adaptive";
      }

      std::string
      description() const override
      {
        return "Q1 velocity and pressure on a p4est mesh with 'Cells' as "
               "its coarse cells, refined in a band that follows the "
               "membrane (subsection 'Adaptive mesh'), re-meshed when a "
               "node has moved farther than the band's margin; it needs "
               "'Viscous solver = implicit finite element', 'Pressure "
               "solver = finite element' with AMG and 'Density ratio = 1' "
               "(doc/adaptive.md). With 'Flow regime = Stokes' it solves "
               "the steady Stokes equations with Q1-Q1 and the local "
               "pressure projection (AdaptiveStokesSolver), any walls.";
      }

      void
      add_parameters(dealii::ParameterHandler &prm,
                     FluidParameters          &p) const override
      {
        prm.enter_subsection("Adaptive mesh");
        prm.add_parameter("Finest level",
                          p.finest_level,
                          "'Grid arrangement = adaptive': refinement levels "
                          "of the band around the membrane above 'Cells'; "
                          "the kernel sees the finest spacing, extent/(Cells "
                          "2^level).",
                          dealii::Patterns::Integer(1, 6));
        prm.add_parameter("Band margin",
                          p.band_margin,
                          "'Grid arrangement = adaptive': finest cells the "
                          "band reaches beyond each node's kernel support; "
                          "the mesh is adapted again when a node has moved "
                          "that far.",
                          dealii::Patterns::Integer(1, 16));
        prm.leave_subsection();
        // Their place up to this release, still read (a note names the
        // new one).
        add_moved_entry(prm, "Finest level", 1, 6, p.finest_level, p);
        add_moved_entry(prm, "Band margin", 1, 16, p.band_margin, p);
      }

      void
      check(const FluidParameters &p) const override
      {
        if (p.stokes())
          {
            const std::array<bool, 3> periodic = p.periodic();
            if (periodic[0] && periodic[1] && periodic[2])
              throw InputError(ParameterReader::entry_error(
                "Fluid",
                "Flow regime",
                "is 'Stokes', which needs a wall to fix the velocity "
                "('Periodic directions' leaves none)."));
            return; // the projection's solvers are not used
          }
        const char *lattice = ": the other choices work on the uniform "
                              "lattice, which an adaptive mesh with hanging "
                              "nodes is not.";
        if (p.viscous_solver != ViscousSolver::implicit_finite_element)
          refuse("Viscous solver",
                 p.viscous_solver.name(),
                 "implicit finite element",
                 lattice);
        if (p.pressure_solver != PressureSolver::finite_element)
          refuse("Pressure solver",
                 p.pressure_solver.name(),
                 "finite element",
                 lattice);
        if (p.pressure_preconditioner != PressurePreconditioner::amg)
          refuse("Pressure preconditioner",
                 p.pressure_preconditioner.name(),
                 "AMG",
                 ": the FFT inverse is the uniform lattice's.");
        if (p.pressure_form != PressureForm::incremental)
          refuse("Pressure form",
                 p.pressure_form.name(),
                 "incremental",
                 ": the adaptive step carries the pressure gradient in its "
                 "predictor.");
      }

      bool
      solves_stokes() const override
      {
        return true;
      }

      bool
      follows_membrane() const override
      {
        return true;
      }

      std::array<unsigned int, 3>
      finest_cells(const FluidParameters &p) const override
      {
        const unsigned int scale = 1u << p.finest_level;
        return {
          {p.n_cells[0] * scale, p.n_cells[1] * scale, p.n_cells[2] * scale}};
      }

      std::unique_ptr<FluidSolver>
      create(MPI_Comm               communicator,
             const FluidParameters &parameters,
             const unsigned int     kernel_support,
             dealii::TimerOutput   *timer) const override
      {
        return std::make_unique<AdaptiveFluidSolver>(communicator,
                                                     parameters,
                                                     kernel_support,
                                                     timer);
      }

    private:
      /** The entry @p entry of Fluid, moved to 'Adaptive mesh': empty by
       * default; a value in [@p min, @p max] sets @p target and is noted
       * in @p p.moved_entries. */
      static void
      add_moved_entry(dealii::ParameterHandler &prm,
                      const std::string        &entry,
                      const int                 min,
                      const int                 max,
                      unsigned int             &target,
                      FluidParameters          &p)
      {
        prm.declare_entry(entry,
                          "",
                          dealii::Patterns::Anything(),
                          "Moved to subsection 'Adaptive mesh'; still read "
                          "here for this release.");
        p.moved_keys["Fluid/" + entry] = "Fluid/Adaptive mesh/" + entry;
        prm.add_action(entry, [=, &target, &p](const std::string &value) {
          if (value.empty())
            return;
          if (!dealii::Patterns::Integer(min, max).match(value))
            throw InputError(ParameterReader::entry_error(
              "Fluid",
              entry,
              "is <" + value + ">, not an integer in [" + std::to_string(min) +
                ", " + std::to_string(max) + "]."));
          target = std::stoi(value);
          p.moved_entries.push_back("'Fluid/" + entry +
                                    "' is now 'Fluid/Adaptive mesh/" + entry +
                                    "'; the old place is read for this "
                                    "release only.");
        });
      }
    };

    CAPSULE_REGISTER_DISCRETIZATION(AdaptiveDiscretization)
  } // namespace
} // namespace Capsule
