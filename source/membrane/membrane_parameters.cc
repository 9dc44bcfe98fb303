#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/membrane/membrane_parameters.h>

#include <filesystem>

namespace Capsule
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;



  void
  MembraneParameters::add_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Membrane");
    prm.add_parameter("Mesh",
                      mesh_source,
                      "Where the membrane mesh comes from: a generated "
                      "icosphere; the Evans-Fung biconcave red-cell shape "
                      "(the icosphere mapped onto it, its axis along z, "
                      "'Radius' its disc radius, 'Biconcave coefficients' "
                      "its shape); or a closed triangle surface read from "
                      "'Mesh file'.");
    prm.add_parameter("Icosphere level",
                      icosphere_level,
                      "Subdivision level n of the icosphere: 10*4^n+2 nodes "
                      "(n = 3: 642, 4: 2562, 5: 10242, 6: 40962); also the "
                      "level of the biconcave mesh. The paper uses n = 4 on "
                      "the 96x96x48 grid.",
                      Integer(0, 7));
    prm.add_parameter("Radius",
                      radius,
                      "Capsule radius R: the radius of the icosphere and the "
                      "length in the capillary number (the paper sets R = "
                      "1). A mesh read from a file keeps its own size.",
                      Double(1e-6));
    prm.add_parameter(
      "Biconcave coefficients",
      biconcave_coefficients,
      "With Mesh = biconcave: C0, C1, C2 of the Evans-Fung shape z = +-(R/2) "
      "sqrt(1 - r^2/R^2) (C0 + C1 r^2/R^2 + C2 r^4/R^4), r the distance from "
      "the axis (z) and R = 'Radius'. The default is Evans & Fung's (1972) "
      "average human red cell, 0.2072, 2.0026, -1.1228.",
      List(Double(), 3, 3));
    prm.add_parameter("Mesh file",
                      mesh_file,
                      "With Mesh = file: a closed, outward oriented triangle "
                      "surface in Gmsh MSH 2.2 ASCII format (gmsh -format "
                      "msh22). Its shape is the stress-free reference shape.",
                      dealii::Patterns::FileName());
    prm.add_parameter("Center",
                      center,
                      "Position of the capsule centre (the mesh is "
                      "translated so that its node mean sits here), in "
                      "units of R.",
                      List(Double(), 3, 3));
    prm.add_parameter("Rotation",
                      rotation,
                      "Angles in degrees of three rotations of the mesh "
                      "about its centre: about x, then y, then z. The "
                      "biconcave cell's symmetry axis is z before them, its "
                      "disc in the shear plane; 90, 0, 0 turns the axis to "
                      "y, across the flow, so that the cell can tumble.",
                      List(Double(-360., 360.), 3, 3));
    prm.add_parameter("Constitutive law",
                      law,
                      "Membrane law: neo-hookean (paper eq. 4), skalak (eq. "
                      "6, with area-dilatation parameter C), yeoh "
                      "(Neo-Hookean plus the cubic term C_3 (I - 3)^3 of "
                      "Mills et al. 2004's red-cell fit), or drop (an "
                      "isotropic surface tension, for comparisons with a "
                      "drop, paper Fig. 4).");
    prm.add_parameter("Capillary number",
                      capillary_number,
                      "Capillary number epsilon = mu_c R gamma_dot / G_s "
                      "(dimensionless); for the drop law Ca = mu_c R "
                      "gamma_dot / sigma. With R = gamma_dot = mu_c = 1 the "
                      "modulus G_s (or sigma) is R / epsilon.",
                      Double(1e-8));
    prm.add_parameter("Skalak C",
                      skalak_c,
                      "Area-dilatation parameter C of the Skalak law "
                      "(dimensionless, >= 0); the small-strain area modulus "
                      "is (1 + 2C) G_s. Ignored by the other laws.",
                      Double(0));
    prm.add_parameter("Yeoh C3",
                      yeoh_c3,
                      "Cubic coefficient C_3 / G_s of the Yeoh law W = G_s "
                      "[(I - 3)/2 + C_3/G_s (I - 3)^3], I = lambda_1^2 + "
                      "lambda_2^2 + 1/(lambda_1 lambda_2)^2 (dimensionless, "
                      ">= 0; the default 1/30 is Mills et al. 2004's). "
                      "Ignored by the other laws.",
                      Double(0));
    prm.add_parameter("Prestretch",
                      prestretch,
                      "Isotropic stretch lambda_0 of the initial shape "
                      "against the stress-free reference, which is the "
                      "initial mesh shrunk by 1/lambda_0 about its centre: "
                      "1 is an unstressed capsule, > 1 an inflated one with "
                      "the uniform tension tau(lambda_0, lambda_0) of its "
                      "law (e.g. the Laplace-law check). 'Radius' and 'Mesh "
                      "file' give the initial shape.",
                      Double(1., 2.));
    prm.add_parameter(
      "Force area",
      force_area,
      "Which element area weighs the nodal force: 'reference' (the default: "
      "the exact gradient of the energy sum_e A_e^0 W, W per unit reference "
      "area as the laws define it) or 'current' (that force times each "
      "triangle's area ratio lambda_1 lambda_2: the convention of front-"
      "tracking codes that weigh dW/dx by the current element area, e.g. "
      "Huet & Wachs 2023; a membrane stiffer by that ratio, for comparisons "
      "with them only; doc/validation.md).");
    prm.add_parameter(
      "Bending modulus",
      bending_modulus,
      "Reduced Helfrich bending modulus E_b = kappa / (G_s R^2) (kappa / "
      "(sigma R^2) for the drop law), >= 0: the energy (kappa/2) oint (2H - "
      "c_0)^2 dA is added to the in-plane law's. 0 (the default) is no "
      "bending. Bending is stiff: the time step it allows falls as the cube "
      "of the edge length (doc/bending.md).",
      Double(0));
    prm.add_parameter("Spontaneous curvature",
                      spontaneous_curvature,
                      "Spontaneous curvature c_0 R of the bending energy, in "
                      "units of 1/R, with H > 0 on a sphere (2H R = 2 there): "
                      "0 is a flat preferred shape, 2 makes the sphere of "
                      "radius R free of bending energy.",
                      Double());
    prm.add_parameter(
      "Bending model",
      bending_model,
      "Discretization of the bending energy: cotangent (the default: the "
      "cotangent Laplacian with mixed Voronoi areas, Meyer et al. 2003), "
      "juelicher (edge lengths times dihedral angles, Juelicher 1996), or "
      "fitted (the shape equation from a local quartic fit at each node). "
      "The first two give the exact gradient of their discrete energy and "
      "converge as the fluid sees the force, the cotangent scheme the more "
      "accurately; only fitted's nodal force converges pointwise, but it is "
      "not a gradient (doc/membrane.md).");
    prm.add_parameter(
      "Preferred curvature",
      preferred_curvature,
      "Where the bending energy's c_0 comes from: 'uniform' (the default: "
      "'Spontaneous curvature' everywhere) or 'reference shape' (c_0 at each "
      "node is the stress-free reference's own 2H in the bending scheme, so "
      "the reference has no bending energy or force: bending about the "
      "reference shape, as spring-network red-cell models bend about their "
      "equilibrium angles; on a sphere it is c_0 R = 2). 'reference shape' "
      "needs 'Spontaneous curvature' = 0 and the juelicher or cotangent "
      "scheme (fitted's shape equation assumes a uniform c_0).");
    prm.leave_subsection();
  }



  void
  MembraneParameters::check() const
  {
    if (preferred_curvature == PreferredCurvature::reference_shape &&
        bending_modulus > 0.)
      {
        if (spontaneous_curvature != 0.)
          throw InputError(ParameterReader::entry_error(
            "Membrane",
            "Spontaneous curvature",
            "is " + std::to_string(spontaneous_curvature) +
              ", but Preferred curvature = reference shape takes c_0 from "
              "the reference shape; set it to 0."));
        if (bending_model == BendingModel::fitted)
          throw InputError(ParameterReader::entry_error(
            "Membrane",
            "Preferred curvature",
            "is reference shape, but the fitted bending model's shape "
            "equation holds for a uniform c_0 only; use juelicher or "
            "cotangent."));
      }
    if (mesh_source == MeshSource::file)
      {
        if (mesh_file.empty())
          throw InputError(ParameterReader::entry_error(
            "Membrane", "Mesh file", "is empty, but Mesh = file needs it."));
        if (!std::filesystem::is_regular_file(mesh_file))
          throw InputError(ParameterReader::entry_error("Membrane",
                                                        "Mesh file",
                                                        "the file <" +
                                                          mesh_file +
                                                          "> does not exist."));
      }
  }



  double
  MembraneParameters::modulus() const
  {
    return radius / capillary_number;
  }
} // namespace Capsule
