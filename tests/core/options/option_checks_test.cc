#include "core/options/option_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

// The message a check throws, or "" when it passes.
template <typename Check>
std::string message_of(Check check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(OptionChecksTest, AFailedRuleNamesTheStructTheFieldTheRuleAndTheValue) {
  const OptionChecks checks("DemoOptions");
  EXPECT_EQ(message_of([&] { checks.require(false, "count", 0, ">= 1"); }),
            "DemoOptions.count must be >= 1, got 0.000000");
  EXPECT_EQ(message_of([&] { checks.require(true, "count", 0, ">= 1"); }), "");
  EXPECT_EQ(message_of([&] { checks.fail("mode", "must be sim or clip"); }),
            "DemoOptions.mode must be sim or clip");
}

TEST(OptionChecksTest, PositiveRejectsZeroNegativeAndNonFiniteValues) {
  const OptionChecks checks("DemoOptions");
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {0.0, -1.0, inf, std::nan("")}) {
    EXPECT_EQ(message_of([&] { checks.positive(bad, "gain"); })
                  .rfind("DemoOptions.gain must be "
                         "positive and finite, got ",
                         0),
              0u)
        << bad;
  }
  EXPECT_EQ(message_of([&] { checks.positive(1e-9, "gain"); }), "");
}

TEST(OptionChecksTest, NonNegativeAndProbabilityKeepTheirBoundsInclusive) {
  const OptionChecks checks("DemoOptions");
  EXPECT_EQ(message_of([&] { checks.non_negative(0.0, "margin"); }), "");
  EXPECT_NE(message_of([&] { checks.non_negative(-1e-9, "margin"); }), "");
  EXPECT_NE(message_of([&] { checks.non_negative(std::nan(""), "margin"); }), "");
  EXPECT_EQ(message_of([&] { checks.probability(0.0, "p"); }), "");
  EXPECT_EQ(message_of([&] { checks.probability(1.0, "p"); }), "");
  EXPECT_EQ(message_of([&] { checks.probability(1.5, "p"); }),
            "DemoOptions.p must be in [0, 1], got 1.500000");
  EXPECT_NE(message_of([&] { checks.probability(std::nan(""), "p"); }), "");
}

struct CountingOptions {
  int value = 1;
  mutable int validations = 0;
  void validate() const {
    ++validations;
    OptionChecks("CountingOptions").require(value >= 1, "value", value, ">= 1");
  }
};

TEST(OptionChecksTest, ValidatedReturnsTheSameOptionsOnceTheyPass) {
  const CountingOptions good;
  EXPECT_EQ(&validated(good), &good);
  EXPECT_EQ(good.validations, 1);
  CountingOptions bad;
  bad.value = 0;
  EXPECT_THROW(validated(bad), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
