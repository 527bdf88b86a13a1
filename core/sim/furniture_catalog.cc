#include "core/sim/furniture_catalog.h"

#include <map>
#include <stdexcept>

namespace vlpg {
namespace {

using P = Placement;

// A light at the room's centre, 2.3-2.45 m up.
FurnitureKind ceiling_light(double min_size_m, double max_size_m, int max_count) {
  // clang-format off
  return {"ceiling light", {"ceiling lamp"}, P::kCeiling, min_size_m, max_size_m, min_size_m, max_size_m, 2.3, 2.45, 1, max_count, {}};
  // clang-format on
}

// Sizes and heights of common household furniture, metres (catalogue ranges, rounded). Fields:
// category, aliases, placement, width min/max, depth min/max, z_min, z_max, count min/max, holds.
const std::map<std::string, std::vector<FurnitureKind>>& catalog() {
  // One row per category reads as a table.
  // clang-format off
  static const std::map<std::string, std::vector<FurnitureKind>> kCatalog = {
      {"living room", {
          {"sofa", {"couch", "settee"}, P::kWall, 1.8, 2.4, 0.85, 0.95, 0.0, 0.85, 1, 1, {}},
          {"tv cabinet", {"tv stand", "media console"}, P::kWall, 1.4, 1.8, 0.4, 0.5, 0.0, 0.5, 1, 1, {"vase", "remote control", "game console"}},
          {"television", {"tv", "wall tv"}, P::kMounted, 1.0, 1.4, 0.06, 0.06, 1.1, 1.75, 1, 1, {}},
          {"bookshelf", {"bookcase"}, P::kShelves, 0.8, 1.2, 0.3, 0.35, 0.0, 1.8, 0, 1, {"book", "vase", "photo frame", "clock"}},
          {"armchair", {"easy chair", "lounge chair"}, P::kWall, 0.8, 0.9, 0.8, 0.9, 0.0, 0.9, 0, 2, {}},
          {"coffee table", {"cocktail table"}, P::kCentre, 0.9, 1.2, 0.5, 0.65, 0.0, 0.45, 1, 1, {"mug", "remote control", "book", "bowl"}},
          {"floor lamp", {"standing lamp"}, P::kWall, 0.35, 0.4, 0.35, 0.4, 0.0, 1.6, 0, 1, {}},
          {"plant", {"potted plant", "house plant"}, P::kWall, 0.4, 0.5, 0.4, 0.5, 0.0, 1.1, 0, 2, {}},
          {"painting", {"picture", "artwork"}, P::kMounted, 0.6, 1.0, 0.04, 0.04, 1.3, 1.9, 0, 1, {}},
          ceiling_light(0.4, 0.5, 1)}},
      {"kitchen", {
          {"counter", {"kitchen counter", "worktop"}, P::kWall, 1.8, 2.6, 0.6, 0.65, 0.0, 0.9, 1, 2, {"kettle", "toaster", "coffee maker", "microwave", "cutting board", "fruit bowl"}},
          {"refrigerator", {"fridge"}, P::kWall, 0.65, 0.75, 0.65, 0.7, 0.0, 1.8, 1, 1, {}},
          {"oven", {"stove", "cooker"}, P::kWall, 0.6, 0.6, 0.6, 0.6, 0.0, 0.9, 1, 1, {"pot"}},
          {"dishwasher", {}, P::kWall, 0.6, 0.6, 0.6, 0.6, 0.0, 0.85, 0, 1, {}},
          {"kitchen island", {"island"}, P::kCentre, 1.2, 1.8, 0.7, 0.9, 0.0, 0.9, 0, 1, {"fruit bowl", "cutting board"}},
          {"dining table", {"kitchen table"}, P::kCentre, 1.2, 1.6, 0.8, 0.9, 0.0, 0.75, 0, 1, {"mug", "bowl", "vase"}},
          {"bar stool", {"counter stool"}, P::kWall, 0.4, 0.4, 0.4, 0.4, 0.0, 0.75, 0, 2, {}},
          {"trash can", {"bin", "garbage can"}, P::kWall, 0.35, 0.4, 0.35, 0.4, 0.0, 0.65, 1, 1, {}},
          {"wall clock", {"clock"}, P::kMounted, 0.3, 0.35, 0.04, 0.04, 1.7, 2.0, 0, 1, {}},
          ceiling_light(0.4, 0.5, 1)}},
      {"bedroom", {
          {"bed", {}, P::kWall, 1.4, 1.8, 1.9, 2.1, 0.0, 0.55, 1, 1, {}},
          {"night stand", {"bedside table", "nightstand"}, P::kWall, 0.4, 0.5, 0.35, 0.45, 0.0, 0.55, 1, 2, {"bedside lamp", "alarm clock", "book"}},
          {"wardrobe", {"closet"}, P::kWall, 1.0, 1.6, 0.55, 0.6, 0.0, 2.0, 1, 1, {}},
          {"dresser", {"chest of drawers"}, P::kWall, 0.8, 1.2, 0.45, 0.5, 0.0, 0.85, 0, 1, {"jewelry box", "photo frame", "vase"}},
          {"mirror", {}, P::kMounted, 0.5, 0.8, 0.04, 0.04, 1.0, 1.8, 0, 1, {}},
          {"laundry basket", {"hamper"}, P::kWall, 0.45, 0.5, 0.35, 0.4, 0.0, 0.6, 0, 1, {}},
          ceiling_light(0.4, 0.5, 1)}},
      {"kids room", {
          {"bed", {}, P::kWall, 0.9, 1.0, 1.9, 2.0, 0.0, 0.5, 1, 1, {}},
          {"cradle", {"crib", "cot"}, P::kWall, 1.0, 1.2, 0.6, 0.7, 0.0, 0.95, 0, 1, {}},
          {"toy box", {"toy chest"}, P::kWall, 0.7, 0.9, 0.4, 0.5, 0.0, 0.5, 1, 1, {"teddy bear", "toy car"}},
          {"bookshelf", {"bookcase"}, P::kShelves, 0.8, 1.0, 0.3, 0.35, 0.0, 1.5, 0, 1, {"book", "teddy bear", "toy car", "globe"}},
          {"rocking chair", {"rocker"}, P::kWall, 0.6, 0.7, 0.8, 0.9, 0.0, 1.0, 0, 1, {}},
          {"beanbag", {"bean bag", "bean bag chair"}, P::kWall, 0.8, 0.9, 0.8, 0.9, 0.0, 0.6, 0, 1, {}},
          ceiling_light(0.4, 0.5, 1)}},
      {"office", {
          {"desk", {"writing desk"}, P::kWall, 1.2, 1.6, 0.6, 0.75, 0.0, 0.75, 1, 2, {"laptop", "monitor", "desk lamp", "printer", "mug"}},
          {"office chair", {"desk chair", "swivel chair"}, P::kCentre, 0.6, 0.65, 0.6, 0.65, 0.0, 1.05, 0, 1, {}},
          {"filing cabinet", {"file cabinet"}, P::kWall, 0.45, 0.5, 0.6, 0.65, 0.0, 1.0, 0, 1, {"plant pot", "stapler"}},
          {"shelving unit", {"shelves", "shelf"}, P::kShelves, 0.9, 1.2, 0.35, 0.4, 0.0, 1.8, 1, 2, {"binder", "box file", "plant pot", "book"}},
          {"trash can", {"bin", "waste basket"}, P::kWall, 0.3, 0.35, 0.3, 0.35, 0.0, 0.5, 0, 1, {}},
          {"whiteboard", {"white board"}, P::kMounted, 1.2, 1.8, 0.04, 0.04, 0.9, 1.9, 0, 1, {}},
          ceiling_light(0.4, 0.5, 1)}},
      {"storage room", {
          {"shelving unit", {"shelves", "shelf"}, P::kShelves, 1.0, 1.6, 0.4, 0.5, 0.0, 1.8, 2, 3, {"box file", "paint can", "toolbox", "basket", "binder"}},
          {"workbench", {"work table"}, P::kWall, 1.4, 1.8, 0.6, 0.7, 0.0, 0.9, 0, 1, {"toolbox", "drill", "paint can"}},
          {"vacuum cleaner", {"vacuum", "hoover"}, P::kWall, 0.3, 0.35, 0.3, 0.35, 0.0, 1.1, 0, 1, {}},
          {"ladder", {"step ladder"}, P::kWall, 0.5, 0.5, 0.15, 0.15, 0.0, 1.5, 0, 1, {}},
          ceiling_light(0.4, 0.5, 1)}},
      {"bathroom", {
          {"bathtub", {"bath", "tub"}, P::kWall, 1.5, 1.7, 0.7, 0.75, 0.0, 0.55, 0, 1, {}},
          {"toilet", {"wc"}, P::kWall, 0.4, 0.4, 0.65, 0.7, 0.0, 0.75, 1, 1, {}},
          {"sink", {"wash basin", "basin"}, P::kWall, 0.5, 0.6, 0.45, 0.5, 0.0, 0.85, 1, 1, {"soap dispenser", "toothbrush cup"}},
          {"washing machine", {"washer"}, P::kWall, 0.6, 0.6, 0.6, 0.6, 0.0, 0.85, 0, 1, {"laundry detergent"}},
          {"mirror", {}, P::kMounted, 0.5, 0.7, 0.04, 0.04, 1.1, 1.8, 1, 1, {}},
          {"towel rack", {"towel rail"}, P::kMounted, 0.5, 0.6, 0.08, 0.08, 0.9, 1.3, 0, 1, {}},
          ceiling_light(0.3, 0.4, 1)}},
      {"hallway", {
          {"shoe rack", {"shoe shelf"}, P::kWall, 0.6, 0.9, 0.3, 0.35, 0.0, 0.5, 0, 1, {}},
          {"coat rack", {"coat stand"}, P::kWall, 0.45, 0.5, 0.45, 0.5, 0.0, 1.75, 0, 1, {}},
          {"console table", {"hall table"}, P::kWall, 0.9, 1.2, 0.3, 0.35, 0.0, 0.8, 0, 1, {"vase", "key bowl", "photo frame"}},
          {"painting", {"picture", "artwork"}, P::kMounted, 0.6, 1.0, 0.04, 0.04, 1.3, 1.9, 0, 1, {}},
          ceiling_light(0.3, 0.4, 2)}},
  };
  // clang-format on
  return kCatalog;
}

const std::map<std::string, SmallObjectKind>& small_objects() {
  static const std::map<std::string, SmallObjectKind> kSmall = [] {
    const std::vector<SmallObjectKind> list = {
        {"vase", {"flower vase"}, 0.15, 0.15, 0.3},
        {"remote control", {"remote", "tv remote"}, 0.18, 0.06, 0.03},
        {"game console", {"console"}, 0.3, 0.25, 0.08},
        {"book", {"novel"}, 0.2, 0.15, 0.25},
        {"photo frame", {"picture frame"}, 0.2, 0.05, 0.25},
        {"clock", {"table clock"}, 0.2, 0.1, 0.2},
        {"mug", {"cup", "coffee mug"}, 0.09, 0.09, 0.11},
        {"bowl", {"dish"}, 0.2, 0.2, 0.08},
        {"kettle", {"electric kettle"}, 0.22, 0.18, 0.25},
        {"toaster", {}, 0.28, 0.18, 0.2},
        {"coffee maker", {"coffee machine"}, 0.25, 0.3, 0.35},
        {"microwave", {"microwave oven"}, 0.5, 0.38, 0.3},
        {"cutting board", {"chopping board"}, 0.4, 0.3, 0.02},
        {"fruit bowl", {"bowl of fruit"}, 0.3, 0.3, 0.15},
        {"pot", {"cooking pot", "saucepan"}, 0.25, 0.25, 0.18},
        {"bedside lamp", {"table lamp", "night lamp"}, 0.25, 0.25, 0.45},
        {"alarm clock", {"bedside clock"}, 0.15, 0.08, 0.1},
        {"jewelry box", {"jewellery box"}, 0.25, 0.15, 0.1},
        {"teddy bear", {"teddy", "stuffed animal"}, 0.3, 0.25, 0.4},
        {"toy car", {"toy truck"}, 0.3, 0.15, 0.15},
        {"globe", {"world globe"}, 0.3, 0.3, 0.4},
        {"laptop", {"notebook computer"}, 0.34, 0.24, 0.24},
        {"monitor", {"computer screen", "display"}, 0.55, 0.2, 0.45},
        {"desk lamp", {"reading lamp"}, 0.2, 0.2, 0.45},
        {"printer", {}, 0.45, 0.35, 0.22},
        {"plant pot", {"small plant"}, 0.2, 0.2, 0.35},
        {"stapler", {}, 0.16, 0.05, 0.06},
        {"binder", {"ring binder", "folder"}, 0.3, 0.08, 0.32},
        {"box file", {"archive box"}, 0.35, 0.25, 0.28},
        {"paint can", {"paint tin"}, 0.2, 0.2, 0.22},
        {"toolbox", {"tool box"}, 0.45, 0.22, 0.22},
        {"basket", {"storage basket"}, 0.35, 0.3, 0.25},
        {"drill", {"power drill"}, 0.25, 0.08, 0.22},
        {"soap dispenser", {"soap pump"}, 0.08, 0.08, 0.18},
        {"toothbrush cup", {"toothbrush holder"}, 0.08, 0.08, 0.12},
        {"laundry detergent", {"detergent"}, 0.2, 0.12, 0.28},
        {"key bowl", {"key dish"}, 0.18, 0.18, 0.06},
    };
    std::map<std::string, SmallObjectKind> by_category;
    for (const SmallObjectKind& k : list) by_category.emplace(k.category, k);
    return by_category;
  }();
  return kSmall;
}

}  // namespace

const std::vector<FurnitureKind>& furniture_of(const std::string& room_kind) {
  const auto it = catalog().find(room_kind);
  if (it == catalog().end()) throw std::invalid_argument("unknown room kind '" + room_kind + "'");
  return it->second;
}

const std::vector<std::string>& room_kinds() {
  static const std::vector<std::string> kKinds = {"living room", "kitchen", "bedroom",
                                                  "kids room",   "office",  "storage room",
                                                  "bathroom",    "hallway"};
  return kKinds;
}

const SmallObjectKind& small_object(const std::string& category) {
  const auto it = small_objects().find(category);
  if (it == small_objects().end()) {
    throw std::invalid_argument("unknown small object '" + category + "'");
  }
  return it->second;
}

const std::vector<SmallObjectKind>& floor_clutter() {
  static const std::vector<SmallObjectKind> kClutter = {
      {"box", {"cardboard box"}, 0.4, 0.3, 0.3},
      {"backpack", {"rucksack", "school bag"}, 0.3, 0.2, 0.45},
      {"shoes", {"pair of shoes"}, 0.3, 0.25, 0.12},
      {"ball", {"football"}, 0.22, 0.22, 0.22},
  };
  return kClutter;
}

}  // namespace vlpg
