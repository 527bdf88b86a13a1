#ifndef VLPG_SERVER_FOXGLOVE_FOXGLOVE_SCHEMAS_H_
#define VLPG_SERVER_FOXGLOVE_FOXGLOVE_SCHEMAS_H_

#include <nlohmann/json.hpp>
#include <string_view>

namespace vlpg::server::foxglove {

// The JSON Schema advertised for 'schema_name': the foxglove.* message types this server sends
// (field names, types and required fields as Foxglove's published schemas define them, written
// here without their descriptions) and our own vlpg.MissionEvent. Throws std::invalid_argument
// for another name.
nlohmann::json json_schema(std::string_view schema_name);

}  // namespace vlpg::server::foxglove

#endif  // VLPG_SERVER_FOXGLOVE_FOXGLOVE_SCHEMAS_H_
