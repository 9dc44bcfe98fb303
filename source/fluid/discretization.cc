#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/fluid/discretization.h>
#include <capsule/fluid/fluid_solver.h>

#include <map>
#include <stdexcept>

namespace Capsule
{
  namespace
  {
    /** The registry, built on first use (so at any point of static
     * initialization), ordered by name. */
    std::map<std::string, std::unique_ptr<Discretization>> &
    registry()
    {
      static std::map<std::string, std::unique_ptr<Discretization>> r;
      return r;
    }
  } // namespace



  bool
  Discretization::add(std::unique_ptr<Discretization> discretization)
  {
    const std::string name = discretization->name();
    if (!registry().emplace(name, std::move(discretization)).second)
      throw std::logic_error("two discretizations register the name <" + name +
                             ">");
    return true;
  }



  const Discretization &
  Discretization::named(const std::string &name)
  {
    const auto d = registry().find(name);
    if (d == registry().end())
      throw InputError(
        ParameterReader::entry_error("Fluid",
                                     "Grid arrangement",
                                     "is <" + name +
                                       ">, not one of: " + selection() + "."));
    return *d->second;
  }



  std::string
  Discretization::selection()
  {
    std::string names;
    for (const auto &entry : registry())
      names += (names.empty() ? "" : "|") + entry.first;
    return names;
  }



  std::vector<const Discretization *>
  Discretization::all()
  {
    std::vector<const Discretization *> list;
    for (const auto &entry : registry())
      list.push_back(entry.second.get());
    return list;
  }



  void
  Discretization::add_parameters(dealii::ParameterHandler &,
                                 FluidParameters &) const
  {}



  void
  Discretization::check(const FluidParameters &) const
  {}



  bool
  Discretization::solves_stokes() const
  {
    return false;
  }



  bool
  Discretization::follows_membrane() const
  {
    return false;
  }



  std::array<unsigned int, 3>
  Discretization::finest_cells(const FluidParameters &parameters) const
  {
    return parameters.n_cells;
  }



  void
  Discretization::refuse(const std::string &entry,
                         const std::string &value,
                         const std::string &required,
                         const std::string &why) const
  {
    throw InputError(
      ParameterReader::entry_error("Fluid",
                                   entry,
                                   "is '" + value +
                                     "'; 'Grid arrangement = " + name() +
                                     "' needs '" + required + "'" + why));
  }
} // namespace Capsule
