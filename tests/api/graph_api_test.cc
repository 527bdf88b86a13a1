// The graph, viewpoint and map endpoints of `vlpg-nav serve`: answers, refusals that change
// nothing, and persistence across a restart.

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/api/api_client.h"
#include "tests/api/api_test_util.h"
#include "tests/api/server_process.h"
#include "tests/cli/cli_run.h"

namespace vlpg::testing {
namespace {

using nlohmann::json;

class GraphApiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    seed_default_graph(db());
    server_.emplace(ServerProcess::Config{db(), {}, {}, {}});
    client_.emplace(server_->port());
    const json graph = client_->get("/api/v1/graph").json();
    dim_ = graph["dim"].get<int>();
    nodes_ = graph["nodes"].get<int>();
  }
  std::filesystem::path db() const { return dir_.path() / "graph.sqlite"; }
  int node_count() { return client_->get("/api/v1/graph").json()["nodes"].get<int>(); }
  ApiClient& client() { return *client_; }
  void restart() {
    client_.reset();
    ASSERT_EQ(server_->terminate(), 0);
    server_.emplace(ServerProcess::Config{db(), {}, {}, {}});
    client_.emplace(server_->port());
  }

  TempDir dir_;
  std::optional<ServerProcess> server_;
  std::optional<ApiClient> client_;
  int dim_ = 0;
  int nodes_ = 0;
};

TEST_F(GraphApiTest, SummaryNamesTheEncoderAndSite) {
  const json g = client().get("/api/v1/graph").json();
  EXPECT_EQ(g["site"], "two_bedroom_house");
  EXPECT_EQ(g["dim"], 512);
  EXPECT_EQ(g["encoder_id"].get<std::string>().rfind("sim-concept-", 0), 0u);
  EXPECT_GT(g["nodes"].get<int>(), 500);
  EXPECT_GT(g["revision"].get<int>(), 0);  // The survey's inserts, persisted with the graph.
}

TEST_F(GraphApiTest, ViewpointsForStoveAreRankedClustersInTheKitchen) {
  const ApiResponse r = client().post("/api/v1/viewpoints", json{{"object", "stove"}, {"k", 20}});
  ASSERT_EQ(r.status, 200u) << r.body;
  const json v = r.json();
  ASSERT_FALSE(v["clusters"].empty()) << r.body;
  EXPECT_EQ(v["k"], 20);
  double previous_size = 1e9;
  for (const json& c : v["clusters"]) {
    EXPECT_LE(c["size"].get<double>(), previous_size);  // Largest first.
    previous_size = c["size"].get<double>();
    EXPECT_EQ(c["members"].size(), c["size"].get<std::size_t>());
    EXPECT_GT(c["confidence"].get<double>(), 0.0);
    EXPECT_GE(c["overlap_m2"].get<double>(), 0.0);
    for (const char* key : {"x", "y", "theta"}) EXPECT_TRUE(c["best_viewpoint"][key].is_number());
    EXPECT_GT(c["best_node"]["probability"].get<double>(), 0.5);
  }
  // The shipped house's kitchen is the south-east (x > 7 m, y < 5 m).
  const json& best = v["clusters"][0]["best_viewpoint"];
  EXPECT_GT(best["x"].get<double>(), 7.0);
  EXPECT_LT(best["y"].get<double>(), 5.0);
}

TEST_F(GraphApiTest, ViewpointsForAnUnknownWordFindNothing) {
  const json v = client().post("/api/v1/viewpoints", json{{"object", "zorblax"}}).json();
  EXPECT_TRUE(v["clusters"].empty()) << v.dump();
  EXPECT_LT(v["max_probability"].get<double>(), 0.1);
  EXPECT_FALSE(v["found"].get<bool>());
  EXPECT_EQ(v["message"], "\"zorblax\" not found in the graph");
  // With the filter off the least bad matches still come back, flagged by their probability.
  const json all =
      client()
          .post("/api/v1/viewpoints", json{{"object", "zorblax"}, {"min_probability", 0}})
          .json();
  EXPECT_EQ(all["top_k_size"], 20);
}

// `vlpg-nav query --json` prints, per object, exactly what POST /api/v1/viewpoints answers.
TEST_F(GraphApiTest, TheCliAnswersAsTheRestApiDoes) {
  const std::string house = std::string(VLPG_SOURCE_DIR) + "/server/worlds/two_bedroom_house";
  const CliRun cli = run_cli("query --world " + house + " --db " + db().string() +
                             " --object stove --object zorblax --json");
  EXPECT_EQ(cli.exit_code, 1) << "zorblax is not found";
  const json printed = json::parse(cli.out);
  ASSERT_EQ(printed.size(), 2u);
  EXPECT_EQ(printed[0], client().post("/api/v1/viewpoints", json{{"object", "stove"}}).json());
  EXPECT_EQ(printed[1], client().post("/api/v1/viewpoints", json{{"object", "zorblax"}}).json());
}

TEST_F(GraphApiTest, ViewpointQueriesAreFast) {
  std::vector<double> ms;
  for (int i = 0; i < 60; ++i) {
    const auto start = std::chrono::steady_clock::now();
    ASSERT_EQ(client().post("/api/v1/viewpoints", json{{"object", "tv"}}).status, 200u);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::sort(ms.begin(), ms.end());
  // Generous bound for a shared CI machine (the design target is p99 < 5 ms); the median
  // is printed for the record.
  EXPECT_LT(ms[ms.size() / 2], 25.0);
  std::printf("viewpoints round trip: median %.2f ms, max %.2f ms\n", ms[ms.size() / 2], ms.back());
}

TEST_F(GraphApiTest, BadViewpointRequestsAreRefused) {
  const auto expect = [&](const std::string& body, unsigned status, const std::string& code,
                          const std::string& field) {
    const ApiResponse r = client().post("/api/v1/viewpoints", body);
    EXPECT_EQ(r.status, status) << body << " -> " << r.body;
    EXPECT_EQ(r.error_code(), code) << body;
    EXPECT_EQ(r.error_field(), field) << body;
  };
  expect("{\"object\": \"stove\"", 400, "malformed_json", "");
  expect("[\"stove\"]", 400, "malformed_json", "");
  expect("{}", 400, "missing_field", "object");
  expect("{\"object\": 3}", 400, "invalid_type", "object");
  expect("{\"object\": \"  \"}", 422, "invalid_value", "object");
  expect("{\"object\": \"stove\", \"k\": 0}", 422, "invalid_value", "k");
  expect("{\"object\": \"stove\", \"k\": 2.5}", 400, "invalid_type", "k");
  expect("{\"object\": \"stove\", \"k\": NaN}", 400, "malformed_json", "");
  expect("{\"object\": \"stove\", \"extra\": 1}", 400, "unknown_field", "extra");
}

TEST_F(GraphApiTest, InsertedNodeIsPersistedListedAndPublishedThroughTheNoveltyRule) {
  const std::vector<float> e = random_embedding(dim_, 1);
  const ApiResponse r = client().post("/api/v1/graph/nodes", node_body(2.0, 3.0, 0.5, e, 42.0));
  ASSERT_EQ(r.status, 201u) << r.body;
  const json inserted = r.json();
  EXPECT_TRUE(inserted["inserted"].get<bool>());
  EXPECT_EQ(inserted["decision"], "novel_view");
  const int id = inserted["id"].get<int>();
  EXPECT_EQ(node_count(), nodes_ + 1);
  // The same view from the same place again is redundant (eq. 2) and changes nothing.
  const ApiResponse again = client().post("/api/v1/graph/nodes", node_body(2.0, 3.0, 0.5, e));
  ASSERT_EQ(again.status, 200u) << again.body;
  EXPECT_FALSE(again.json()["inserted"].get<bool>());
  EXPECT_EQ(again.json()["decision"], "redundant");
  EXPECT_EQ(again.json()["similar_node"], id);
  EXPECT_NE(again.json()["reason"].get<std::string>().find("novelty_eps"), std::string::npos);
  EXPECT_EQ(node_count(), nodes_ + 1);
  // A place far from every node is new whatever it sees.
  const ApiResponse far = client().post("/api/v1/graph/nodes", node_body(50.0, 50.0, 0.0, e));
  EXPECT_EQ(far.json()["decision"], "new_place");

  restart();
  const ApiResponse stored = client().get("/api/v1/graph/nodes/" + std::to_string(id));
  ASSERT_EQ(stored.status, 200u);
  EXPECT_DOUBLE_EQ(stored.json()["pose"]["theta"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(stored.json()["stamp"].get<double>(), 42.0);
  EXPECT_EQ(stored.json()["embedding"].size(), static_cast<std::size_t>(dim_));
  EXPECT_NEAR(stored.json()["embedding"][0].get<double>(), e[0], 1e-6);
  EXPECT_EQ(node_count(), nodes_ + 2);
}

TEST_F(GraphApiTest, BadNodeInsertsAreRefusedAndChangeNothing) {
  const json revision = client().get("/api/v1/graph").json()["revision"];
  const std::vector<float> good = random_embedding(dim_, 2);
  json wrong_dim = node_body(1, 1, 0, random_embedding(dim_ - 1, 3));
  json overflow = node_body(1, 1, 0, good);
  overflow["embedding"][7] = 1e300;  // Finite in JSON, infinite as float32.
  json zero = node_body(1, 1, 0, std::vector<float>(static_cast<std::size_t>(dim_), 0.0f));
  json string_value = node_body(1, 1, 0, good);
  string_value["embedding"][3] = "0.1";
  json missing_pose = node_body(1, 1, 0, good);
  missing_pose.erase("pose");
  json pose_type = node_body(1, 1, 0, good);
  pose_type["pose"]["x"] = "1";
  json pose_extra = node_body(1, 1, 0, good);
  pose_extra["pose"]["z"] = 0;
  json stamp_type = node_body(1, 1, 0, good);
  stamp_type["stamp"] = true;
  const std::string nan_body =
      "{\"pose\": {\"x\": NaN, \"y\": 0, \"theta\": 0}, \"embedding\": " + json(good).dump() + "}";
  const std::string inf_body =
      "{\"pose\": {\"x\": 1e999, \"y\": 0, \"theta\": 0}, \"embedding\": " + json(good).dump() +
      "}";
  const struct {
    std::string body;
    unsigned status;
    std::string code;
    std::string field;
  } cases[] = {
      {"{\"pose\":", 400, "malformed_json", ""},
      {"42", 400, "malformed_json", ""},
      {nan_body, 400, "malformed_json", ""},
      {inf_body, 422, "non_finite", ""},  // A literal beyond a double, as README says.
      {wrong_dim.dump(), 422, "wrong_dim", "embedding"},
      {overflow.dump(), 422, "non_finite", "embedding[7]"},
      {zero.dump(), 422, "zero_embedding", "embedding"},
      {string_value.dump(), 400, "invalid_type", "embedding[3]"},
      {missing_pose.dump(), 400, "missing_field", "pose"},
      {pose_type.dump(), 400, "invalid_type", "pose.x"},
      {pose_extra.dump(), 400, "unknown_field", "pose.z"},
      {stamp_type.dump(), 400, "invalid_type", "stamp"},
  };
  for (const auto& c : cases) {
    const ApiResponse r = client().post("/api/v1/graph/nodes", c.body);
    EXPECT_EQ(r.status, c.status) << c.body.substr(0, 80) << " -> " << r.body;
    EXPECT_EQ(r.error_code(), c.code) << c.body.substr(0, 80);
    EXPECT_EQ(r.error_field(), c.field) << c.body.substr(0, 80);
  }
  const ApiResponse huge = client().post(
      "/api/v1/graph/nodes", std::string(2u << 20, ' ') + node_body(1, 1, 0, good).dump());
  EXPECT_EQ(huge.status, 413u);
  EXPECT_EQ(huge.error_code(), "body_too_large");
  EXPECT_EQ(node_count(), nodes_);
  EXPECT_EQ(client().get("/api/v1/graph").json()["revision"], revision);
}

TEST_F(GraphApiTest, PoseUpdatesAreAllOrNothing) {
  const json page = client().get("/api/v1/graph/nodes?offset=0&limit=2").json();
  const int a = page["nodes"][0]["id"].get<int>();
  const int b = page["nodes"][1]["id"].get<int>();
  const json before = client().get("/api/v1/graph/nodes/" + std::to_string(a)).json()["pose"];
  const auto update = [](int id, double x) {
    return json{{"id", id}, {"pose", {{"x", x}, {"y", 1.0}, {"theta", 0.25}}}};
  };
  const ApiResponse unknown =
      client().put("/api/v1/graph/poses", {{"poses", {update(a, 3.0), update(99999999, 1.0)}}});
  EXPECT_EQ(unknown.status, 404u) << unknown.body;
  const ApiResponse twice =
      client().put("/api/v1/graph/poses", {{"poses", {update(a, 3.0), update(a, 4.0)}}});
  EXPECT_EQ(twice.status, 409u) << twice.body;
  const ApiResponse bad_type = client().put("/api/v1/graph/poses", {{"poses", {{{"id", "a"}}}}});
  EXPECT_EQ(bad_type.status, 400u);
  EXPECT_EQ(bad_type.error_field(), "poses[0].id");
  EXPECT_EQ(client().get("/api/v1/graph/nodes/" + std::to_string(a)).json()["pose"], before);

  const ApiResponse ok =
      client().put("/api/v1/graph/poses", {{"poses", {update(a, 3.0), update(b, 4.0)}}});
  ASSERT_EQ(ok.status, 200u) << ok.body;
  EXPECT_EQ(ok.json()["updated"], 2);
  restart();
  EXPECT_DOUBLE_EQ(
      client().get("/api/v1/graph/nodes/" + std::to_string(b)).json()["pose"]["x"].get<double>(),
      4.0);
}

TEST_F(GraphApiTest, DeleteAndRetireRemoveLiveNodesAndUnknownIdsAre404) {
  const json page = client().get("/api/v1/graph/nodes?offset=10&limit=2").json();
  ASSERT_EQ(page["offset"], 10);
  ASSERT_EQ(page["nodes"].size(), 2u);
  EXPECT_EQ(page["total"], nodes_);
  const std::string a = std::to_string(page["nodes"][0]["id"].get<int>());
  const std::string b = std::to_string(page["nodes"][1]["id"].get<int>());
  EXPECT_EQ(client().del("/api/v1/graph/nodes/" + a).status, 200u);
  EXPECT_EQ(client().post("/api/v1/graph/nodes/" + b + "/retire", std::string()).status, 200u);
  for (const std::string& missing :
       {a, b, std::string("99999999"), std::string("abc"), std::string("-1")}) {
    EXPECT_EQ(client().del("/api/v1/graph/nodes/" + missing).status, 404u) << missing;
    EXPECT_EQ(client().post("/api/v1/graph/nodes/" + missing + "/retire", std::string()).status,
              404u);
    EXPECT_EQ(client().get("/api/v1/graph/nodes/" + missing).status, 404u);
  }
  EXPECT_EQ(node_count(), nodes_ - 2);
  EXPECT_EQ(client().get("/api/v1/graph/nodes?limit=0").status, 400u);
  EXPECT_EQ(client().get("/api/v1/graph/nodes?offset=x").status, 400u);
  restart();
  EXPECT_EQ(node_count(), nodes_ - 2);
  EXPECT_EQ(client().get("/api/v1/graph/nodes/" + b).status, 404u);
}

TEST_F(GraphApiTest, MapRoundTripsAsJsonAndRefusesBadMaps) {
  const json map = client().get("/api/v1/map").json();
  EXPECT_EQ(map["width"], 264);
  EXPECT_EQ(map["height"], 224);
  EXPECT_EQ(map["encoding"], "base64-int8");
  const ApiResponse pgm = client().get("/api/v1/map.pgm");
  EXPECT_EQ(pgm.status, 200u);
  EXPECT_EQ(pgm.body.rfind("P5\n264 224\n255\n", 0), 0u);
  EXPECT_EQ(pgm.body.size(), std::string("P5\n264 224\n255\n").size() + 264u * 224u);
  EXPECT_NE(client().get("/api/v1/map.yaml").body.find("resolution: 0.05"), std::string::npos);

  json small = {{"width", 2},
                {"height", 2},
                {"resolution", 0.1},
                {"origin", {{"x", -1.0}, {"y", -2.0}, {"theta", 0.0}}},
                {"data", "AGT/AA=="}};  // 0, 100, -1, 0
  json bad_cells = small;
  bad_cells["data"] = "AGRlAA==";  // 101 is not an occupancy.
  json short_data = small;
  short_data["data"] = "AGQ=";
  json bad_resolution = small;
  bad_resolution["resolution"] = -0.1;
  json not_base64 = small;
  not_base64["data"] = "!!!!";
  for (const json& bad : {bad_cells, short_data, bad_resolution, not_base64}) {
    const ApiResponse r = client().put("/api/v1/map", bad);
    EXPECT_EQ(r.status, 422u) << bad.dump() << " -> " << r.body;
  }
  EXPECT_EQ(client().get("/api/v1/map").json()["width"], 264);
  const ApiResponse put = client().put("/api/v1/map", small);
  ASSERT_EQ(put.status, 200u) << put.body;
  restart();
  const json stored = client().get("/api/v1/map").json();
  EXPECT_EQ(stored["width"], 2);
  EXPECT_EQ(stored["data"], "AGT/AA==");
  EXPECT_DOUBLE_EQ(stored["origin"]["y"].get<double>(), -2.0);
}

}  // namespace
}  // namespace vlpg::testing
