// The service with the real CLIP encoder (the tiny reference ViT from ../shared, random weights
// at CLIP's architecture): robots post camera frames as JPEG and the service embeds them; the
// encoder id carries the weights' hash; a graph built with another encoder is refused.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "core/perception/clip/clip_encoder.h"
#include "server/http/base64.h"
#include "tests/api/api_client.h"
#include "tests/api/server_process.h"

namespace vlpg::testing {
namespace {

using nlohmann::json;

const std::string kWeights = std::string(VLPG_SHARED_DIR) + "/clip/tiny/vit.safetensors";
const std::string kVocab = std::string(VLPG_SHARED_DIR) + "/clip/bpe_simple_vocab_16e6.txt.gz";

std::string jpeg_of(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, 90});
  return std::string(bytes.begin(), bytes.end());
}

cv::Mat test_frame(int seed) {
  cv::Mat image(120, 160, CV_8UC3, cv::Scalar(40, 80, 120));
  cv::rectangle(image, {20 + seed * 7, 30}, {90 + seed * 5, 100}, cv::Scalar(200, 30, 10), -1);
  cv::circle(image, {120, 40 + seed * 3}, 18, cv::Scalar(10, 220, 60), -1);
  return image;
}

class ClipServiceTest : public ::testing::Test {
 protected:
  ServerProcess::Config clip_config(std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {
        "--perception",      "clip", "--clip-weights", kWeights, "--clip-vocab", kVocab,
        "--clip-text-heads", "2"};  // The tiny model's (its width 32 / 64 would be 0).
    args.insert(args.end(), extra.begin(), extra.end());
    return {dir_.path() / "clip.sqlite", {}, std::move(args), {}};
  }
  TempDir dir_;
};

TEST_F(ClipServiceTest, RobotsPostFramesAndTheServiceEmbedsThem) {
  // No first-start exploration: only the posted frames make nodes here.
  ServerProcess server(clip_config({"--explore-on-empty", "false"}));
  ApiClient client(server.port());
  const json graph = client.get("/api/v1/graph").json();
  const ClipEncoder reference(ClipEncoderOptions{kWeights, kVocab, {1, 2}});
  EXPECT_EQ(graph["encoder_id"], reference.id());
  EXPECT_EQ(graph["encoder_id"].get<std::string>().rfind("clip:vit:", 0), 0u) << graph.dump();
  EXPECT_EQ(graph["dim"], reference.dim());
  EXPECT_EQ(graph["nodes"], 0);

  const cv::Mat frame = test_frame(0);
  const std::string jpeg = jpeg_of(frame);
  const json node = {{"pose", {{"x", 2.0}, {"y", 3.0}, {"theta", 0.5}}},
                     {"jpeg", server::http::base64_encode(jpeg)}};
  const ApiResponse inserted = client.post("/api/v1/graph/nodes", node);
  ASSERT_EQ(inserted.status, 201u) << inserted.body;
  const int id = inserted.json()["id"].get<int>();
  // The stored embedding is CLIP's of the decoded frame, as the encoder computes it here.
  const std::vector<unsigned char> bytes(jpeg.begin(), jpeg.end());
  const std::vector<float> expected = reference.encode_image(cv::imdecode(bytes, cv::IMREAD_COLOR));
  const json stored = client.get("/api/v1/graph/nodes/" + std::to_string(id)).json()["embedding"];
  ASSERT_EQ(stored.size(), expected.size());
  double norm = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(stored[i].get<double>(), expected[i], 1e-5) << i;
    norm += stored[i].get<double>() * stored[i].get<double>();
  }
  EXPECT_NEAR(norm, 1.0, 1e-4);
  // The same frame from the same place again is redundant (paper eq. 2).
  const ApiResponse again = client.post("/api/v1/graph/nodes", node);
  EXPECT_EQ(again.status, 200u) << again.body;
  EXPECT_EQ(again.json()["decision"], "redundant");
  ASSERT_EQ(client
                .post("/api/v1/graph/nodes",
                      json{{"pose", {{"x", 5.0}, {"y", 1.0}, {"theta", 2.0}}},
                           {"jpeg", server::http::base64_encode(jpeg_of(test_frame(3)))}})
                .status,
            201u);

  // Bad frames change nothing.
  json bad = node;
  bad["jpeg"] = server::http::base64_encode("not a jpeg at all");
  ApiResponse r = client.post("/api/v1/graph/nodes", bad);
  EXPECT_EQ(r.status, 422u);
  EXPECT_EQ(r.json()["error"]["code"], "invalid_image");
  bad["jpeg"] = "***";
  EXPECT_EQ(client.post("/api/v1/graph/nodes", bad).json()["error"]["code"], "invalid_value");
  bad = node;
  bad["embedding"] = json::array();
  r = client.post("/api/v1/graph/nodes", bad);
  EXPECT_EQ(r.status, 400u);
  EXPECT_EQ(r.json()["error"]["field"], "jpeg");
  EXPECT_EQ(client.get("/api/v1/graph").json()["nodes"], 2);

  // Text queries go through CLIP's text tower.
  const ApiResponse q = client.post("/api/v1/viewpoints", json{{"object", "stove"}, {"k", 2}});
  ASSERT_EQ(q.status, 200u) << q.body;
  EXPECT_EQ(q.json()["top_k_size"], 2);
}

// With CLIP a first start explores too: the in-process robot's painted frames, embedded by
// CLIP in the service, build the graph.
TEST_F(ClipServiceTest, AFirstStartExploresWithClipFromTheRobotsPixels) {
  ServerProcess server(clip_config({"--explore-max-sim-time-s", "8", "--sim-rate", "4"}));
  ApiClient client(server.port());
  json row;
  for (int i = 0; i < 300; ++i) {
    row = client.get("/api/v1/explorations/1").json();
    if (row["state"] == "succeeded" || row["state"] == "aborted") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_EQ(row["state"], "succeeded") << row.dump(2);
  const int added = row["result"]["nodes_added"].get<int>();
  EXPECT_GT(added, 0);
  EXPECT_EQ(client.get("/api/v1/graph").json()["nodes"], added);
}

TEST_F(ClipServiceTest, AGraphBuiltWithAnotherEncoderIsRefused) {
  seed_default_graph(dir_.path() / "clip.sqlite");  // The simulated encoder's graph.
  ServerProcess server(clip_config(), ServerProcess::NoWait{});
  EXPECT_EQ(server.wait_exit(), 2);
  const auto lines = server.log_lines("the graph was built with another encoder");
  ASSERT_EQ(lines.size(), 1u) << server.log_text();
  EXPECT_NE(lines[0]["error"].get<std::string>().find("sim-concept"), std::string::npos)
      << lines[0].dump();
}

TEST_F(ClipServiceTest, TheSimulatedEncoderRefusesFramesAndClipNeedsItsFiles) {
  seed_default_graph(dir_.path() / "sim.sqlite");
  {
    ServerProcess server({dir_.path() / "sim.sqlite", {}, {}, {}});
    ApiClient client(server.port());
    const ApiResponse r = client.post(
        "/api/v1/graph/nodes", json{{"pose", {{"x", 2.0}, {"y", 3.0}, {"theta", 0.5}}},
                                    {"jpeg", server::http::base64_encode(jpeg_of(test_frame(0)))}});
    EXPECT_EQ(r.status, 422u) << r.body;
    EXPECT_EQ(r.json()["error"]["code"], "no_image_encoder");
    EXPECT_EQ(r.json()["error"]["field"], "jpeg");
  }
  // A vocab file that is not CLIP's merges list (the older flag name still selects CLIP).
  ServerProcess not_merges({dir_.path() / "clip.sqlite",
                            {},
                            {"--encoder", "clip", "--clip-weights", kWeights, "--clip-vocab",
                             std::string(VLPG_SOURCE_DIR) + "/server/models/sim_clip/LICENSE"},
                            {}},
                           ServerProcess::NoWait{});
  EXPECT_EQ(not_merges.wait_exit(), 2);
  ServerProcess missing(
      {dir_.path() / "clip.sqlite",
       {},
       {"--perception", "clip", "--clip-weights", kWeights + ".missing", "--clip-vocab", kVocab},
       {}},
      ServerProcess::NoWait{});
  EXPECT_EQ(missing.wait_exit(), 2);
  EXPECT_EQ(missing.log_lines("cannot load the CLIP weights").size(), 1u) << missing.log_text();
}

}  // namespace
}  // namespace vlpg::testing
