// Mission states and event kinds: names round-trip, the ends are named after their states, and
// the dashboard's one list of states (web/js/mission_states.js) is the server's.

#include "core/nav/mission_types.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace vlpg {
namespace {

// The quoted names of the JS array or Set literal that follows 'name' in 'source'.
std::vector<std::string> js_list(const std::string& source, const std::string& name) {
  const std::size_t at = source.find(name + " = ");
  if (at == std::string::npos) return {};
  const std::size_t open = source.find('[', at);
  const std::size_t close = source.find(']', open);
  const std::string list = source.substr(open, close - open);
  std::vector<std::string> names;
  const std::regex quoted("'([a-z_]+)'");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), quoted);
       it != std::sregex_iterator(); ++it) {
    names.push_back((*it)[1]);
  }
  return names;
}

TEST(MissionTypesTest, NamesRoundTripAndUnknownNamesAreNone) {
  std::set<std::string> seen;
  for (const MissionState state : kMissionStates) {
    EXPECT_EQ(mission_state_named(to_string(state)), state);
    seen.insert(std::string(to_string(state)));
  }
  EXPECT_EQ(seen.size(), kMissionStates.size());
  seen.clear();
  for (const MissionEventKind kind : kMissionEventKinds) {
    EXPECT_EQ(mission_event_kind_named(to_string(kind)), kind);
    seen.insert(std::string(to_string(kind)));
  }
  EXPECT_EQ(seen.size(), kMissionEventKinds.size());
  EXPECT_FALSE(mission_state_named("flying"));
  EXPECT_FALSE(mission_state_named(""));
  EXPECT_FALSE(mission_event_kind_named("unknown"));
  EXPECT_EQ(to_string(MissionEventKind::kNextCluster), "next_cluster");
}

TEST(MissionTypesTest, EndsAreNamedAfterTheirStates) {
  int ends = 0;
  for (const MissionState state : kMissionStates) {
    if (!is_terminal(state)) continue;
    ++ends;
    EXPECT_EQ(to_string(end_event(state)), to_string(state));
  }
  EXPECT_EQ(ends, 3);
  EXPECT_FALSE(is_terminal(MissionState::kCanceling));
}

TEST(MissionTypesTest, TheDashboardListsTheSameStates) {
  std::ifstream file(std::string(VLPG_SOURCE_DIR) + "/web/js/mission_states.js");
  ASSERT_TRUE(file) << "web/js/mission_states.js";
  std::stringstream text;
  text << file.rdbuf();
  std::vector<std::string> states;
  std::vector<std::string> terminal;
  for (const MissionState state : kMissionStates) {
    states.emplace_back(to_string(state));
    if (is_terminal(state)) terminal.emplace_back(to_string(state));
  }
  EXPECT_EQ(js_list(text.str(), "MISSION_STATES"), states);
  EXPECT_EQ(js_list(text.str(), "TERMINAL_STATES"), terminal);
}

}  // namespace
}  // namespace vlpg
