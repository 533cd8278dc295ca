// The area vector of a facet and its derivative (simplex::
// facet_area_vector), the follower pressure's nodal forces and tangent:
// the measure and direction against the facet's own geometry, the
// derivative against central differences (step 1e-6 of unit coordinates:
// the area vector is linear (2D) or quadratic (3D) in each node, so the
// difference quotient is exact up to round-off, 1e-9 here).
#include <pfem/meshing/simplex_geometry.h>

#include <gtest/gtest.h>

using namespace pfem;

namespace
{
  template <int dim>
  void
    check_derivative(const std::array<Point<dim>, dim> &y)
  {
    std::array<Tensor<2, dim>, dim> dA, unused;
    simplex::facet_area_vector<dim>(y, dA);
    const double h = 1e-6;
    for (unsigned int m = 0; m < dim; ++m)
      for (unsigned int j = 0; j < dim; ++j)
        {
          auto plus = y, minus = y;
          plus[m][j] += h;
          minus[m][j] -= h;
          const Tensor<1, dim> difference =
            (simplex::facet_area_vector<dim>(plus, unused) -
             simplex::facet_area_vector<dim>(minus, unused)) /
            (2. * h);
          for (unsigned int i = 0; i < dim; ++i)
            EXPECT_NEAR(dA[m][i][j], difference[i], 1e-9)
              << "node " << m << ", d A_" << i << " / d y_" << j;
        }
  }
} // namespace

TEST(FacetAreaVector, SegmentIsItsLengthAlongTheRightHandNormal)
{
  // the segment from (1, 0) to (1, 2): length 2, right-hand normal +x
  std::array<Tensor<2, 2>, 2> dA;
  const auto                  A =
    simplex::facet_area_vector<2>({Point<2>(1., 0.), Point<2>(1., 2.)}, dA);
  EXPECT_DOUBLE_EQ(A[0], 2.);
  EXPECT_DOUBLE_EQ(A[1], 0.);
  check_derivative<2>({Point<2>(0.3, -0.2), Point<2>(1.1, 0.7)});
}

TEST(FacetAreaVector, TriangleIsItsAreaAlongTheRightHandNormal)
{
  // the triangle (0,0,0), (2,0,0), (0,3,0): area 3, normal +z
  std::array<Tensor<2, 3>, 3> dA;
  const auto                  A = simplex::facet_area_vector<3>(
    {Point<3>(0., 0., 0.), Point<3>(2., 0., 0.), Point<3>(0., 3., 0.)}, dA);
  EXPECT_DOUBLE_EQ(A[0], 0.);
  EXPECT_DOUBLE_EQ(A[1], 0.);
  EXPECT_DOUBLE_EQ(A[2], 3.);
  check_derivative<3>({Point<3>(0.1, -0.3, 0.2),
                       Point<3>(1.2, 0.4, -0.1),
                       Point<3>(-0.2, 0.9, 0.6)});
}
