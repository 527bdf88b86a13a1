#include "server/json/strict_object.h"

#include <cmath>
#include <utility>

namespace vlpg::server {
namespace {

[[noreturn]] void wrong_type(const nlohmann::json& value, const std::string& path,
                             const char* expected) {
  throw JsonFieldError(JsonFault::kWrongType, path, "", expected, value.type_name());
}

std::string describe(JsonFault fault, const std::string& expected) {
  switch (fault) {
    case JsonFault::kMissing:
      return "is missing";
    case JsonFault::kUnknownKey:
      return "is not a known key";
    case JsonFault::kNotObject:
    case JsonFault::kWrongType:
    case JsonFault::kNonFinite:
      break;
  }
  return "must be " + expected;
}

}  // namespace

JsonFieldError::JsonFieldError(JsonFault fault, std::string path, std::string key,
                               std::string expected, std::string got)
    : std::runtime_error(path + " " + describe(fault, expected)),
      fault_(fault),
      path_(std::move(path)),
      key_(std::move(key)),
      expected_(std::move(expected)),
      got_(std::move(got)) {}

std::string JsonFieldError::description() const { return describe(fault_, expected_); }

std::string json_member_path(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : std::string(parent) + "." + std::string(key);
}

std::string json_element_path(std::string_view parent, std::size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

double finite_number_at(const nlohmann::json& value, const std::string& path) {
  if (!value.is_number()) wrong_type(value, path, "a finite number");
  const double v = value.get<double>();
  if (!std::isfinite(v)) {
    throw JsonFieldError(JsonFault::kNonFinite, path, "", "a finite number", value.type_name());
  }
  return v;
}

std::string string_at(const nlohmann::json& value, const std::string& path) {
  if (!value.is_string()) wrong_type(value, path, "a string");
  return value.get<std::string>();
}

std::string non_empty_string_at(const nlohmann::json& value, const std::string& path) {
  if (!value.is_string() || value.get_ref<const std::string&>().empty()) {
    wrong_type(value, path, "a non-empty string");
  }
  return value.get<std::string>();
}

bool boolean_at(const nlohmann::json& value, const std::string& path) {
  if (!value.is_boolean()) wrong_type(value, path, "true or false");
  return value.get<bool>();
}

StrictObject::StrictObject(const nlohmann::json& object, std::string path)
    : object_(object), path_(std::move(path)) {
  if (!object_.is_object()) {
    throw JsonFieldError(JsonFault::kNotObject, path_, "", "an object", object_.type_name());
  }
}

const nlohmann::json& StrictObject::required(std::string_view key) {
  const auto it = object_.find(std::string(key));
  if (it == object_.end()) {
    throw JsonFieldError(JsonFault::kMissing, path_of(key), std::string(key), "", "");
  }
  asked_.emplace(key);
  return *it;
}

const nlohmann::json* StrictObject::optional(std::string_view key) {
  asked_.emplace(key);
  const auto it = object_.find(std::string(key));
  return it == object_.end() ? nullptr : &*it;
}

double StrictObject::number(std::string_view key) {
  return finite_number_at(required(key), path_of(key));
}

int StrictObject::integer(std::string_view key) {
  const nlohmann::json& v = required(key);
  if (!v.is_number_integer()) wrong_type(v, path_of(key), "an integer");
  return v.get<int>();
}

std::uint64_t StrictObject::unsigned_integer(std::string_view key) {
  const nlohmann::json& v = required(key);
  if (!v.is_number_unsigned()) wrong_type(v, path_of(key), "a non-negative integer");
  return v.get<std::uint64_t>();
}

bool StrictObject::boolean(std::string_view key) { return boolean_at(required(key), path_of(key)); }

std::string StrictObject::string(std::string_view key) {
  return string_at(required(key), path_of(key));
}

std::string StrictObject::non_empty_string(std::string_view key) {
  return non_empty_string_at(required(key), path_of(key));
}

void StrictObject::allow_only(std::initializer_list<const char*> allowed) const {
  for (const auto& [key, value] : object_.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) throw JsonFieldError(JsonFault::kUnknownKey, path_of(key), key, "", "");
  }
}

void StrictObject::reject_unknown() const {
  for (const auto& [key, value] : object_.items()) {
    if (!asked_.contains(key)) {
      throw JsonFieldError(JsonFault::kUnknownKey, path_of(key), key, "", "");
    }
  }
}

}  // namespace vlpg::server
