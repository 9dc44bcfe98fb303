#include <capsule/fluid/constraint_distributor.h>

#include <Epetra_Import.h>
#include <Epetra_Map.h>
#include <Epetra_Vector.h>

#include <map>

namespace Capsule
{
  using namespace dealii;
  using GlobalIndex = TrilinosWrappers::types::int_type;

  ConstraintDistributor::ConstraintDistributor() = default;



  ConstraintDistributor::~ConstraintDistributor() = default;



  void
  ConstraintDistributor::reinit(const AffineConstraints<double> &constraints,
                                const Vector                    &layout)
  {
    const Epetra_BlockMap &map = layout.trilinos_partitioner();
    n_owned                    = map.NumMyElements();
    rows.clear();
    inhomogeneities.clear();
    row_start.assign(1, 0);
    columns.clear();
    weights.clear();
    // Ghost columns numbered in order of first appearance.
    std::map<GlobalIndex, unsigned int> ghost_column;
    std::vector<GlobalIndex>            ghost_indices;
    for (const auto &line : constraints.get_lines())
      {
        const int row = map.LID(static_cast<GlobalIndex>(line.index));
        if (row < 0)
          continue;
        rows.push_back(row);
        inhomogeneities.push_back(line.inhomogeneity);
        for (const auto &[index, weight] : line.entries)
          {
            const GlobalIndex global = static_cast<GlobalIndex>(index);
            const int         local  = map.LID(global);
            if (local >= 0)
              columns.push_back(local);
            else
              {
                const auto [it, added] =
                  ghost_column.emplace(global, ghost_indices.size());
                if (added)
                  ghost_indices.push_back(global);
                columns.push_back(n_owned + it->second);
              }
            weights.push_back(weight);
          }
        row_start.push_back(columns.size());
      }
    const Epetra_Map ghost_map(-1,
                               static_cast<int>(ghost_indices.size()),
                               ghost_indices.data(),
                               0,
                               map.Comm());
    ghosts = std::make_unique<Epetra_Vector>(ghost_map);
    import = std::make_unique<Epetra_Import>(ghost_map, map);
  }



  void
  ConstraintDistributor::distribute(Vector &vector) const
  {
    Assert(import != nullptr, ExcMessage("reinit() was not called"));
    Assert(vector.trilinos_partitioner().SameAs(import->SourceMap()),
           ExcMessage("the vector's layout is not the one of reinit()"));
    Epetra_FEVector &values = vector.trilinos_vector();
    const int        ierr   = ghosts->Import(values, *import, Insert);
    AssertThrow(ierr == 0, ExcTrilinosError(ierr));
    double       *owned = values[0];
    const double *ghost = ghosts->Values();
    // The entries are unconstrained (closed constraints), so the rows can
    // be set in any order.
    for (unsigned int r = 0; r < rows.size(); ++r)
      {
        double value = inhomogeneities[r];
        for (unsigned int e = row_start[r]; e < row_start[r + 1]; ++e)
          value +=
            weights[e] * (columns[e] < n_owned ? owned[columns[e]] :
                                                 ghost[columns[e] - n_owned]);
        owned[rows[r]] = value;
      }
  }
} // namespace Capsule
