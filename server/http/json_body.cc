#include "server/http/json_body.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>

#include "server/http/api_error.h"
#include "server/json/strict_object.h"

namespace vlpg::server::http {
namespace {

[[noreturn]] void invalid_type(const std::string& path, const char* expected,
                               const nlohmann::json& got) {
  throw ApiError(400, "invalid_type",
                 std::string("expected ") + expected + ", got " + got.type_name(), path);
}

std::optional<std::int64_t> parse_int(const std::string& text) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

bool is_json_media_type(std::string_view content_type) {
  std::string_view type = content_type.substr(0, content_type.find(';'));
  while (!type.empty() && (type.back() == ' ' || type.back() == '\t')) type.remove_suffix(1);
  constexpr std::string_view kJson = "application/json";
  return type.size() == kJson.size() &&
         std::equal(type.begin(), type.end(), kJson.begin(), [](char a, char b) {
           return std::tolower(static_cast<unsigned char>(a)) == b;
         });
}

}  // namespace

nlohmann::json parse_object_body(const HttpRequest& request) {
  // A page on another site can POST text/plain without a CORS preflight; a JSON body must say
  // it is one (an empty body is no body and gets malformed_json below).
  if (!request.body.empty() && !is_json_media_type(request.content_type)) {
    throw ApiError(415, "unsupported_media_type",
                   "the request body must be sent with Content-Type: application/json");
  }
  nlohmann::json body;
  try {
    body = nlohmann::json::parse(request.body);
  } catch (const nlohmann::json::out_of_range&) {
    // The only range error of a parse: a number literal beyond a double (1e999), which the
    // values' own checks would call non-finite too.
    throw ApiError(422, "non_finite", "a number is beyond the range of a double");
  } catch (const nlohmann::json::exception&) {
    throw ApiError(400, "malformed_json", "the request body is not valid JSON");
  }
  if (!body.is_object()) {
    throw ApiError(400, "malformed_json", "the request body must be a JSON object");
  }
  return body;
}

void expect_object(const nlohmann::json& object, const std::string& path,
                   std::initializer_list<const char*> allowed) {
  try {
    StrictObject(object, path).allow_only(allowed);
  } catch (const JsonFieldError& e) {
    if (e.fault() == JsonFault::kUnknownKey) {
      throw ApiError(400, "unknown_field", "unknown field '" + e.key() + "'", e.path());
    }
    invalid_type(path, "an object", object);
  }
}

const nlohmann::json& required(const nlohmann::json& object, const char* key,
                               const std::string& path) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) {
    throw ApiError(400, "missing_field", std::string("'") + key + "' is required",
                   json_member_path(path, key));
  }
  return *it;
}

const nlohmann::json* optional(const nlohmann::json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() || it->is_null() ? nullptr : &*it;
}

double finite_number(const nlohmann::json& value, const std::string& path) {
  if (!value.is_number()) invalid_type(path, "a number", value);
  const double v = value.get<double>();
  if (!std::isfinite(v)) throw ApiError(422, "non_finite", "value must be finite", path);
  return v;
}

std::int64_t integer(const nlohmann::json& value, const std::string& path, std::int64_t lo,
                     std::int64_t hi) {
  if (!value.is_number_integer()) invalid_type(path, "an integer", value);
  if (value.is_number_unsigned() &&
      value.get<std::uint64_t>() >
          static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    throw ApiError(422, "invalid_value", "integer out of range", path);
  }
  const std::int64_t v = value.get<std::int64_t>();
  if (v < lo || v > hi) {
    throw ApiError(422, "invalid_value",
                   "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                       std::to_string(v),
                   path);
  }
  return v;
}

std::string string_value(const nlohmann::json& value, const std::string& path) {
  if (!value.is_string()) invalid_type(path, "a string", value);
  return value.get<std::string>();
}

Pose2 pose_value(const nlohmann::json& value, const std::string& path) {
  expect_object(value, path, {"x", "y", "theta"});
  return {finite_number(required(value, "x", path), json_member_path(path, "x")),
          finite_number(required(value, "y", path), json_member_path(path, "y")),
          finite_number(required(value, "theta", path), json_member_path(path, "theta"))};
}

std::vector<float> embedding_value(const nlohmann::json& value, const std::string& path, int dim) {
  if (!value.is_array()) invalid_type(path, "an array of numbers", value);
  if (value.size() != static_cast<std::size_t>(dim)) {
    throw ApiError(422, "wrong_dim",
                   "embedding must have " + std::to_string(dim) + " values, got " +
                       std::to_string(value.size()),
                   path);
  }
  std::vector<float> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    const float f = static_cast<float>(finite_number(value[i], at));
    if (!std::isfinite(f)) throw ApiError(422, "non_finite", "value overflows float32", at);
    out.push_back(f);
  }
  return out;
}

std::int64_t query_integer(const RouteRequest& request, const std::string& name,
                           std::int64_t fallback, std::int64_t lo, std::int64_t hi) {
  const std::string* text = request.query(name);
  if (!text) return fallback;
  const std::optional<std::int64_t> v = parse_int(*text);
  if (!v || *v < lo || *v > hi) {
    throw ApiError(400, "invalid_value",
                   "query parameter '" + name + "' must be an integer in [" + std::to_string(lo) +
                       ", " + std::to_string(hi) + "]",
                   name);
  }
  return *v;
}

std::int64_t id_param(const RouteRequest& request, const std::string& name) {
  const auto it = request.params.find(name);
  const std::optional<std::int64_t> v =
      it == request.params.end() ? std::nullopt : parse_int(it->second);
  if (!v || *v < 1) {
    throw ApiError(404, "not_found",
                   "no node '" + (it == request.params.end() ? "" : it->second) + "'");
  }
  return *v;
}

}  // namespace vlpg::server::http
