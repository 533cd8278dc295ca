// format_vector (core/format.h): a report line's vector, each component
// printed no finer than the decade above 1e-10 of the largest component,
// so that the round-off of a near-cancelling sum (which differs between 1
// and 2 MPI ranks) is not printed.
#include <pfem/core/format.h>

#include <gtest/gtest.h>

using namespace pfem;

TEST(FormatVector, ComparableComponentsKeepEightDigits)
{
  EXPECT_EQ(format_vector<2>(Tensor<1, 2>({-1.0887545e4, 110185.76})),
            "(-10887.545, 110185.76)");
  EXPECT_EQ(format_vector<3>(Tensor<1, 3>({1., -2., 3.})), "(1, -2, 3)");
}

TEST(FormatVector, RoundOffComponentIsZero)
{
  // 1e-11 of the largest: below the resolution
  EXPECT_EQ(format_vector<2>(Tensor<1, 2>({1e-6, 1e5})), "(0, 100000)");
  EXPECT_EQ(format_vector<2>(Tensor<1, 2>({0., 0.})), "(0, 0)");
}

TEST(FormatVector, SmallComponentPrintedToTheVectorsResolution)
{
  // the roadheader_2d reactions on 1 and 2 ranks (tests/app): resolution
  // 1.1e-5 N, so -0.10887545 and -0.10887546 both print as -0.1089
  EXPECT_EQ(format_vector<2>(Tensor<1, 2>({-0.10887545, 110185.76})),
            "(-0.1089, 110185.76)");
  EXPECT_EQ(format_vector<2>(Tensor<1, 2>({-0.10887546, 110185.76})),
            "(-0.1089, 110185.76)");
  // resolution 4.2e-6 N: 0.00095365343 and 0.00095358779 as 0.00095
  EXPECT_EQ(format_vector<2>(Tensor<1, 2>({0.00095365343, 42374.634})),
            "(0.00095, 42374.634)");
  EXPECT_EQ(format_vector<2>(Tensor<1, 2>({0.00095358779, 42374.634})),
            "(0.00095, 42374.634)");
}

TEST(FormatVector, DigitsAtAResolution)
{
  EXPECT_EQ(printed_digits(0.5, 1.), 0);
  EXPECT_EQ(printed_digits(-1., 1.), 0);
  EXPECT_EQ(printed_digits(20., 1.), 1);
  EXPECT_EQ(printed_digits(123.456, 1e-3), 5);
  EXPECT_EQ(printed_digits(123.456, 1e-12), 8);
  EXPECT_EQ(printed_digits(3., 0.), 8);
}
