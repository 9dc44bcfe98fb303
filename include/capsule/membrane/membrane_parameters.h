#ifndef capsule_membrane_membrane_parameters_h
#define capsule_membrane_membrane_parameters_h

#include <capsule/base/option.h>
#include <capsule/membrane/force_area.h>

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>

namespace Capsule
{
  /** 'Mesh': where the shell mesh comes from. */
  enum class MeshSource
  {
    icosphere,
    biconcave,
    file
  };

  inline const OptionNames<MeshSource> &
  option_names(MeshSource)
  {
    static const OptionNames<MeshSource> names = {
      {MeshSource::icosphere, "icosphere"},
      {MeshSource::biconcave, "biconcave"},
      {MeshSource::file, "file"}};
    return names;
  }

  /** 'Constitutive law' of the membrane. */
  enum class LawType
  {
    neo_hookean,
    skalak,
    yeoh,
    drop
  };

  inline const OptionNames<LawType> &
  option_names(LawType)
  {
    static const OptionNames<LawType> names = {{LawType::neo_hookean,
                                                "neo-hookean"},
                                               {LawType::skalak, "skalak"},
                                               {LawType::yeoh, "yeoh"},
                                               {LawType::drop, "drop"}};
    return names;
  }

  /** 'Bending model': the discrete Helfrich energy (BendingForce). */
  enum class BendingModel
  {
    juelicher,
    cotangent,
    fitted
  };

  /** 'Preferred curvature': where the bending energy's c_0 comes from. */
  enum class PreferredCurvature
  {
    uniform,
    reference_shape
  };

  inline const OptionNames<PreferredCurvature> &
  option_names(PreferredCurvature)
  {
    static const OptionNames<PreferredCurvature> names = {
      {PreferredCurvature::uniform, "uniform"},
      {PreferredCurvature::reference_shape, "reference shape"}};
    return names;
  }

  inline const OptionNames<BendingModel> &
  option_names(BendingModel)
  {
    static const OptionNames<BendingModel> names = {
      {BendingModel::juelicher, "juelicher"},
      {BendingModel::cotangent, "cotangent"},
      {BendingModel::fitted, "fitted"}};
    return names;
  }

  /**
   * Parameters of subsection "Membrane": the shell mesh and its
   * constitutive law. Units are those of the paper: lengths in units of the
   * capsule radius R, the shear rate and the outer viscosity are 1, so the
   * elastic modulus follows from the capillary number as
   * G_s = mu_c R gamma_dot / epsilon = R / epsilon.
   */
  struct MembraneParameters
  {
    /** Declares the entries of the subsection, each bound to its member
     * (ParameterHandler::add_parameter): reading a file sets the members, so
     * no entry can be declared and then forgotten. The members' initial
     * values are the defaults. */
    void
    add_parameters(dealii::ParameterHandler &prm);

    /** Checks the conditions between entries after reading (throws
     * InputError naming the entry). */
    void
    check() const;

    Option<MeshSource> mesh_source = MeshSource::icosphere;
    /** Icosphere subdivision level n: 10 4^n + 2 nodes. */
    unsigned int icosphere_level = 3;
    /** Radius R of the undeformed capsule. */
    double radius = 1.0;
    /** Evans-Fung coefficients C0, C1, C2 of the biconcave shape. */
    std::array<double, 3> biconcave_coefficients = {{0.2072, 2.0026, -1.1228}};
    /** Gmsh MSH 2.2 ASCII file with a closed triangle surface. */
    std::string mesh_file;
    /** Where the capsule centre is placed (the mesh is translated). */
    std::array<double, 3> center = {{0., 0., 0.}};
    /** Rotations of the mesh about its centre, in degrees, about x, then
     * y, then z (the red cell's axis is z before them). */
    std::array<double, 3> rotation = {{0., 0., 0.}};

    Option<LawType> law = LawType::neo_hookean;
    /** epsilon = mu_c R gamma_dot / G_s (capsules) or Ca = mu_c R
     * gamma_dot / sigma (drop). */
    double capillary_number = 0.3;
    /** Skalak area-dilatation parameter C. */
    double skalak_c = 1.0;
    /** Cubic coefficient C_3 / G_s of the Yeoh law (Mills et al. 2004). */
    double yeoh_c3 = 1. / 30.;
    /** Isotropic stretch of the initial shape against the stress-free
     * reference (1: unstressed; > 1: an inflated, prestressed capsule). */
    double prestretch = 1.0;
    /** Which area weighs the nodal force (ForceArea). */
    Option<ForceArea> force_area = ForceArea::reference;
    /** E_b = kappa / (G_s R^2) (or kappa / (sigma R^2)); 0: no bending. */
    double bending_modulus = 0.;
    /** c_0 R, the spontaneous curvature in units of 1/R (a sphere has
     * 2H R = 2). */
    double               spontaneous_curvature = 0.;
    Option<BendingModel> bending_model         = BendingModel::cotangent;
    /** Uniform c_0, or each node's 2H on the stress-free reference. */
    Option<PreferredCurvature> preferred_curvature =
      PreferredCurvature::uniform;

    /** The modulus G_s, or the surface tension sigma for the drop law. */
    double
    modulus() const;
  };
} // namespace Capsule

#endif
