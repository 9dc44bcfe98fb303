#ifndef capsule_fluid_box_cell_values_h
#define capsule_fluid_box_cell_values_h

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_cartesian.h>

namespace Capsule
{
  /**
   * FEValues with values, gradients and JxW on the 2-point Gauss rule for
   * the box's cells, which are axis-aligned bricks on every mesh here:
   * MappingCartesian skips the general Jacobians of MappingQ1. The state
   * the Q1 fluid operators' cell loops keep between calls.
   */
  struct BoxCellValues
  {
    explicit BoxCellValues(const dealii::FiniteElement<3> &fe)
      : quadrature(2)
      , fe_values(mapping,
                  fe,
                  quadrature,
                  dealii::update_values | dealii::update_gradients |
                    dealii::update_JxW_values)
    {}

    const dealii::MappingCartesian<3> mapping;
    const dealii::QGauss<3>           quadrature;
    dealii::FEValues<3>               fe_values;
  };
} // namespace Capsule

#endif
