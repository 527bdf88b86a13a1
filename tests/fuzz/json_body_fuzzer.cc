// The strict JSON body reader (server/http/json_body): every REST body goes through it.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "server/http/api_error.h"
#include "server/http/json_body.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

namespace http = vlpg::server::http;
using nlohmann::json;

// Runs 'read' and accepts only the reader's documented failure, an ApiError, whose response
// must then be well formed.
template <typename Read>
void expect_value_or_api_error(Read read) {
  try {
    read();
  } catch (const http::ApiError& e) {
    vlpg::fuzz::check(e.status() == 400 || e.status() == 404 || e.status() == 422,
                      "ApiError status is 400, 404 or 422");
    vlpg::fuzz::check(vlpg::fuzz::well_formed(http::error_response(e)),
                      "ApiError response is well formed");
  }
}

// Every reader on every member: what the routes do with the fields they expect.
void read_members(const json& body) {
  for (auto it = body.begin(); it != body.end(); ++it) {
    const std::string& key = it.key();
    const json& value = it.value();
    expect_value_or_api_error([&] { http::finite_number(value, key); });
    expect_value_or_api_error([&] { http::integer(value, key, -1000, 1000); });
    expect_value_or_api_error([&] { http::string_value(value, key); });
    expect_value_or_api_error([&] { http::pose_value(value, key); });
    expect_value_or_api_error([&] { http::embedding_value(value, key, 4); });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  http::HttpRequest request;
  request.method = "POST";
  request.body = std::string(vlpg::fuzz::as_text(data, size));
  if (!request.body.empty()) {
    // Without its media type a body is refused before it is read (a cross-site simple POST).
    try {
      http::parse_object_body(request);
      vlpg::fuzz::check(false, "a body without Content-Type is refused");
    } catch (const http::ApiError& e) {
      vlpg::fuzz::check(e.status() == 415, "a body without Content-Type is 415");
    }
  }
  request.content_type = "application/json";
  json body;
  try {
    body = http::parse_object_body(request);
  } catch (const http::ApiError& e) {
    // Not JSON (400 malformed_json), or a number literal beyond a double (422 non_finite).
    vlpg::fuzz::check(e.code() == "malformed_json" || e.code() == "non_finite",
                      "a body that fails to parse is malformed_json or non_finite");
    vlpg::fuzz::check(vlpg::fuzz::well_formed(http::error_response(e)),
                      "the parse error's response is well formed");
    return 0;
  }
  vlpg::fuzz::check(body.is_object(), "parse_object_body returns an object");
  read_members(body);
  // The shape of POST /api/v1/graph/nodes, as its route reads it.
  expect_value_or_api_error([&] {
    http::expect_object(body, "", {"pose", "embedding", "stamp"});
    http::pose_value(http::required(body, "pose", ""), "pose");
    if (const json* e = http::optional(body, "embedding"))
      http::embedding_value(*e, "embedding", 4);
    if (const json* s = http::optional(body, "stamp")) http::finite_number(*s, "stamp");
  });
  return 0;
}
