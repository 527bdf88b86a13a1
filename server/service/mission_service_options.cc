#include "server/service/mission_service_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg::server {

void MissionServiceOptions::validate() const {
  const auto fail = [](const std::string& field, double value, const char* rule) {
    throw std::invalid_argument("MissionServiceOptions." + field + " must be " + rule + ", got " +
                                std::to_string(value));
  };
  if (!(std::isfinite(sim_rate) && sim_rate > 0.0)) fail("sim_rate", sim_rate, "> 0");
  if (!(std::isfinite(exploration_sim_rate) && exploration_sim_rate > 0.0)) {
    fail("exploration_sim_rate", exploration_sim_rate, "> 0");
  }
  if (!(std::isfinite(frame_period_s) && frame_period_s > 0.0)) {
    fail("frame_period_s", frame_period_s, "> 0");
  }
  if (!(std::isfinite(node_period_s) && node_period_s >= 0.0)) {
    fail("node_period_s", node_period_s, ">= 0");
  }
  if (jpeg_quality < 1 || jpeg_quality > 100) fail("jpeg_quality", jpeg_quality, "in 1..100");
  if (!start.is_finite()) fail("start", start.x, "finite");
  mission.validate();
  exploration.validate();
  robot.validate();
}

}  // namespace vlpg::server
