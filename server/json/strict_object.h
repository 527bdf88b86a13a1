#ifndef VLPG_SERVER_JSON_STRICT_OBJECT_H_
#define VLPG_SERVER_JSON_STRICT_OBJECT_H_

#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vlpg::server {

// Why a strict JSON reader rejected a field.
enum class JsonFault {
  kNotObject,   // The value is not a JSON object.
  kMissing,     // A required key is absent.
  kUnknownKey,  // A key the format does not have.
  kWrongType,   // Not the type (or range) asked for, e.g. "a non-negative integer".
  kNonFinite,   // A number that is not finite as a double.
};

// A field a strict reader rejected. 'path' names it as the request bodies, world files and
// episode files name their fields ("pose.x", "rooms[1].objects[3].size"; "" is the document);
// 'key' is its last member name; 'expected' says what it must be; 'got' is the JSON type found.
// what() reads "<path> <description()>". Each format wraps it in its own error type.
class JsonFieldError : public std::runtime_error {
 public:
  JsonFieldError(JsonFault fault, std::string path, std::string key, std::string expected,
                 std::string got);
  JsonFault fault() const { return fault_; }
  const std::string& path() const { return path_; }
  const std::string& key() const { return key_; }
  const std::string& expected() const { return expected_; }
  const std::string& got() const { return got_; }
  // "is missing", "is not a known key", "must be a finite number", ...
  std::string description() const;

 private:
  JsonFault fault_;
  std::string path_, key_, expected_, got_;
};

// "pose" + "x" -> "pose.x" ("" + "x" -> "x"); "poses" + 2 -> "poses[2]".
std::string json_member_path(std::string_view parent, std::string_view key);
std::string json_element_path(std::string_view parent, std::size_t index);

// Typed reads of one value at 'path'; each throws JsonFieldError.
double finite_number_at(const nlohmann::json& value, const std::string& path);
std::string string_at(const nlohmann::json& value, const std::string& path);
std::string non_empty_string_at(const nlohmann::json& value, const std::string& path);
bool boolean_at(const nlohmann::json& value, const std::string& path);

// One JSON object read strictly: each member asked for must be there with its type, and the
// keys the format does not have are rejected, either all at once (allow_only) or after reading
// (reject_unknown: every key nobody asked for). Throws JsonFieldError.
class StrictObject {
 public:
  StrictObject(const nlohmann::json& object, std::string path);

  // The member 'key' (null counts as present); kMissing when absent.
  const nlohmann::json& required(std::string_view key);
  // The member 'key', or nullptr when absent (a null is there: it fails the type asked for).
  const nlohmann::json* optional(std::string_view key);
  double number(std::string_view key);
  int integer(std::string_view key);
  std::uint64_t unsigned_integer(std::string_view key);
  bool boolean(std::string_view key);
  std::string string(std::string_view key);
  std::string non_empty_string(std::string_view key);

  // kUnknownKey for the first key not in 'allowed'.
  void allow_only(std::initializer_list<const char*> allowed) const;
  // kUnknownKey for the first key that no read above asked for.
  void reject_unknown() const;
  // The path of member 'key'.
  std::string path_of(std::string_view key) const { return json_member_path(path_, key); }

 private:
  const nlohmann::json& object_;
  std::string path_;
  std::set<std::string, std::less<>> asked_;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_JSON_STRICT_OBJECT_H_
