#ifndef capsule_coupling_capsule_indicator_h
#define capsule_coupling_capsule_indicator_h

namespace Capsule
{
  class MaterialModel;
  class ShellMesh;

  /**
   * The indicator function of the capsule interior on the points where a
   * fluid keeps its fields, and the material fields mu(I), rho(I) it sets
   * there: what a viscosity contrast needs from a discretization.
   * NodeCoupling::make_indicator() gives the one of its fluid
   * (LatticeCapsuleIndicator, AdaptiveCapsuleIndicator), so that
   * FrontTrackingCoupling does not ask which fluid it has.
   */
  class CapsuleIndicator
  {
  public:
    virtual ~CapsuleIndicator() = default;

    /** I for @p mesh at the positions the NodeCoupling that made this was
     * last updated for, with its vertex weights (collective: a Poisson
     * solve). */
    virtual void
    compute(const ShellMesh &mesh) = 0;

    /** mu(I), rho(I) of @p material with the I of the last compute(),
     * handed to the fluid. */
    virtual void
    set_material(const MaterialModel &material) = 0;
  };
} // namespace Capsule

#endif
