#include "server/cli/eval_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/eval/ground_truth.h"
#include "core/eval/sae.h"
#include "core/sim/column_camera.h"
#include "server/world/world_json.h"

namespace vlpg::server {
namespace {

const std::filesystem::path kWorld =
    std::filesystem::path(VLPG_SOURCE_DIR) / "server/worlds/two_bedroom_house";

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("vlpg_eval_output_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

EpisodeRecord full_record() {
  EpisodeRecord r;
  r.world = "two_bedroom_house";
  r.method = "vlpg_nav_fallback";
  r.object = "bedside lamp";
  r.perturbation = "displaced";
  r.seed = 9223372036854775813ull;  // Above 2^63: must stay unsigned.
  r.success = true;
  r.outcome = "succeeded";
  r.pixel_error_px = 7.25;
  r.angular_error_deg = 5.125;
  r.sae_term = sae_term(true, 5.125);
  r.path_length_m = 12.5;
  r.sim_time_s = 81.3;
  r.wall_time_s = 0.42;
  r.replans = 3;
  r.clusters_tried = 2;
  r.start = {1.5, 6.2, 0.1};
  r.final_pose = {3.25, -1.0, -2.9};
  for (int k = 0; k < 10; ++k) r.trajectory.push_back({0.1 * k, 0.2 * k, 0.01 * k});
  r.viewpoints = {{1.0, 2.0, 0.5}, {2.0, 3.0, -0.5}};
  r.objects = {{4.0, 5.0, 0.0}};
  ProbabilityMapSnapshot map;
  map.width = 3;
  map.height = 2;
  map.resolution_m = 0.05;
  map.origin = {1.0, 2.0, 0.0};
  map.p_l = {0.0f, 0.1f, 0.2f, 1.0f / 3.0f, 0.9f, 1.0f};
  r.probability_map = map;
  return r;
}

void expect_same(const EpisodeRecord& a, const EpisodeRecord& b) {
  EXPECT_EQ(a.world, b.world);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.object, b.object);
  EXPECT_EQ(a.perturbation, b.perturbation);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.pixel_error_px, b.pixel_error_px);
  EXPECT_EQ(a.angular_error_deg, b.angular_error_deg);
  EXPECT_EQ(a.sae_term, b.sae_term);
  EXPECT_EQ(a.path_length_m, b.path_length_m);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.wall_time_s, b.wall_time_s);
  EXPECT_EQ(a.replans, b.replans);
  EXPECT_EQ(a.clusters_tried, b.clusters_tried);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.final_pose, b.final_pose);
  EXPECT_EQ(a.trajectory, b.trajectory);
  EXPECT_EQ(a.viewpoints, b.viewpoints);
  EXPECT_EQ(a.objects, b.objects);
  ASSERT_EQ(a.probability_map.has_value(), b.probability_map.has_value());
  if (a.probability_map) {
    EXPECT_EQ(a.probability_map->width, b.probability_map->width);
    EXPECT_EQ(a.probability_map->height, b.probability_map->height);
    EXPECT_EQ(a.probability_map->resolution_m, b.probability_map->resolution_m);
    EXPECT_EQ(a.probability_map->origin, b.probability_map->origin);
    EXPECT_EQ(a.probability_map->p_l, b.probability_map->p_l);
  }
}

EpisodeJsonOptions exact() {
  EpisodeJsonOptions options;
  options.probability_decimals = -1;
  return options;
}

TEST(EvalOutputTest, JsonRoundTripsEveryField) {
  const EpisodeRecord r = full_record();
  expect_same(episode_from_json(nlohmann::json::parse(episode_to_json(r, exact()).dump())), r);
  EpisodeRecord bare;
  bare.method = "frontier";
  expect_same(episode_from_json(episode_to_json(bare)), bare);
  EXPECT_TRUE(episode_to_json(bare)["pixel_error_px"].is_null());
}

// A failure has nothing in view: no angle in the file (it read 180 deg), the SAE summand stays 0.
TEST(EvalOutputTest, AFailureWritesNoAngularError) {
  EpisodeRecord failed = full_record();
  failed.success = false;
  failed.outcome = "not_found";
  failed.angular_error_deg = 160.4;
  failed.sae_term = 0.0;
  const nlohmann::json j = episode_to_json(failed, exact());
  EXPECT_TRUE(j["angular_error_deg"].is_null()) << j["angular_error_deg"];
  EXPECT_EQ(j["sae_term"], 0.0);
  EXPECT_EQ(episode_from_json(j).angular_error_deg, EpisodeRecord{}.angular_error_deg);
}

TEST(EvalOutputTest, RoundsProbabilitiesToTheDecimalsAsked) {
  const EpisodeRecord r = full_record();
  const nlohmann::json j = episode_to_json(r);  // Three decimals by default.
  EXPECT_EQ(j["probability_map"]["p_l"][3].get<double>(), 0.333);
  const EpisodeRecord back = episode_from_json(nlohmann::json::parse(j.dump()));
  ASSERT_EQ(back.probability_map->p_l.size(), r.probability_map->p_l.size());
  for (std::size_t i = 0; i < r.probability_map->p_l.size(); ++i) {
    EXPECT_NEAR(back.probability_map->p_l[i], r.probability_map->p_l[i], 5e-4);
  }
  EXPECT_EQ(back.probability_map->p_l[1], 0.1f);
  EpisodeJsonOptions options;
  options.probability_decimals = 10;
  EXPECT_THROW(episode_to_json(r, options), std::invalid_argument);
}

TEST(EvalOutputTest, DecimatesTrajectoryKeepingTheLastPose) {
  const EpisodeRecord r = full_record();
  EpisodeJsonOptions options;
  options.trajectory_stride = 4;
  options.include_probability_map = false;
  const EpisodeRecord back = episode_from_json(episode_to_json(r, options));
  ASSERT_EQ(back.trajectory.size(), 4u);  // Poses 0, 4, 8 and the last, 9.
  EXPECT_EQ(back.trajectory[1], r.trajectory[4]);
  EXPECT_EQ(back.trajectory.back(), r.trajectory.back());
  EXPECT_FALSE(back.probability_map.has_value());
  options.trajectory_stride = 0;
  EXPECT_THROW(episode_to_json(r, options), std::invalid_argument);
}

TEST(EvalOutputTest, RejectsMissingUnknownAndMistypedFields) {
  const nlohmann::json good = episode_to_json(full_record());
  const auto field_of = [](const nlohmann::json& j) {
    try {
      episode_from_json(j);
    } catch (const EvalFileError& e) {
      return e.field();
    }
    return std::string("(accepted)");
  };
  nlohmann::json j = good;
  j.erase("replans");
  EXPECT_EQ(field_of(j), "replans");
  j = good;
  j["colour"] = "red";
  EXPECT_EQ(field_of(j), "colour");
  j = good;
  j["seed"] = -1;
  EXPECT_EQ(field_of(j), "seed");
  j = good;
  j["start"] = {1.0, 2.0};
  EXPECT_EQ(field_of(j), "start");
  j = good;
  j["probability_map"]["p_l"].erase(0);
  EXPECT_EQ(field_of(j), "probability_map.p_l");
  EXPECT_EQ(field_of(nlohmann::json::array()), "(line)");
}

TEST(EvalOutputTest, JsonlFileRoundTripsAndNamesTheBadLine) {
  const std::filesystem::path dir = scratch("jsonl");
  EpisodeRecord second = full_record();
  second.method = "vlpg";
  second.pixel_error_px.reset();
  write_episodes_jsonl({full_record(), second}, dir / "episodes.jsonl", exact());
  const std::vector<EpisodeRecord> back = read_episodes_jsonl(dir / "episodes.jsonl");
  ASSERT_EQ(back.size(), 2u);
  expect_same(back[0], full_record());
  expect_same(back[1], second);

  std::ofstream(dir / "bad.jsonl") << episode_to_json(second).dump() << "\n\n{\"world\": 1}\n";
  try {
    read_episodes_jsonl(dir / "bad.jsonl");
    FAIL() << "a bad line was accepted";
  } catch (const EvalFileError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "world");
  }
  EXPECT_THROW(read_episodes_jsonl(dir / "missing.jsonl"), EvalFileError);
}

// Episodes on the shipped world whose end pose faces each object from 1.5 m, scored by the
// ground truth, so that the figures show real instances.
std::vector<EpisodeRecord> house_records(const World& world) {
  const ColumnCamera camera(world, CameraOptions{});
  std::vector<EpisodeRecord> records;
  for (const std::string method : {"vlpg_nav", "frontier"}) {
    for (const std::string object : {"oven", "television", "beanbag"}) {
      for (const std::uint64_t seed : {1u, 2u}) {
        EpisodeRecord r;
        r.world = "two_bedroom_house";
        r.method = method;
        r.object = object;
        r.perturbation = seed == 1 ? "nominal" : "occluded";
        r.seed = seed;
        r.objects = instance_centers(world, object);
        const Pose2 c = r.objects.at(0);
        r.start = {1.5, 6.2, 0.0};
        r.final_pose = {c.x - 1.5, c.y, method == std::string("frontier") ? kPi : 0.0};
        r.trajectory = {r.start, {r.start.x, c.y, 0.0}, r.final_pose};
        r.viewpoints = {r.final_pose};
        const GroundTruthScore s = score_end_pose(world, camera, r.final_pose, object);
        r.success = s.success;
        r.angular_error_deg = s.angular_error_deg;
        r.sae_term = sae_term(s.success, s.angular_error_deg);
        r.outcome = s.success ? "succeeded" : "not_found";
        records.push_back(r);
      }
    }
  }
  return records;
}

TEST(EvalOutputTest, WritesAndRegeneratesTheReport) {
  const World world = load_world(kWorld);
  const std::vector<EpisodeRecord> records = house_records(world);
  const std::filesystem::path dir = scratch("report");
  EvalReportOptions options;
  options.commands = {"vlpg-nav eval --world server/worlds/two_bedroom_house --episodes 2"};
  options.max_episode_figures = 3;
  const EvalReportFiles files = write_eval_report(records, world, dir, options);
  EXPECT_EQ(files.jsonl, dir / "episodes.jsonl");
  EXPECT_EQ(read_episodes_jsonl(files.jsonl).size(), records.size());
  ASSERT_EQ(files.figures.size(), 2u + 3u);
  EXPECT_EQ(files.figures[0], dir / "figures/frontier.png");
  EXPECT_EQ(files.figures[1], dir / "figures/vlpg_nav.png");
  for (const std::filesystem::path& f : files.figures) {
    const cv::Mat png = cv::imread(f.string());
    ASSERT_FALSE(png.empty()) << f;
    EXPECT_GT(png.cols, 300) << f;
  }
  // Frontier episodes fail (facing away), so its single figures come first, failures first.
  EXPECT_TRUE(std::filesystem::exists(dir / "figures/frontier_oven_nominal_1.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "figures/vlpg_nav_oven_nominal_1.png"));

  std::ifstream in(files.report);
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("- World: two_bedroom_house"), std::string::npos);
  EXPECT_NE(md.find("- Seeds: 2 (1, 2)"), std::string::npos);
  EXPECT_NE(md.find("- Episodes: 12"), std::string::npos);
  EXPECT_NE(md.find(options.commands[0]), std::string::npos);
  EXPECT_NE(md.find("| Object Prompts | Frontier (Baseline 1) | VLPG-Nav (paper) |"),
            std::string::npos);
  EXPECT_NE(md.find("| Frontier (Baseline 1) | 6 | 2 | 0.00 ± 0.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("![figures/vlpg_nav.png](figures/vlpg_nav.png)"), std::string::npos);

  // The same report from the JSON lines alone.
  EvalReportOptions again = options;
  again.write_jsonl = false;
  const std::filesystem::path dir2 = scratch("regenerated");
  const EvalReportFiles files2 =
      write_eval_report(read_episodes_jsonl(files.jsonl), world, dir2, again);
  EXPECT_TRUE(files2.jsonl.empty());
  EXPECT_FALSE(std::filesystem::exists(dir2 / "episodes.jsonl"));
  std::ifstream in2(files2.report);
  const std::string md2((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  EXPECT_EQ(md2, md);
  EXPECT_THROW(write_eval_report({}, world, dir2), std::invalid_argument);
}

TEST(EvalOutputTest, GroundTruthOnTheShippedWorld) {
  const World world = load_world(kWorld);
  const std::vector<EpisodeRecord> records = house_records(world);
  int vlpg_nav_successes = 0;
  for (const EpisodeRecord& r : records) {
    if (r.method == "frontier") {
      EXPECT_FALSE(r.success) << r.object;  // Facing away from it.
      EXPECT_NEAR(r.angular_error_deg, 180.0, 1e-6);
    } else if (r.success) {
      ++vlpg_nav_successes;
      EXPECT_NEAR(r.angular_error_deg, 0.0, 1e-6);
    }
  }
  EXPECT_GE(vlpg_nav_successes, 2);
}

}  // namespace
}  // namespace vlpg::server
