#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/membrane/bending_force.h>
#include <capsule/membrane/cotangent_bending.h>
#include <capsule/membrane/fitted_bending.h>
#include <capsule/membrane/juelicher_bending.h>
#include <capsule/membrane/membrane_parameters.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace Capsule
{
  BendingForce::BendingForce(const ShellMesh &mesh,
                             const double     kappa,
                             const double     c0)
    : mesh(mesh)
    , integrated(mesh.n_nodes())
    , area(mesh.n_nodes())
    , dQ(mesh.n_nodes())
    , dA(mesh.n_nodes())
    , kappa(kappa)
    , c0(mesh.n_nodes(), c0)
  {
    // Each edge once, from the triangle that runs it i -> j; the other
    // triangle runs it j -> i. The mesh is closed and oriented (validated).
    std::map<std::pair<unsigned int, unsigned int>, unsigned int> opposite;
    for (const auto &t : mesh.triangles())
      for (unsigned int c = 0; c < 3; ++c)
        opposite[{t[c], t[(c + 1) % 3]}] = t[(c + 2) % 3];
    for (const auto &[ij, k] : opposite)
      if (ij.first < ij.second)
        edges.push_back(
          {ij.first, ij.second, k, opposite.at({ij.second, ij.first})});
  }



  double
  BendingForce::evaluate(const Eigen::Matrix3Xd &positions,
                         const bool              with_adjoints)
  {
    std::fill(integrated.begin(), integrated.end(), 0.);
    std::fill(area.begin(), area.end(), 0.);
    accumulate(positions);
    double total = 0;
    for (unsigned int n = 0; n < area.size(); ++n)
      {
        const double twice_h = integrated[n] / (2. * area[n]);
        const double excess  = twice_h - c0[n];
        total += 0.5 * kappa * area[n] * excess * excess;
        if (with_adjoints)
          {
            // E_n = kappa/2 A (Q/(2A) - c0)^2: dE/dQ = kappa (2H - c0)/2,
            // dE/dA = -kappa/2 (2H - c0)(2H + c0).
            dQ[n] = 0.5 * kappa * excess;
            dA[n] = -0.5 * kappa * excess * (twice_h + c0[n]);
          }
      }
    return total;
  }



  double
  BendingForce::add_force(const Eigen::Matrix3Xd &positions,
                          Eigen::Matrix3Xd       &forces)
  {
    const double total = evaluate(positions, true);
    add_nodal_force(positions, forces);
    return total;
  }



  double
  BendingForce::energy(const Eigen::Matrix3Xd &positions)
  {
    return evaluate(positions, false);
  }



  void
  BendingForce::curvature(const Eigen::Matrix3Xd &positions,
                          std::vector<double>    &mean_curvature,
                          std::vector<double>    &nodal_area)
  {
    evaluate(positions, false);
    mean_curvature.resize(area.size());
    for (unsigned int n = 0; n < area.size(); ++n)
      mean_curvature[n] = integrated[n] / (4. * area[n]);
    nodal_area = area;
  }



  void
  BendingForce::prefer_curvature_of(const Eigen::Matrix3Xd &shape)
  {
    evaluate(shape, false);
    for (unsigned int n = 0; n < area.size(); ++n)
      c0[n] = integrated[n] / (2. * area[n]);
  }



  std::unique_ptr<BendingForce>
  BendingForce::create(const MembraneParameters &parameters,
                       const ShellMesh          &mesh)
  {
    if (parameters.bending_modulus == 0.)
      return nullptr;
    const double R = parameters.radius;
    const double kappa =
      parameters.bending_modulus * parameters.modulus() * R * R;
    const double                  c0 = parameters.spontaneous_curvature / R;
    std::unique_ptr<BendingForce> scheme;
    switch (parameters.bending_model)
      {
        case BendingModel::juelicher:
          scheme = std::make_unique<JuelicherBending>(mesh, kappa, c0);
          break;
        case BendingModel::cotangent:
          scheme = std::make_unique<CotangentBending>(mesh, kappa, c0);
          break;
        case BendingModel::fitted:
          try
            {
              return std::make_unique<FittedBending>(mesh, kappa, c0);
            }
          catch (const std::invalid_argument &e)
            {
              throw InputError(
                ParameterReader::entry_error("Membrane",
                                             "Bending model",
                                             "is fitted, but " +
                                               std::string(e.what())));
            }
      }
    if (!scheme)
      throw std::logic_error("BendingForce::create: no scheme for <" +
                             parameters.bending_model.name() + ">.");
    if (parameters.preferred_curvature == PreferredCurvature::reference_shape)
      scheme->prefer_curvature_of(mesh.reference_positions());
    return scheme;
  }
} // namespace Capsule
