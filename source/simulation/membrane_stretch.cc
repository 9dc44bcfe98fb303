#include <capsule/base/atomic_output_file.h>
#include <capsule/membrane/bending_force.h>
#include <capsule/membrane/constitutive_law.h>
#include <capsule/membrane/elastic_force.h>
#include <capsule/membrane/membrane_relaxation.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>
#include <capsule/simulation/membrane_stretch.h>
#include <capsule/simulation/membrane_writer.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <iomanip>

namespace Capsule
{
  namespace
  {
    /** A third of the reference area of the triangles around each node. */
    Eigen::VectorXd
    nodal_areas(const ShellMesh &mesh)
    {
      const Eigen::Matrix3Xd &x = mesh.reference_positions();
      Eigen::VectorXd         a = Eigen::VectorXd::Zero(mesh.n_nodes());
      for (const auto &t : mesh.triangles())
        {
          const double third = (x.col(t[1]) - x.col(t[0]))
                                 .cross(x.col(t[2]) - x.col(t[0]))
                                 .norm() /
                               6.;
          for (const unsigned int n : t)
            a[n] += third;
        }
      return a;
    }

    /**
     * Unit loads on the nodes within @p radius of the extreme reference
     * points in x, weighted by nodal area so that each patch sums to 1,
     * pointing away from each other along the line through the two patch
     * centroids: the pair is then free of torque on any mesh. The nodes
     * of each patch go to @p patches.
     */
    Eigen::Matrix3Xd
    patch_loads(const ShellMesh                        &mesh,
                const double                            radius,
                std::vector<std::vector<unsigned int>> &patches)
    {
      patches.assign(2, {});
      const Eigen::Matrix3Xd &x       = mesh.reference_positions();
      const Eigen::VectorXd   a       = nodal_areas(mesh);
      Eigen::Matrix3Xd        weights = Eigen::Matrix3Xd::Zero(3, x.cols());
      Eigen::Vector3d         centroid[2];
      for (const int side : {0, 1})
        {
          Eigen::Index tip;
          ((side == 0 ? 1. : -1.) * x.row(0)).maxCoeff(&tip);
          double patch_area = 0;
          centroid[side].setZero();
          for (int i = 0; i < x.cols(); ++i)
            if ((x.col(i) - x.col(tip)).norm() <= radius)
              {
                patch_area += a[i];
                centroid[side] += a[i] * x.col(i);
                weights(side, i) = a[i];
                patches[side].push_back(i);
              }
          centroid[side] /= patch_area;
          weights.row(side) /= patch_area;
        }
      const Eigen::Vector3d axis = (centroid[0] - centroid[1]).normalized();
      return axis * (weights.row(0) - weights.row(1));
    }
  } // namespace



  MembraneStretch::MembraneStretch(const RunParameters &parameters)
    : parameters(parameters)
  {}



  RunOutcome
  MembraneStretch::run(std::ostream &log)
  {
    const bool writer_rank =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const auto  &stretch = parameters.stretch;
    ShellMesh    mesh    = ShellMeshFactory::create(parameters.membrane);
    const auto   law     = ConstitutiveLaw::create(parameters.membrane);
    const auto   bending = BendingForce::create(parameters.membrane, mesh);
    ElasticForce elastic(mesh, *law);
    MembraneRelaxation relaxation(mesh, elastic, bending.get());
    const double       R = parameters.membrane.radius;
    const double       G = law->modulus();
    std::vector<std::vector<unsigned int>> patches;
    const Eigen::Matrix3Xd                 unit =
      patch_loads(mesh, 0.5 * stretch.contact_diameter * R, patches);
    if (stretch.bonded_contact)
      relaxation.set_rigid_groups(patches);
    const double mean_area = nodal_areas(mesh).mean();
    const int    loaded    = (unit.row(0).array() != 0.).count();

    const ShapeDiagnostics reference(mesh, mesh.reference_positions());
    log << "Membrane: " << mesh.n_nodes() << " nodes, law " << law->name()
        << (!bending ? "" :
            parameters.membrane.preferred_curvature ==
                PreferredCurvature::reference_shape ?
                       ", with bending about the reference shape" :
                       ", with bending")
        << "; " << loaded << " nodes carry the loads (contact diameter "
        << stretch.contact_diameter << " R"
        << (stretch.bonded_contact ? ", bonded: each patch rigid" : "") << ")\n"
        << "   F/(G_s R)    D_A/R    D_T/R   thick/R    V/V0    A/A0  "
           "iterations\n";

    MembraneWriter writer(parameters.output_folder, "stretch");
    std::vector<ElasticForce::ElementState> states;
    rows.clear();
    Eigen::Matrix3Xd x = mesh.reference_positions();
    for (const double F : stretch.forces)
      {
        const Eigen::Matrix3Xd loads = F * G * R * unit;
        // FIRE is stable below 2/sqrt(lambda_max); the margin covers the
        // stiffening under way from the state it is estimated at.
        const double max_step =
          0.5 / std::sqrt(relaxation.largest_stiffness(x));
        const auto result =
          relaxation.minimize(x,
                              loads,
                              max_step,
                              stretch.keep_volume,
                              stretch.tolerance * G / R * mean_area,
                              stretch.max_iterations);
        mesh.current_positions = x;
        const ShapeDiagnostics shape(mesh, x);
        Row                    row;
        row.force        = F;
        row.axial        = (x.row(0).maxCoeff() - x.row(0).minCoeff()) / R;
        row.transverse   = (x.row(1).maxCoeff() - x.row(1).minCoeff()) / R;
        row.thickness    = (x.row(2).maxCoeff() - x.row(2).minCoeff()) / R;
        row.volume_ratio = shape.volume / reference.volume;
        row.area_ratio   = shape.area / reference.area;
        row.pressure     = result.pressure / (G / R);
        row.residual     = result.residual / (G / R * mean_area);
        row.iterations   = result.steps;

        char line[160];
        std::snprintf(line,
                      sizeof(line),
                      "%12.4f %8.4f %8.4f %9.4f %8.5f %7.4f %10u\n",
                      F,
                      row.axial,
                      row.transverse,
                      row.thickness,
                      row.volume_ratio,
                      row.area_ratio,
                      row.iterations);
        log << line << std::flush;
        if (result.residual >= stretch.tolerance * G / R * mean_area)
          {
            log << "The relaxation at F = " << F << " G_s R stopped at "
                << "'Maximum iterations' = " << stretch.max_iterations
                << " with the residual " << row.residual
                << " G_s/R above 'Tolerance' = " << stretch.tolerance
                << "; stretch.csv holds the forces before it.\n";
            if (writer_rank)
              write_table();
            return RunOutcome::failed;
          }
        rows.push_back(row);
        if (writer_rank)
          {
            if (parameters.write_vtu)
              {
                elastic.element_states(x, states);
                writer.write(F, mesh, states);
              }
            write_table();
          }
      }
    return RunOutcome::finished;
  }



  void
  MembraneStretch::write_table() const
  {
    AtomicOutputFile csv(parameters.output_folder + "/stretch.csv");
    std::ostream    &out = csv.stream();
    out << "F/(G_s R),D_A/R,D_T/R,thickness/R,V/V0,A/A0,pressure/(G_s/R),"
           "residual/(G_s/R),iterations\n"
        << std::setprecision(10);
    for (const Row &r : rows)
      out << r.force << ',' << r.axial << ',' << r.transverse << ','
          << r.thickness << ',' << r.volume_ratio << ',' << r.area_ratio << ','
          << r.pressure << ',' << r.residual << ',' << r.iterations << '\n';
    csv.commit();
  }



  const std::vector<MembraneStretch::Row> &
  MembraneStretch::results() const
  {
    return rows;
  }
} // namespace Capsule
