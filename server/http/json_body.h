#ifndef VLPG_SERVER_HTTP_JSON_BODY_H_
#define VLPG_SERVER_HTTP_JSON_BODY_H_

#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "server/http/http_types.h"

namespace vlpg::server::http {

// Strict readers of request bodies. Each throws ApiError naming the field by its JSON path
// ("pose.x", "embedding[3]", "poses[2].id"): 400 malformed_json, invalid_type, missing_field,
// unknown_field; 415 unsupported_media_type; 422 non_finite, invalid_value, wrong_dim.

// The body as a JSON object. 415 unsupported_media_type: a body without Content-Type
// application/json; 400 malformed_json: not JSON (NaN and Infinity are not), or not an
// object; 422 non_finite: a number literal beyond a double (1e999).
nlohmann::json parse_object_body(const HttpRequest& request);

// 'object' must be a JSON object holding only 'allowed' keys.
void expect_object(const nlohmann::json& object, const std::string& path,
                   std::initializer_list<const char*> allowed);
// object[key]; 400 missing_field when absent.
const nlohmann::json& required(const nlohmann::json& object, const char* key,
                               const std::string& path);
// object[key], or nullptr when absent or null.
const nlohmann::json* optional(const nlohmann::json& object, const char* key);

// A finite number (422 non_finite once converted, e.g. beyond float range).
double finite_number(const nlohmann::json& value, const std::string& path);
// An integer without a fractional part, in [lo, hi] (422 invalid_value outside).
std::int64_t integer(const nlohmann::json& value, const std::string& path, std::int64_t lo,
                     std::int64_t hi);
std::string string_value(const nlohmann::json& value, const std::string& path);
// {"x", "y", "theta"}, all finite.
Pose2 pose_value(const nlohmann::json& value, const std::string& path);
// An array of exactly 'dim' finite float values (422 wrong_dim for another length).
std::vector<float> embedding_value(const nlohmann::json& value, const std::string& path, int dim);

// A query parameter as an integer in [lo, hi], or 'fallback' when absent (400 invalid_value).
std::int64_t query_integer(const RouteRequest& request, const std::string& name,
                           std::int64_t fallback, std::int64_t lo, std::int64_t hi);
// The path parameter 'name' as a node id (a positive integer; 404 not_found otherwise, as no
// node can have it).
std::int64_t id_param(const RouteRequest& request, const std::string& name);

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_JSON_BODY_H_
