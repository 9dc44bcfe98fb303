#ifndef capsule_fluid_discretization_h
#define capsule_fluid_discretization_h

#include <capsule/fluid/fluid_parameters.h>

#include <deal.II/base/mpi.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace dealii
{
  class TimerOutput;
}

namespace Capsule
{
  class FluidSolver;

  /**
   * One discretization of the fluid, the value of 'Grid arrangement': its
   * name and description, its own entries and their checks, and the
   * factory of its FluidSolver. The solver makes the coupling of its kind
   * (FluidSolver::make_coupling()), which makes the indicator and the
   * output of the same kind, so the arrangement is chosen here and
   * nowhere else. Each arrangement registers one instance from its own
   * folder with CAPSULE_REGISTER_DISCRETIZATION (ASPECT's plugin pattern);
   * a new one is a new folder and that line (doc/architecture.md).
   */
  class Discretization
  {
  public:
    virtual ~Discretization() = default;

    /** Its value of 'Grid arrangement'. */
    virtual std::string
    name() const = 0;

    /** What it is and what it needs, for the entry's documentation. */
    virtual std::string
    description() const = 0;

    /** Declares this arrangement's own entries, bound to @p parameters;
     * called in subsection Fluid (its own subsection is its to enter). */
    virtual void
    add_parameters(dealii::ParameterHandler &prm,
                   FluidParameters          &parameters) const;

    /** Refuses (InputError naming the entry) Fluid entries this
     * arrangement cannot take; called when it is the chosen one. */
    virtual void
    check(const FluidParameters &parameters) const;

    /** Whether it solves 'Flow regime = Stokes'. */
    virtual bool
    solves_stokes() const;

    /** Whether the mesh follows the membrane (then a run without one, and
     * a density ratio, are refused). */
    virtual bool
    follows_membrane() const;

    /** Cells per direction at the finest spacing, the lattice the
     * kernel sees: 'Cells' unless the mesh refines them. */
    virtual std::array<unsigned int, 3>
    finest_cells(const FluidParameters &parameters) const;

    /** The solver for @p parameters (checked); @p kernel_support: half
     * width in finest cells of the coupling's kernel, the band a mesh
     * that follows the membrane must resolve around each node; sections
     * timed into @p timer (FluidSolver's constructor). */
    virtual std::unique_ptr<FluidSolver>
    create(MPI_Comm               communicator,
           const FluidParameters &parameters,
           unsigned int           kernel_support,
           dealii::TimerOutput   *timer) const = 0;

    /** The registered arrangement called @p name; InputError naming
     * 'Grid arrangement' and the registered names if there is none. */
    static const Discretization &
    named(const std::string &name);

    /** The registered names, separated by '|' (Patterns::Selection). */
    static std::string
    selection();

    /** Every registered arrangement, by name. */
    static std::vector<const Discretization *>
    all();

    /** Adds @p discretization to the registry (at static initialization,
     * through CAPSULE_REGISTER_DISCRETIZATION); returns true. */
    static bool
    add(std::unique_ptr<Discretization> discretization);

  protected:
    /** Throws InputError: entry @p entry of Fluid is @p value, which this
     * arrangement cannot take; it needs @p required because @p why. */
    void
    refuse(const std::string &entry,
           const std::string &value,
           const std::string &required,
           const std::string &why) const;
  };
} // namespace Capsule

/** Registers @p classname, a Discretization with a default constructor,
 * from its own source file. */
#define CAPSULE_REGISTER_DISCRETIZATION(classname)                   \
  namespace                                                          \
  {                                                                  \
    [[maybe_unused]] const bool classname##_registered =             \
      ::Capsule::Discretization::add(std::make_unique<classname>()); \
  }

#endif
