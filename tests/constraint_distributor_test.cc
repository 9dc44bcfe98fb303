// ConstraintDistributor against deal.II's AffineConstraints::distribute on
// a box with hanging nodes and periodic faces (RefinedBox), with
// inhomogeneous lines on one wall besides: the same vector to round-off,
// again after the values changed (the import made once is reused), and on
// 2 ranks with constrained rows whose entries another rank owns.
#include <capsule/fluid/constraint_distributor.h>

#include <deal.II/dofs/dof_tools.h>

#include <gtest/gtest.h>

#include <cmath>

#include "refined_box.h"

using namespace Capsule;
using namespace dealii;

namespace
{
  double
  field(const Point<3> &p, const double phase)
  {
    return std::sin(p[0] + phase) * std::cos(2 * p[1]) + p[2];
  }
} // namespace

TEST(ConstraintDistributor, MatchesAffineConstraintsDistribute)
{
  const CapsuleTest::RefinedBox box(2, {{true, false, true}});
  ASSERT_GT(box.n_hanging(), 0u);

  // The box's constraints and inhomogeneous lines u = 1 + x on the wall
  // y = 0.
  AffineConstraints<double> constraints(box.relevant);
  for (const auto dof :
       DoFTools::extract_boundary_dofs(box.dofs, ComponentMask(), {2}))
    if (!box.constraints.is_constrained(dof))
      {
        constraints.add_line(dof);
        constraints.set_inhomogeneity(dof, 1. + box.points.at(dof)[0]);
      }
  constraints.merge(box.constraints,
                    AffineConstraints<double>::left_object_wins);
  constraints.close();

  // Owned constrained rows with an entry another rank owns: the import's
  // work, which must occur on two ranks.
  const IndexSet &owned    = box.dofs.locally_owned_dofs();
  unsigned int    n_remote = 0, n_rows = 0;
  for (const auto &line : constraints.get_lines())
    if (owned.is_element(line.index))
      {
        ++n_rows;
        for (const auto &entry : line.entries)
          if (!owned.is_element(entry.first))
            ++n_remote;
      }
  ASSERT_GT(Utilities::MPI::sum(n_rows, MPI_COMM_WORLD), 100u);
  if (Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
    {
      ASSERT_GT(Utilities::MPI::sum(n_remote, MPI_COMM_WORLD), 0u);
    }

  ConstraintDistributor distributor;
  for (const double phase : {0., 0.7})
    {
      // Arbitrary values on the constrained rows, which distribute()
      // replaces.
      auto ours =
        box.interpolate([&](const Point<3> &p) { return field(p, phase); });
      for (const auto &line : constraints.get_lines())
        if (owned.is_element(line.index))
          ours[line.index] = 1e3;
      ours.compress(VectorOperation::insert);
      auto reference = ours;
      if (phase == 0.)
        distributor.reinit(constraints, ours);
      distributor.distribute(ours);
      constraints.distribute(reference);

      double difference = 0, least_change = 1e300;
      for (const auto dof : owned)
        {
          difference =
            std::max(difference, std::abs(ours[dof] - reference[dof]));
          if (constraints.is_constrained(dof))
            least_change = std::min(least_change, std::abs(ours[dof] - 1e3));
        }
      EXPECT_LT(Utilities::MPI::max(difference, MPI_COMM_WORLD), 1e-13)
        << "phase " << phase;
      // Not vacuous: every constrained row was set.
      EXPECT_GT(Utilities::MPI::min(least_change, MPI_COMM_WORLD), 900.);
    }
}
