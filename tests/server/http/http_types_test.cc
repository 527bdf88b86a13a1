#include "server/http/http_types.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "server/http/api_error.h"
#include "server/http/json_body.h"
#include "server/http/router.h"

namespace vlpg::server::http {
namespace {

// Found by tests/fuzz/router_fuzzer (seed corpus/router/seed_02.txt): an error message that
// echoes a path parameter holding invalid UTF-8 made the JSON encoder throw out of dispatch(),
// and the connection dropped without an answer.
TEST(HttpTypesTest, JsonResponseReplacesInvalidUtf8) {
  const HttpResponse r = json_response(404, {{"message", "no mission \xff\xc3("}});
  EXPECT_EQ(r.status, 404u);
  EXPECT_EQ(nlohmann::json::parse(r.body)["message"], "no mission \xEF\xBF\xBD\xEF\xBF\xBD(");
}

TEST(HttpTypesTest, RouterAnswersAPathParameterThatIsNotUtf8) {
  Router router("");
  router.add("GET", "/api/v1/missions/{id}/events", RouteAccess::kRead,
             [](const RouteRequest& r) -> HttpResponse {
               throw ApiError(404, "not_found", "no mission " + r.params.at("id"), "id");
             });
  for (const std::string target : {"/api/v1/missions/%ff/events",
                                   "/api/v1/missions/%ed%a0%80/events", "/api/v1/nowhere/\xff"}) {
    HttpRequest request;
    request.method = "GET";
    request.target = target;
    split_target(request.target, request.path, request.query);
    const Dispatched d = router.dispatch(request);
    EXPECT_EQ(d.response.status, 404u) << target;
    const nlohmann::json body = nlohmann::json::parse(d.response.body, nullptr, false);
    ASSERT_FALSE(body.is_discarded()) << target;
    EXPECT_EQ(body["error"]["code"], "not_found") << target;
  }
}

}  // namespace
}  // namespace vlpg::server::http
