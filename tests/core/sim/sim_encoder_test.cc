#include "core/sim/sim_encoder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vlpg {
namespace {

constexpr double kLogitScale = 100.0;  // CLIP's (ViewpointQueryOptions::logit_scale).

enum Object { kStove, kOven, kBed, kWardrobe, kSofa, kFridge, kTelevision, kPlant };

World make_world() {
  World world{OccupancyGrid::filled(10, 10, 0.1, Pose2{}, OccupancyGrid::kFree), {}};
  const std::vector<std::pair<std::string, std::vector<std::string>>> objects = {
      {"cooking bench", {"stove", "Cooktop"}},
      {"oven", {}},
      {"bed", {}},
      {"wardrobe", {}},
      {"sofa", {"couch"}},
      {"fridge", {"refrigerator"}},
      {"television", {"tv"}},
      {"plant", {}}};
  for (const auto& [category, aliases] : objects) {
    WorldObject o;
    o.name = category + "_1";
    o.category = category;
    o.aliases = aliases;
    world.objects.push_back(o);
  }
  return world;
}

// A 640 x 480 view showing 'shares' (object, image share), each as a full-height strip.
CameraView view_of(const std::vector<std::pair<int, double>>& shares) {
  CameraView view;
  view.image_width = 640;
  view.image_height = 480;
  view.columns.resize(640);
  int u = 0;
  for (const auto& [object, share] : shares) {
    VisibleObject seen;
    seen.object = object;
    seen.columns = std::max(1, static_cast<int>(share * 640));
    seen.u_min = u;
    seen.u_max = std::min(639, u + seen.columns - 1);
    seen.v_max = 479;
    seen.depth_m = 2.0;
    seen.image_share = share;
    for (int c = seen.u_min; c <= seen.u_max; ++c) view.columns[c] = {object, 2.0, false};
    u = seen.u_max + 1;
    view.objects.push_back(seen);
  }
  std::sort(view.objects.begin(), view.objects.end(),
            [](const VisibleObject& a, const VisibleObject& b) { return a.object < b.object; });
  return view;
}

double cosine(const std::vector<float>& a, const std::vector<float>& b) {
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += double(a[i]) * b[i];
    aa += double(a[i]) * a[i];
    bb += double(b[i]) * b[i];
  }
  return ab / std::sqrt(aa * bb);
}

// The node score of paper eq. 3: softmax over "A photo of {object}" and "A photo of something
// else" (docs/architecture.md, "Choices the paper leaves open").
double probability(const SimEncoder& encoder, const std::vector<float>& view,
                   const std::string& object) {
  const double s_object = cosine(view, encoder.encode_text("A photo of " + object));
  const double s_else = cosine(view, encoder.encode_text("A photo of something else"));
  return 1.0 / (1.0 + std::exp(-kLogitScale * (s_object - s_else)));
}

class SimEncoderTest : public ::testing::Test {
 protected:
  std::vector<float> embed(const std::vector<std::pair<int, double>>& shares,
                           std::uint64_t seed = 1) const {
    return encoder_.encode_view(view_of(shares), world_, seed);
  }

  World world_ = make_world();
  SimEncoder encoder_{world_.objects, {}};
};

TEST_F(SimEncoderTest, AViewWithTheStoveScoresHigherForStoveThanViewsWithout) {
  const std::vector<float> stove = encoder_.encode_text("A photo of stove");
  const double with_stove = cosine(embed({{kStove, 0.15}, {kBed, 0.2}}), stove);
  for (const auto& without : std::vector<std::vector<std::pair<int, double>>>{
           {{kBed, 0.3}, {kWardrobe, 0.2}}, {{kSofa, 0.4}}, {{kFridge, 0.5}, {kPlant, 0.1}}, {}}) {
    EXPECT_GT(with_stove, cosine(embed(without), stove) + 0.2);
    EXPECT_LT(probability(encoder_, embed(without), "stove"), 0.1);
  }
  EXPECT_GT(probability(encoder_, embed({{kStove, 0.15}, {kBed, 0.2}}), "stove"), 0.9);
}

TEST_F(SimEncoderTest, CooktopRetrievesTheSameViewsAsStove) {
  const std::vector<std::vector<float>> views = {
      embed({{kStove, 0.3}}, 1), embed({{kStove, 0.1}, {kBed, 0.4}}, 2),   embed({{kOven, 0.3}}, 3),
      embed({{kBed, 0.5}}, 4),   embed({{kStove, 0.05}, {kSofa, 0.6}}, 5), embed({}, 6)};
  auto ranking = [&](const std::string& phrase) {
    std::vector<std::pair<double, int>> scored;
    for (std::size_t i = 0; i < views.size(); ++i) {
      scored.emplace_back(-probability(encoder_, views[i], phrase), static_cast<int>(i));
    }
    std::sort(scored.begin(), scored.end());
    std::vector<int> order;
    for (const auto& [score, index] : scored) order.push_back(index);
    return order;
  };
  EXPECT_EQ(ranking("cooktop"), ranking("stove"));
  EXPECT_EQ(ranking("cooking bench"), ranking("stove"));
  const double synonyms =
      cosine(encoder_.encode_text("A photo of cooktop"), encoder_.encode_text("A photo of stove"));
  EXPECT_GT(synonyms, 0.95);
  EXPECT_LT(synonyms, 0.9999);  // Close, but not the same vector.
}

TEST_F(SimEncoderTest, AnOccludedStoveIsNotScored) {
  // The wardrobe stands between the camera and the stove: the camera reports only the wardrobe.
  const std::vector<float> occluded = embed({{kWardrobe, 0.4}, {kBed, 0.1}});
  const std::vector<float> visible = embed({{kStove, 0.2}, {kWardrobe, 0.2}, {kBed, 0.1}});
  EXPECT_LT(probability(encoder_, occluded, "stove"), 0.1);
  EXPECT_GT(probability(encoder_, visible, "stove"), 0.9);
  EXPECT_LT(std::abs(cosine(occluded, encoder_.encode_text("A photo of stove"))), 0.15);
}

TEST_F(SimEncoderTest, AnOvenViewScoresStoveBetweenUnrelatedAndTrueStoveViews) {
  const std::vector<float> stove = encoder_.encode_text("A photo of stove");
  const double oven_view = cosine(embed({{kOven, 0.3}, {kWardrobe, 0.1}}), stove);
  const double unrelated_view = cosine(embed({{kBed, 0.3}, {kWardrobe, 0.1}}), stove);
  const double stove_view = cosine(embed({{kStove, 0.3}, {kWardrobe, 0.1}}), stove);
  EXPECT_GT(oven_view, unrelated_view + 0.1);
  EXPECT_LT(oven_view, stove_view - 0.2);
  const double group = cosine(encoder_.encode_text("a photo of oven"), stove);
  EXPECT_GT(group, 0.25);
  EXPECT_LT(group, 0.45);
  // Categories only named by the built-in table are confusable too.
  EXPECT_GT(cosine(encoder_.encode_text("A photo of microwave"), stove), 0.25);
  EXPECT_GT(cosine(encoder_.encode_text("A photo of desk"),
                   encoder_.encode_text("A photo of coffee table")),
            0.25);
  EXPECT_LT(std::abs(cosine(encoder_.encode_text("A photo of bed"), stove)), 0.15);
}

TEST_F(SimEncoderTest, TheShareOfTheImageOrdersViewsOfTheSameObject) {
  double previous = -1.0;
  for (const double share : {0.02, 0.05, 0.1, 0.2, 0.4}) {
    const double s =
        cosine(embed({{kStove, share}, {kBed, 0.3}}), encoder_.encode_text("A photo of stove"));
    EXPECT_GT(s, previous) << share;
    previous = s;
  }
}

TEST_F(SimEncoderTest, IsDeterministicBySeed) {
  const SimEncoder twin(world_.objects, {});
  EXPECT_EQ(twin.id(), encoder_.id());
  EXPECT_EQ(twin.encode_text("A photo of stove"), encoder_.encode_text("A photo of stove"));
  EXPECT_EQ(twin.encode_view(view_of({{kBed, 0.3}}), world_, 9), embed({{kBed, 0.3}}, 9));
  const std::vector<float> other_noise = embed({{kBed, 0.3}}, 10);
  EXPECT_NE(other_noise, embed({{kBed, 0.3}}, 9));
  EXPECT_GT(cosine(other_noise, embed({{kBed, 0.3}}, 9)), 0.99);

  SimEncoderOptions reseeded;
  reseeded.space.seed = 8;
  const SimEncoder other_space(world_.objects, reseeded);
  EXPECT_NE(other_space.id(), encoder_.id());
  EXPECT_LT(std::abs(cosine(other_space.encode_text("A photo of bed"),
                            encoder_.encode_text("A photo of bed"))),
            0.2);
}

TEST_F(SimEncoderTest, NamesItsSpaceAndReturnsUnitVectors) {
  EXPECT_EQ(encoder_.dim(), 512);
  EXPECT_TRUE(encoder_.id().starts_with("sim-concept-v2/d512/s7/")) << encoder_.id();
  for (const std::vector<float>& v :
       {encoder_.encode_text("A photo of stove"), encoder_.encode_text("zebra"), embed({}),
        embed({{kStove, 1.0}})}) {
    ASSERT_EQ(v.size(), 512u);
    EXPECT_NEAR(cosine(v, v), 1.0, 1e-9);
    double norm2 = 0.0;
    for (const float x : v) norm2 += double(x) * x;
    EXPECT_NEAR(norm2, 1.0, 1e-5);
  }
}

TEST_F(SimEncoderTest, PromptsAreParsedCaseInsensitivelyWithMultiwordCategories) {
  const std::vector<float> plain = encoder_.encode_text("A photo of cooking bench");
  EXPECT_EQ(encoder_.encode_text("a photo of a  Cooking Bench."), plain);
  EXPECT_EQ(encoder_.encode_text("COOKING BENCH"), plain);
  EXPECT_EQ(encoder_.encode_text("A photo of STOVE"), encoder_.encode_text("stove"));
  EXPECT_EQ(encoder_.encode_text("A photo of something else"),
            encoder_.encode_text("something else"));
  EXPECT_GT(cosine(encoder_.encode_text("A photo of something else"), embed({})), 0.95);
}

TEST_F(SimEncoderTest, UnknownWordsMatchNothing) {
  const std::vector<float> zebra = encoder_.encode_text("A photo of zebra");
  EXPECT_EQ(zebra, encoder_.encode_text("a photo of zebra"));
  EXPECT_LT(std::abs(cosine(zebra, encoder_.encode_text("A photo of giraffe"))), 0.2);
  for (const auto& shares : std::vector<std::vector<std::pair<int, double>>>{
           {}, {{kStove, 0.3}}, {{kBed, 0.5}, {kSofa, 0.3}}, {{kTelevision, 0.2}, {kPlant, 0.1}}}) {
    EXPECT_LT(std::abs(cosine(embed(shares), zebra)), 0.15);
    EXPECT_LT(probability(encoder_, embed(shares), "zebra"), 0.1);
  }
}

TEST_F(SimEncoderTest, SoftmaxCalibrationAtFivePercent) {
  const std::vector<std::vector<std::pair<int, double>>> crowds = {
      {},
      {{kBed, 0.4}},
      {{kWardrobe, 0.3}, {kSofa, 0.3}},
      {{kFridge, 0.5}, {kTelevision, 0.2}},
      {{kBed, 0.3}, {kSofa, 0.2}, {kPlant, 0.2}, {kFridge, 0.2}}};
  for (std::size_t i = 0; i < crowds.size(); ++i) {
    std::vector<std::pair<int, double>> with = crowds[i];
    with.emplace_back(kStove, 0.05);
    const double p_with = probability(encoder_, embed(with, i), "stove");
    const double p_without = probability(encoder_, embed(crowds[i], i), "stove");
    std::cout << "crowd " << i << ": 1 - p(stove | 5% stove) = " << 1.0 - p_with
              << ", p(stove | no stove) = " << p_without << "\n";
    EXPECT_GT(p_with, 0.9) << i;
    EXPECT_LT(p_without, 0.1) << i;
  }
}

// Random views: the queried object at 5-6% of the image next to up to four others covering the
// rest (up to all of it), and views without it; a view with a confusable object is neither.
TEST(SimEncoderCalibrationTest, CalibrationOverRandomViews) {
  const std::vector<std::string> categories = {
      "cooking bench", "oven",       "bed",      "sofa",         "television",
      "fridge",        "dishwasher", "sink",     "toilet",       "plant",
      "buddha statue", "bookshelf",  "chair",    "coffee table", "bedside lamp",
      "wardrobe",      "cradle",     "beanbag",  "bar stool",    "washing machine",
      "mirror",        "rug",        "painting", "bathtub"};
  World world{OccupancyGrid::filled(4, 4, 0.1, Pose2{}, OccupancyGrid::kFree), {}};
  for (const std::string& c : categories) {
    WorldObject o;
    o.category = c;
    world.objects.push_back(o);
  }
  const SimEncoder encoder(world.objects, {});
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int present = 0, present_low = 0, absent = 0, absent_high = 0;
  double min_present = 1.0, max_absent = 0.0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int target = static_cast<int>(rng() % categories.size());
    const bool with_target = trial % 2 == 0;
    const double target_share = with_target ? 0.05 + 0.01 * unit(rng) : 0.0;
    const double rest = std::max(0.0, unit(rng) - target_share);
    const int others = static_cast<int>(rng() % 5);
    std::vector<std::pair<int, double>> shares;
    if (with_target) shares.emplace_back(target, target_share);
    std::vector<double> parts;
    for (int k = 0; k < others; ++k) parts.push_back(0.1 + 0.9 * unit(rng));
    double parts_sum = 0.0;
    for (const double p : parts) parts_sum += p;
    bool confusable = false;
    for (int k = 0; k < others; ++k) {
      int c = 0;
      do {
        c = static_cast<int>(rng() % categories.size());
      } while (c == target || std::any_of(shares.begin(), shares.end(),
                                          [&](const auto& s) { return s.first == c; }));
      shares.emplace_back(c, rest * parts[static_cast<std::size_t>(k)] / parts_sum);
      confusable = confusable || cosine(encoder.encode_text(categories[c]),
                                        encoder.encode_text(categories[target])) > 0.2;
    }
    CameraView view;
    for (const auto& [object, share] : shares) {
      VisibleObject seen;
      seen.object = object;
      seen.image_share = share;
      view.objects.push_back(seen);
    }
    const double p =
        probability(encoder, encoder.encode_view(view, world, trial), categories[target]);
    if (with_target) {
      ++present;
      present_low += p <= 0.9;
      min_present = std::min(min_present, p);
    } else if (!confusable) {
      ++absent;
      absent_high += p >= 0.1;
      max_absent = std::max(max_absent, p);
    }
  }
  std::cout << "present (5-6% share): " << present_low << "/" << present << " at or below 0.9, min "
            << min_present << "; absent: " << absent_high << "/" << absent
            << " at or above 0.1, max " << max_absent << "\n";
  EXPECT_LE(present_low, present / 200);  // <= 0.5%.
  EXPECT_LE(absent_high, absent / 200);
}

TEST_F(SimEncoderTest, ExtraGroupsMakeCategoriesConfusable) {
  EXPECT_LT(std::abs(cosine(encoder_.encode_text("fridge"), encoder_.encode_text("dishwasher"))),
            0.15);
  SimEncoderOptions options;
  options.space.extra_confusable_groups = {{"Fridge", "dishwasher"}};
  const SimEncoder grouped(world_.objects, options);
  EXPECT_NE(grouped.id(), encoder_.id());
  const double cos = cosine(grouped.encode_text("refrigerator"), grouped.encode_text("dishwasher"));
  EXPECT_GT(cos, 0.25);
  EXPECT_LT(cos, 0.45);
}

TEST_F(SimEncoderTest, EncodesCameraViewsNotPixels) {
  EXPECT_THROW(encoder_.encode_image(cv::Mat(480, 640, CV_8UC3)), std::logic_error);
  CameraView bad = view_of({{kBed, 0.2}});
  bad.objects[0].object = 42;
  EXPECT_THROW(encoder_.encode_view(bad, world_, 1), std::invalid_argument);
}

void expect_rejected(const SimEncoderOptions& options, const std::string& field) {
  try {
    options.validate();
    ADD_FAILURE() << "accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
  EXPECT_THROW(SimEncoder({}, options), std::invalid_argument) << field;
}

TEST(SimEncoderOptionsTest, RejectsBadFieldsByName) {
  EXPECT_NO_THROW(SimEncoderOptions{}.validate());
  SimEncoderOptions o;
  o.room_weight = -0.1;
  expect_rejected(o, "SimEncoderOptions.room_weight");
  o = {};
  o.wall_weight = std::nan("");
  expect_rejected(o, "SimEncoderOptions.wall_weight");
  o = {};
  o.share_exponent = 0.0;
  expect_rejected(o, "SimEncoderOptions.share_exponent");
  o = {};
  o.view_noise = -1.0;
  expect_rejected(o, "SimEncoderOptions.view_noise");
  o = {};
  o.space.dim = 0;
  expect_rejected(o, "ConceptSpaceOptions.dim");
  o = {};
  o.space.group_similarity = 1.0;
  expect_rejected(o, "ConceptSpaceOptions.group_similarity");
  o = {};
  o.space.alias_noise = -0.1;
  expect_rejected(o, "ConceptSpaceOptions.alias_noise");
  o = {};
  o.space.extra_confusable_groups = {{"fridge", "dishwasher"}, {"lonely"}};
  expect_rejected(o, "ConceptSpaceOptions.extra_confusable_groups[1]");
  o.space.extra_confusable_groups = {{"fridge", "  "}};
  expect_rejected(o, "ConceptSpaceOptions.extra_confusable_groups[0]");
}

}  // namespace
}  // namespace vlpg
