#include "core/eval/mean_interval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace vlpg {
namespace {

TEST(MeanIntervalTest, ThreeSamplesByHand) {
  // mean 2, s = 1, t(0.975, 2) = 4.3027: half-width 4.3027 / sqrt(3) = 2.4841.
  const MeanInterval m = mean_interval({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  ASSERT_TRUE(m.half_width.has_value());
  EXPECT_NEAR(*m.half_width, 2.4841, 1e-4);
  EXPECT_EQ(m.samples, 3);
  EXPECT_NEAR(m.lower(), -0.4841, 1e-4);
  EXPECT_NEAR(m.upper(), 4.4841, 1e-4);
}

TEST(MeanIntervalTest, OneSampleHasNoInterval) {
  const MeanInterval m = mean_interval({0.7});
  EXPECT_DOUBLE_EQ(m.mean, 0.7);
  EXPECT_FALSE(m.half_width.has_value());
  EXPECT_DOUBLE_EQ(m.lower(), 0.7);
  EXPECT_THROW(mean_interval({}), std::invalid_argument);
}

TEST(MeanIntervalTest, IdenticalSamplesHaveZeroWidth) {
  const MeanInterval m = mean_interval({0.5, 0.5, 0.5, 0.5});
  EXPECT_DOUBLE_EQ(*m.half_width, 0.0);
}

TEST(MeanIntervalTest, StudentTQuantiles) {
  EXPECT_NEAR(student_t_975(1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_975(9), 2.2622, 1e-4);
  EXPECT_NEAR(student_t_975(30), 2.0423, 1e-4);
  EXPECT_NEAR(student_t_975(40), 2.0211, 1e-4);
  EXPECT_NEAR(student_t_975(50), 2.0086, 5e-4);   // Interpolated; exact 2.00856.
  EXPECT_NEAR(student_t_975(100), 1.9840, 5e-4);  // Interpolated; exact 1.98397.
  EXPECT_NEAR(student_t_975(1000000), 1.95996, 1e-4);
  for (int dof = 1; dof < 200; ++dof) EXPECT_GT(student_t_975(dof), student_t_975(dof + 1));
  EXPECT_THROW(student_t_975(0), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
