#include <capsule/simulation/front_tracking_coupling.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace Capsule
{
  namespace
  {
    /** The spacing the contact range counts in: the finest one. */
    double
    contact_spacing(const FluidParameters &f)
    {
      const auto h = f.spacing();
      return std::min({h[0], h[1], h[2]});
    }



    std::vector<std::unique_ptr<ConstitutiveLaw>>
    created_laws(const std::vector<MembraneParameters> &membranes)
    {
      std::vector<std::unique_ptr<ConstitutiveLaw>> laws;
      for (const MembraneParameters &m : membranes)
        laws.push_back(ConstitutiveLaw::create(m));
      return laws;
    }



    std::vector<const ConstitutiveLaw *>
    pointers(const std::vector<std::unique_ptr<ConstitutiveLaw>> &laws)
    {
      std::vector<const ConstitutiveLaw *> result;
      for (const auto &law : laws)
        result.push_back(law.get());
      return result;
    }



    /** The contact springs' modulus: the stiffest capsule's. */
    double
    largest_modulus(const std::vector<std::unique_ptr<ConstitutiveLaw>> &laws)
    {
      double modulus = 0;
      for (const auto &law : laws)
        modulus = std::max(modulus, law->modulus());
      return modulus;
    }
  } // namespace



  FrontTrackingCoupling::FrontTrackingCoupling(
    const RunParameters                   &parameters,
    const std::vector<MembraneParameters> &membranes,
    const ShellMesh                       &mesh,
    FluidSolver                           &fluid,
    const Kernel                          &kernel)
    : parameters(parameters)
    , mesh(mesh)
    , laws(created_laws(membranes))
    , elastic(mesh, pointers(laws), parameters.membrane.force_area)
    , bending(BendingForce::create(parameters.membrane, mesh))
    , contact(
        parameters.capsules.contact_strength > 0. ?
          std::make_unique<ContactForce>(mesh,
                                         parameters.capsules.contact_strength *
                                           largest_modulus(laws),
                                         parameters.capsules.contact_range *
                                           contact_spacing(parameters.fluid),
                                         contact_box(parameters, kernel)) :
          nullptr)
    , material(parameters.fluid.viscosity,
               parameters.fluid.density(),
               parameters.front_tracking.viscosity_ratio,
               parameters.front_tracking.density_ratio)
    , coupling(fluid.make_coupling(kernel))
    , advection(parameters.front_tracking.node_advection)
    , partition(mesh, fluid.get_communicator())
  {
    // The indicator serves the viscosity field and the fluid output.
    if (parameters.front_tracking.has_material_contrast() ||
        parameters.front_tracking.fluid_output_interval > 0.)
      indicator_function = coupling->make_indicator();
    coupling->update(mesh.current_positions, true);
  }



  void
  FrontTrackingCoupling::compute_force()
  {
    // This rank's capsules; bending is cheap and computed for every node.
    elastic.compute(mesh.current_positions,
                    forces,
                    partition.owned_triangles());
    if (bending)
      bending->add_force(mesh.current_positions, forces);
    if (contact)
      contact->add_force(mesh.current_positions,
                         forces,
                         partition.owned_nodes());
    partition.share(forces);
    // After share(): every rank sees the same forces and throws alike.
    if (!forces.allFinite())
      throw std::runtime_error(
        "the membrane force is not finite (NaN or Inf): the membrane "
        "has become unstable; try a smaller time step.");
  }



  void
  FrontTrackingCoupling::spread_force(const bool for_material)
  {
    coupling->update(mesh.current_positions, for_material);
    coupling->spread(forces);
  }



  bool
  FrontTrackingCoupling::material_due(const unsigned int step) const
  {
    return parameters.front_tracking.has_material_contrast() &&
           step % parameters.front_tracking.indicator_interval == 0;
  }



  void
  FrontTrackingCoupling::update_material()
  {
    indicator_function->compute(mesh);
    indicator_function->set_material(material);
  }



  bool
  FrontTrackingCoupling::interpolate_velocity()
  {
    coupling->interpolate(node_velocity, partition.owned_nodes());
    partition.share(node_velocity);
    return node_velocity.allFinite();
  }



  void
  FrontTrackingCoupling::advance(Eigen::Matrix3Xd &positions,
                                 const double      time_step)
  {
    force_positions = positions;
    advection.advance(positions,
                      node_velocity,
                      time_step,
                      partition.owned_nodes());
    partition.share(positions);
  }



  Eigen::Matrix3d
  FrontTrackingCoupling::stress_moment() const
  {
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
    if (force_positions.cols() == 0)
      return moment;
    const Eigen::Matrix3Xd &x = force_positions;
    for (unsigned int k = 0; k < mesh.n_components(); ++k)
      {
        const auto [begin, end] = mesh.component_nodes(k);
        const Eigen::Vector3d centre =
          x.middleCols(begin, end - begin).rowwise().mean();
        for (unsigned int i = begin; i < end; ++i)
          moment -= (x.col(i) - centre) * forces.col(i).transpose();
      }
    const double lambda = parameters.front_tracking.viscosity_ratio;
    if (lambda != 1.)
      {
        // oint u n^T dA, u linear on each flat triangle: its mean times
        // the area vector. The interior's extra stress integrates to
        // mu (lambda - 1) oint (u n^T + n u^T) dA, the symmetric part of
        // twice this.
        Eigen::Matrix3d flux = Eigen::Matrix3d::Zero();
        for (const auto &t : mesh.triangles())
          {
            const Eigen::Vector3d area_vector =
              0.5 *
              (x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0]));
            flux += ((node_velocity.col(t[0]) + node_velocity.col(t[1]) +
                      node_velocity.col(t[2])) /
                     3.) *
                    area_vector.transpose();
          }
        moment += 2. * parameters.fluid.viscosity * (lambda - 1.) * flux;
      }
    return moment;
  }



  std::unique_ptr<FluidOutput>
  FrontTrackingCoupling::make_output(const std::string &folder,
                                     const std::string &file_base) const
  {
    return coupling->make_output(folder, file_base);
  }



  void
  FrontTrackingCoupling::compute_indicator()
  {
    coupling->update(mesh.current_positions, true);
    indicator_function->compute(mesh);
  }



  const ElasticForce &
  FrontTrackingCoupling::elastic_force() const
  {
    return elastic;
  }



  const BendingForce *
  FrontTrackingCoupling::bending_force() const
  {
    return bending.get();
  }



  const ContactForce *
  FrontTrackingCoupling::contact_force() const
  {
    return contact.get();
  }



  ContactForce::Box
  FrontTrackingCoupling::contact_box(const RunParameters &parameters,
                                     const Kernel        &kernel)
  {
    const FluidParameters &f = parameters.fluid;
    ContactForce::Box      box;
    box.extent   = f.extent;
    box.periodic = f.periodic();
    const auto h = f.spacing();
    for (unsigned int d = 0; d < 3; ++d)
      {
        box.lower[d] = -0.5 * f.extent[d];
        // MarkerCoupling refuses a node nearer a wall than this.
        box.wall_clearance[d] = kernel.support() * h[d];
      }
    return box;
  }



  void
  FrontTrackingCoupling::save(Checkpoint &checkpoint) const
  {
    advection.save(checkpoint);
  }



  void
  FrontTrackingCoupling::load(const Checkpoint &checkpoint)
  {
    advection.load(checkpoint);
  }
} // namespace Capsule
