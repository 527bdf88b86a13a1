#include "core/eval/sae.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace vlpg {
namespace {

EpisodeRecord episode(bool success, double angular_error_deg) {
  EpisodeRecord r;
  r.success = success;
  r.angular_error_deg = angular_error_deg;
  return r;
}

TEST(SaeTest, TermFollowsEquation8) {
  EXPECT_DOUBLE_EQ(sae_term(true, 45.0), std::exp(-0.25));
  EXPECT_DOUBLE_EQ(sae_term(true, 90.0), std::exp(-1.0));
  EXPECT_DOUBLE_EQ(sae_term(true, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(sae_term(false, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(sae_term(true, 30.0, 60.0), std::exp(-0.25));
  EXPECT_EQ(kSaeMaxAngularErrorDeg, 90.0);
}

TEST(SaeTest, TermRejectsBadInput) {
  EXPECT_THROW(sae_term(true, -1.0), std::invalid_argument);
  EXPECT_THROW(sae_term(true, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(sae_term(true, 10.0, 0.0), std::invalid_argument);
  EXPECT_DOUBLE_EQ(sae_term(false, 180.0), 0.0);  // A failure's angle does not matter.
}

TEST(SaeTest, SaeIsTheMeanOfTermsRecomputedFromTheRecords) {
  std::vector<EpisodeRecord> records = {episode(true, 0.0), episode(true, 45.0),
                                        episode(false, 0.0), episode(true, 90.0)};
  records[2].sae_term = 1.0;  // A stale stored term is ignored.
  EXPECT_DOUBLE_EQ(sae(records), (1.0 + std::exp(-0.25) + 0.0 + std::exp(-1.0)) / 4.0);
  EXPECT_THROW(sae({}), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
