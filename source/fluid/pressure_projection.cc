#include <capsule/fluid/pressure_projection.h>

#include <cmath>

namespace Capsule
{
  double
  PressureProjection::max_off_wall(const std::vector<double>        &values,
                                   const std::vector<unsigned char> &on_wall)
  {
    double max = 0;
    for (std::size_t p = 0; p < values.size(); ++p)
      if (!on_wall[p])
        max = std::max(max, std::abs(values[p]));
    return max;
  }
} // namespace Capsule
