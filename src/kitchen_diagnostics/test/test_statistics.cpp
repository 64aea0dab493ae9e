#include "kitchen_diagnostics/statistics.h"

#include <gtest/gtest.h>

using kitchen_diagnostics::mean;
using kitchen_diagnostics::percentile;

TEST(Percentile, InterpolatesBetweenNeighbours)
{
  EXPECT_DOUBLE_EQ(percentile(std::vector<double>{ 2.0, 1.0 }, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(percentile(std::vector<int>{ 10, 0, 30, 20 }, 1.0 / 3.0), 10.0);
}

TEST(Percentile, EndsAreMinimumAndMaximum)
{
  const std::vector<double> values{ 5.0, -1.0, 3.0, 9.0, 0.5 };
  EXPECT_DOUBLE_EQ(percentile(values, 0.0), -1.0);
  EXPECT_DOUBLE_EQ(percentile(values, 1.0), 9.0);
}

TEST(Percentile, NinetyFifthOfOneToHundredAsNumpy)
{
  std::vector<double> values;
  for (int i = 100; i >= 1; --i)
    values.push_back(i);
  EXPECT_NEAR(percentile(values, 0.95), 95.05, 1e-9);  // numpy.percentile(range(1, 101), 95)
}

TEST(Percentile, RefusesNoValuesAndBadFraction)
{
  EXPECT_THROW(percentile(std::vector<double>{}, 0.5), std::invalid_argument);
  EXPECT_THROW(percentile(std::vector<double>{ 1.0 }, 1.5), std::invalid_argument);
  EXPECT_THROW(percentile(std::vector<double>{ 1.0 }, std::nan("")), std::invalid_argument);
}

TEST(Mean, OfNoValuesIsZero)
{
  EXPECT_DOUBLE_EQ(mean(std::vector<double>{}), 0.0);
  EXPECT_DOUBLE_EQ(mean(std::vector<int>{ 1, 2 }), 1.5);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
