#ifndef capsule_membrane_force_area_h
#define capsule_membrane_force_area_h

#include <capsule/base/option.h>

namespace Capsule
{
  /**
   * 'Force area': which element area weighs the nodal force. reference: the
   * energy gradient (the laws' W is per unit reference area); current: that
   * gradient times each triangle's area ratio J = lambda_1 lambda_2, the
   * convention of front-tracking codes that weigh it by the current element
   * area, kept only to compare with them on their own terms
   * (doc/validation.md). Its own header so that ElasticForce and the
   * parameters share it without including each other.
   */
  enum class ForceArea
  {
    reference,
    current
  };

  inline const OptionNames<ForceArea> &
  option_names(ForceArea)
  {
    static const OptionNames<ForceArea> names = {
      {ForceArea::reference, "reference"}, {ForceArea::current, "current"}};
    return names;
  }
} // namespace Capsule

#endif
