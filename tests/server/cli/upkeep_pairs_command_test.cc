#include "server/cli/upkeep_pairs_command.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "server/cli/cli_options.h"

namespace vlpg::server {
namespace {

UpkeepPairsOptions parse(std::vector<std::string> args) { return parse_upkeep_pairs_options(args); }

TEST(UpkeepPairsCommandTest, DefaultsToServesMethodOnAnUnchangedAndADisplacedHouse) {
  const UpkeepPairsOptions o = parse({});
  EXPECT_EQ(o.eval.methods, (std::vector<EvalMethod>{EvalMethod::kVlpgNavSearch}));
  EXPECT_EQ(o.eval.perturbations,
            (std::vector<Perturbation>{Perturbation::kNominal, Perturbation::kDisplaced}));
  const UpkeepPairsOptions given = parse({"--perturbations", "displaced", "--methods", "vlpg_nav"});
  EXPECT_EQ(given.eval.perturbations, (std::vector<Perturbation>{Perturbation::kDisplaced}));
  EXPECT_EQ(given.eval.methods, (std::vector<EvalMethod>{EvalMethod::kVlpgNav}));
}

TEST(UpkeepPairsCommandTest, RefusesTheFrontierBaselineTwoMethodsAndASuite) {
  EXPECT_THROW(parse({"--methods", "frontier"}), UsageError);
  EXPECT_THROW(parse({"--methods", "vlpg,vlpg_nav"}), UsageError);
  EXPECT_THROW(parse({"--suite", "/tmp/suite"}), UsageError);
  EXPECT_THROW(parse({"--episodes", "0"}), UsageError);  // The eval flags' own checks.
}

TEST(UpkeepPairsCommandTest, BadRuleOptionsNameTheField) {
  MissionPairOptions o;
  o.node_period_s = 0.0;
  try {
    o.validate();
    FAIL() << "node_period_s 0 was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("node_period_s"), std::string::npos) << e.what();
  }
  o = {};
  o.upkeep.absent_probability = 0.6;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg::server
