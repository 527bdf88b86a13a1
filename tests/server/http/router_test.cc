#include "server/http/router.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "server/http/api_error.h"

namespace vlpg::server::http {
namespace {

HttpRequest request(std::string method, std::string target, std::string authorization = "") {
  HttpRequest r;
  r.method = std::move(method);
  r.target = std::move(target);
  split_target(r.target, r.path, r.query);
  r.authorization = std::move(authorization);
  return r;
}

std::string error_code(const HttpResponse& r) {
  return nlohmann::json::parse(r.body)["error"]["code"].get<std::string>();
}

class RouterTest : public ::testing::Test {
 protected:
  RouterTest() : router_("tok") {
    router_.add("GET", "/api/v1/things/{id}", RouteAccess::kRead, [](const RouteRequest& r) {
      return json_response(200,
                           {{"id", r.params.at("id")}, {"q", r.query("q") ? *r.query("q") : ""}});
    });
    router_.add("DELETE", "/api/v1/things/{id}", RouteAccess::kMutating, [](const RouteRequest&) {
      return json_response(200, {{"deleted", true}});
    });
    router_.add("POST", "/api/v1/fail", RouteAccess::kRead,
                [](const RouteRequest&) -> HttpResponse {
                  throw ApiError(422, "invalid_value", "bad k", "k");
                });
    router_.add("POST", "/api/v1/boom", RouteAccess::kRead,
                [](const RouteRequest&) -> HttpResponse { throw std::runtime_error("boom"); });
    router_.add("POST", "/api/v1/shape", RouteAccess::kRead, [](const RouteRequest&) {
      return json_response(200, {{"n", nlohmann::json("text").get<int>()}});  // Throws.
    });
    router_.add("POST", "/api/v1/nul", RouteAccess::kRead, [](const RouteRequest&) -> HttpResponse {
      throw ApiError(400, "unknown_field", std::string("unknown field 'a\0b'", 19),
                     std::string("a\0b", 3));
    });
    router_.set_internal_error_sink([this](std::string_view what) { internal_ = what; });
  }

  Router router_;
  std::string internal_;
};

TEST_F(RouterTest, MatchesPatternsAndDecodesParametersAndQueries) {
  const Dispatched d = router_.dispatch(request("GET", "/api/v1/things/a%20b?q=x%2By&z"));
  EXPECT_EQ(d.response.status, 200u);
  EXPECT_EQ(d.route, "/api/v1/things/{id}");
  EXPECT_EQ(nlohmann::json::parse(d.response.body), (nlohmann::json{{"id", "a b"}, {"q", "x+y"}}));
  EXPECT_EQ(router_.dispatch(request("GET", "/api/v1/things/")).response.status, 404u);
  EXPECT_EQ(router_.dispatch(request("GET", "/api/v1/things/1/more")).response.status, 404u);
}

TEST_F(RouterTest, WrongMethodIs405WithAllow) {
  const Dispatched d = router_.dispatch(request("PUT", "/api/v1/things/1"));
  EXPECT_EQ(d.response.status, 405u);
  EXPECT_EQ(error_code(d.response), "method_not_allowed");
  ASSERT_EQ(d.response.headers.size(), 1u);
  EXPECT_EQ(d.response.headers[0].second, "GET, DELETE");
}

TEST_F(RouterTest, MutatingRoutesNeedTheBearerToken) {
  EXPECT_EQ(router_.dispatch(request("DELETE", "/api/v1/things/1")).response.status, 401u);
  EXPECT_EQ(router_.dispatch(request("DELETE", "/api/v1/things/1", "Bearer to")).response.status,
            401u);
  EXPECT_EQ(router_.dispatch(request("DELETE", "/api/v1/things/1", "Bearer tokk")).response.status,
            401u);
  EXPECT_EQ(router_.dispatch(request("DELETE", "/api/v1/things/1", "Basic tok")).response.status,
            401u);
  EXPECT_EQ(router_.dispatch(request("DELETE", "/api/v1/things/1", "Bearer tok")).response.status,
            200u);
  EXPECT_EQ(router_.dispatch(request("GET", "/api/v1/things/1")).response.status, 200u);
}

TEST_F(RouterTest, HandlerFailuresBecomeJsonErrorsAndNeverEscape) {
  const HttpResponse refused = router_.dispatch(request("POST", "/api/v1/fail")).response;
  EXPECT_EQ(refused.status, 422u);
  EXPECT_EQ(nlohmann::json::parse(refused.body),
            (nlohmann::json{
                {"error", {{"code", "invalid_value"}, {"message", "bad k"}, {"field", "k"}}}}));
  const HttpResponse broken = router_.dispatch(request("POST", "/api/v1/boom")).response;
  EXPECT_EQ(broken.status, 500u);
  EXPECT_EQ(error_code(broken), "internal");
  EXPECT_EQ(broken.body.find("boom"), std::string::npos);  // Internals stay in the log.
  EXPECT_EQ(internal_, "boom");
}

TEST_F(RouterTest, JsonLibraryErrorsAre400WithoutTheLibrarysText) {
  const HttpResponse r = router_.dispatch(request("POST", "/api/v1/shape")).response;
  EXPECT_EQ(r.status, 400u);
  EXPECT_EQ(error_code(r), "malformed_json");
  EXPECT_EQ(r.body.find("json.exception"), std::string::npos) << r.body;
  EXPECT_NE(internal_.find("json.exception"), std::string::npos);  // The log has it.
}

TEST_F(RouterTest, ErrorMessagesKeepNulBytesAndReplaceInvalidUtf8) {
  const nlohmann::json nul =
      nlohmann::json::parse(router_.dispatch(request("POST", "/api/v1/nul")).response.body);
  EXPECT_EQ(nul["error"]["message"], std::string("unknown field 'a\0b'", 19));
  EXPECT_EQ(nul["error"]["field"], std::string("a\0b", 3));
  // The 404 echoes the path: bytes that are not UTF-8 become U+FFFD, the body stays JSON.
  for (const char* path :
       {"/api/v1/x/%ff", "/api/v1/\xff", "/api/v1/\xc3\x28", "/api/v1/\xed\xa0\x80"}) {
    HttpRequest r = request("GET", path);
    std::string decoded;
    ASSERT_TRUE(percent_decode(r.path, decoded));
    r.path = decoded;
    const HttpResponse response = router_.dispatch(r).response;
    EXPECT_EQ(response.status, 404u);
    const nlohmann::json body = nlohmann::json::parse(response.body, nullptr, false);
    ASSERT_FALSE(body.is_discarded()) << path;
    EXPECT_NE(body["error"]["message"].get<std::string>().find("\xef\xbf\xbd"), std::string::npos);
  }
}

TEST_F(RouterTest, FallbackServesGetOutsideTheApiOnly) {
  router_.set_fallback([](const RouteRequest&) { return json_response(200, {{"static", true}}); });
  EXPECT_EQ(router_.dispatch(request("GET", "/index.html")).route, "static");
  EXPECT_EQ(router_.dispatch(request("POST", "/index.html")).response.status, 405u);
  EXPECT_EQ(router_.dispatch(request("GET", "/api/v1/unknown")).response.status, 404u);
}

TEST_F(RouterTest, RefusesDuplicateAndMalformedRoutes) {
  const auto ok = [](const RouteRequest&) { return HttpResponse{}; };
  EXPECT_THROW(router_.add("GET", "/api/v1/things/{id}", RouteAccess::kRead, ok),
               std::invalid_argument);
  EXPECT_THROW(router_.add("GET", "api", RouteAccess::kRead, ok), std::invalid_argument);
  EXPECT_THROW(router_.add("", "/x", RouteAccess::kRead, ok), std::invalid_argument);
}

TEST(PercentDecodeTest, DecodesEscapesAndRejectsMalformedOnes) {
  std::string out;
  EXPECT_TRUE(percent_decode("%2e%2E/a%20b", out));
  EXPECT_EQ(out, "../a b");
  EXPECT_FALSE(percent_decode("%2", out));
  EXPECT_FALSE(percent_decode("%zz", out));
}

}  // namespace
}  // namespace vlpg::server::http
