#include "core/sim/floorplan_furnisher.h"

#include <algorithm>
#include <map>
#include <optional>
#include <string>

#include "core/geometry/angle.h"
#include "core/sim/furniture_catalog.h"

namespace vlpg {
namespace {

constexpr double kWallGap = 0.02;      // Between a piece and the wall behind it, metres.
constexpr double kPieceGap = 0.05;     // Between two pieces along a wall, metres.
constexpr double kBoardM = 0.03;       // Shelf board and back panel thickness, metres.
constexpr double kBoardPitchM = 0.45;  // Height between shelf boards, metres.
constexpr double kBottomBoardM = 0.1;  // The bottom board stands on the floor, metres.

// A box of the plan before it has a name.
struct Piece {
  std::string category;
  std::vector<std::string> aliases;
  Rect rect;             // Footprint, axis-aligned.
  bool along_y = false;  // Its width runs along y (yaw 90 deg).
  double z_min = 0.0, z_max = 0.0;
};

// What a room already holds, and where nothing may stand.
struct RoomState {
  std::vector<Rect> keep_out;  // In front of doors, around the start.
  std::vector<Rect> floor;     // Footprints of the pieces standing on the floor.
  std::vector<Rect> aisles;    // Free-standing pieces grown by the aisle.
  std::vector<Rect> mounted;   // Footprints of wall-mounted pieces.
};

class Furnisher {
 public:
  Furnisher(Floorplan& plan, const FloorplanOptions& options, FloorplanRandom& random)
      : plan_(plan), o_(options), random_(random) {}

  std::vector<int> run() {
    for (std::size_t r = 0; r < plan_.rooms.size(); ++r) furnish_room(static_cast<int>(r));
    return groups_;
  }

 private:
  void furnish_room(int room) {
    RoomState state;
    const Rect& in = plan_.rooms[room].interior;
    for (const FloorplanDoor& d : plan_.doors) {
      const Eigen::Vector2d half = d.wall_along_x
                                       ? Eigen::Vector2d(0.5 * d.width_m + 0.2, o_.door_keep_out_m)
                                       : Eigen::Vector2d(o_.door_keep_out_m, 0.5 * d.width_m + 0.2);
      state.keep_out.push_back({d.centre - half, d.centre + half});
    }
    const Eigen::Vector2d s = plan_.start.translation();
    state.keep_out.push_back({s.array() - o_.start_keep_out_m, s.array() + o_.start_keep_out_m});
    for (const FurnitureKind& kind : furniture_of(plan_.rooms[room].kind)) {
      const int count = random_.integer(kind.min_count, kind.max_count);
      for (int i = 0; i < count; ++i) place(kind, room, in, state);
    }
    const int clutter = random_.integer(0, o_.max_clutter_per_room);
    for (int i = 0; i < clutter; ++i) {
      const std::vector<SmallObjectKind>& kinds = floor_clutter();
      const SmallObjectKind& k = kinds[random_.integer(0, static_cast<int>(kinds.size()) - 1)];
      const FurnitureKind as_piece{
          k.category, k.aliases, Placement::kWall, k.width_m, k.width_m, k.depth_m,
          k.depth_m,  0.0,       k.height_m,       1,         1,         {}};
      place(as_piece, room, in, state);
    }
  }

  // A footprint of 'w' x 'd' against a random wall of 'in', 'd' away from the wall.
  std::optional<std::pair<Rect, int>> against_wall(const Rect& in, double w, double d) {
    const int side = random_.integer(0, 3);  // South, north, west, east.
    const bool along_x = side < 2;
    const double span = along_x ? in.size().x() : in.size().y();
    if (span < w + 2 * kWallGap || (along_x ? in.size().y() : in.size().x()) < d + 0.5) {
      return std::nullopt;
    }
    const double a = random_.uniform((along_x ? in.min.x() : in.min.y()) + 0.5 * w + kWallGap,
                                     (along_x ? in.max.x() : in.max.y()) - 0.5 * w - kWallGap);
    Eigen::Vector2d c;
    if (side == 0) c = {a, in.min.y() + kWallGap + 0.5 * d};
    if (side == 1) c = {a, in.max.y() - kWallGap - 0.5 * d};
    if (side == 2) c = {in.min.x() + kWallGap + 0.5 * d, a};
    if (side == 3) c = {in.max.x() - kWallGap - 0.5 * d, a};
    const Eigen::Vector2d half =
        along_x ? Eigen::Vector2d(0.5 * w, 0.5 * d) : Eigen::Vector2d(0.5 * d, 0.5 * w);
    return std::pair{Rect{c - half, c + half}, side};
  }

  static bool hits(const Rect& r, const std::vector<Rect>& others, double gap) {
    return std::any_of(others.begin(), others.end(),
                       [&](const Rect& o) { return r.overlaps(o, gap); });
  }

  void place(const FurnitureKind& kind, int room, const Rect& in, RoomState& state) {
    for (int t = 0; t < o_.placement_tries; ++t) {
      const double w = random_.uniform(kind.min_width_m, kind.max_width_m);
      const double d = random_.uniform(kind.min_depth_m, kind.max_depth_m);
      if (kind.placement == Placement::kCeiling) {
        const Eigen::Vector2d c = in.centre();
        add_group(room,
                  {{kind.category,
                    kind.aliases,
                    {c - Eigen::Vector2d(0.5 * w, 0.5 * d), c + Eigen::Vector2d(0.5 * w, 0.5 * d)},
                    false,
                    kind.z_min_m,
                    kind.z_max_m}});
        return;
      }
      if (kind.placement == Placement::kCentre) {
        if (place_centre(kind, room, in, state, w, d)) return;
        continue;
      }
      const auto at = against_wall(in, w, d);
      if (!at) continue;
      const auto& [rect, side] = *at;
      const bool along_y = side >= 2;
      if (hits(rect, state.keep_out, 0.0)) continue;
      if (kind.placement == Placement::kMounted) {
        if (hits(rect, state.mounted, 0.1)) continue;
        state.mounted.push_back(rect);
        add_group(room, {{kind.category, kind.aliases, rect, along_y, kind.z_min_m, kind.z_max_m}});
        return;
      }
      if (hits(rect, state.floor, kPieceGap) || hits(rect, state.aisles, 0.0)) continue;
      state.floor.push_back(rect);
      if (kind.placement == Placement::kShelves) {
        add_group(room, shelving(kind, rect, side));
      } else {
        std::vector<Piece> group = {{kind.category, kind.aliases, rect, along_y, kind.z_min_m,
                                     kind.z_max_m * random_.uniform(0.95, 1.05)}};
        add_small_objects(kind, group.front(), group);
        add_group(room, group);
      }
      return;
    }
  }

  bool place_centre(const FurnitureKind& kind, int room, const Rect& in, RoomState& state, double w,
                    double d) {
    const bool along_y = random_.chance(0.5);
    const Eigen::Vector2d half =
        along_y ? Eigen::Vector2d(0.5 * d, 0.5 * w) : Eigen::Vector2d(0.5 * w, 0.5 * d);
    const Eigen::Vector2d lo = in.min.array() + o_.aisle_m + half.array();
    const Eigen::Vector2d hi = in.max.array() - o_.aisle_m - half.array();
    if ((lo.array() >= hi.array()).any()) return false;
    const Eigen::Vector2d c(random_.uniform(lo.x(), hi.x()), random_.uniform(lo.y(), hi.y()));
    const Rect rect{c - half, c + half};
    if (hits(rect, state.keep_out, 0.0) || hits(rect, state.floor, o_.aisle_m)) return false;
    state.floor.push_back(rect);
    state.aisles.push_back({rect.min.array() - o_.aisle_m, rect.max.array() + o_.aisle_m});
    std::vector<Piece> group = {
        {kind.category, kind.aliases, rect, along_y, kind.z_min_m, kind.z_max_m}};
    add_small_objects(kind, group.front(), group);
    add_group(room, group);
    return true;
  }

  // An open shelving unit: a back panel at the wall and boards every kBoardPitchM, with small
  // objects on them.
  std::vector<Piece> shelving(const FurnitureKind& kind, const Rect& rect, int side) {
    const bool along_y = side >= 2;
    Rect back = rect;
    if (side == 0) back.max.y() = rect.min.y() + kBoardM;
    if (side == 1) back.min.y() = rect.max.y() - kBoardM;
    if (side == 2) back.max.x() = rect.min.x() + kBoardM;
    if (side == 3) back.min.x() = rect.max.x() - kBoardM;
    std::vector<Piece> parts = {{kind.category, kind.aliases, back, along_y, 0.0, kind.z_max_m}};
    std::vector<double> tops = {kBottomBoardM};
    for (double z = kBoardPitchM; z + kBoardM <= kind.z_max_m - 0.05; z += kBoardPitchM) {
      tops.push_back(z + kBoardM);
    }
    tops.push_back(kind.z_max_m);
    for (std::size_t i = 0; i < tops.size(); ++i) {
      const double z0 = i == 0 ? 0.0 : tops[i] - kBoardM;
      parts.push_back({kind.category, kind.aliases, rect, along_y, z0, tops[i]});
      add_small_objects(kind, parts.back(), parts);
    }
    return parts;
  }

  // Up to options.max_small_per_surface objects of kind.holds standing on 'surface'.
  void add_small_objects(const FurnitureKind& kind, const Piece& surface,
                         std::vector<Piece>& group) {
    if (kind.holds.empty()) return;
    std::vector<Rect> taken;
    const int count = random_.integer(0, o_.max_small_per_surface);
    for (int i = 0; i < count; ++i) {
      const std::string& category =
          kind.holds[random_.integer(0, static_cast<int>(kind.holds.size()) - 1)];
      const SmallObjectKind& k = small_object(category);
      const Eigen::Vector2d half = surface.along_y
                                       ? Eigen::Vector2d(0.5 * k.depth_m, 0.5 * k.width_m)
                                       : Eigen::Vector2d(0.5 * k.width_m, 0.5 * k.depth_m);
      const Eigen::Vector2d lo = surface.rect.min + half;
      const Eigen::Vector2d hi = surface.rect.max - half;
      if ((lo.array() > hi.array()).any()) continue;
      for (int t = 0; t < o_.placement_tries; ++t) {
        const Eigen::Vector2d c(random_.uniform(lo.x(), hi.x() + 1e-9),
                                random_.uniform(lo.y(), hi.y() + 1e-9));
        const Rect rect{c - half, c + half};
        if (hits(rect, taken, kPieceGap)) continue;
        taken.push_back(rect);
        group.push_back({k.category, k.aliases, rect, surface.along_y, surface.z_max,
                         surface.z_max + k.height_m});
        break;
      }
    }
  }

  void add_group(int room, const std::vector<Piece>& pieces) {
    for (const Piece& p : pieces) {
      ObjectBox box;
      std::string name = p.category;
      std::replace(name.begin(), name.end(), ' ', '_');
      box.name = name + "_" + std::to_string(++per_category_[p.category]);
      box.category = p.category;
      box.aliases = p.aliases;
      const Eigen::Vector2d c = p.rect.centre();
      const Eigen::Vector2d size = p.rect.size();
      box.pose = {c.x(), c.y(), p.along_y ? kPi / 2.0 : 0.0};
      box.width_m = p.along_y ? size.y() : size.x();
      box.depth_m = p.along_y ? size.x() : size.y();
      box.z_min = p.z_min;
      box.z_max = p.z_max;
      plan_.geometry.objects.push_back(std::move(box));
      plan_.room_of_object.push_back(room);
      groups_.push_back(next_group_);
    }
    ++next_group_;
  }

  Floorplan& plan_;
  const FloorplanOptions& o_;
  FloorplanRandom& random_;
  std::map<std::string, int> per_category_;
  std::vector<int> groups_;
  int next_group_ = 0;
};

}  // namespace

std::vector<int> furnish_floorplan(Floorplan& plan, const FloorplanOptions& options,
                                   FloorplanRandom& random) {
  return Furnisher(plan, options, random).run();
}

}  // namespace vlpg
