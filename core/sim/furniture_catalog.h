#ifndef VLPG_CORE_SIM_FURNITURE_CATALOG_H_
#define VLPG_CORE_SIM_FURNITURE_CATALOG_H_

#include <string>
#include <vector>

namespace vlpg {

// Where the floor-plan generator puts a piece of furniture in its room.
enum class Placement {
  kWall,     // Back against a wall, on the floor.
  kCentre,   // Free-standing, away from the walls.
  kMounted,  // On a wall above the floor (a TV, a painting): occupies no floor cell.
  kCeiling,  // Hanging from the ceiling at the room's centre.
  kShelves,  // An open shelving unit against a wall: a back panel and boards that hold objects.
};

// A small object that stands on furniture (a kettle on a counter, a lamp on a night stand).
struct SmallObjectKind {
  std::string category;
  std::vector<std::string> aliases;
  double width_m, depth_m, height_m;  // Upright box, metres.
};

// A furniture category with plausible sizes (uniform in [min, max]) and heights, metres.
struct FurnitureKind {
  std::string category;
  std::vector<std::string> aliases;
  Placement placement;
  double min_width_m, max_width_m;  // Along the wall it stands at (or its longer side).
  double min_depth_m, max_depth_m;  // Away from that wall.
  double z_min_m, z_max_m;          // Height range above the floor.
  int min_count, max_count;         // Instances per room, uniform.
  std::vector<std::string> holds;   // Small-object categories that may stand on it.
};

// The furniture of a room kind ("living room", "kitchen", ...), in placement order (big first,
// so that small pieces fill what is left). Throws std::invalid_argument for an unknown kind.
const std::vector<FurnitureKind>& furniture_of(const std::string& room_kind);

// Every room kind furniture_of() knows, the living room and the kitchen first.
const std::vector<std::string>& room_kinds();

// The small object of 'category'; throws std::invalid_argument for an unknown one.
const SmallObjectKind& small_object(const std::string& category);

// Floor clutter any room may get (a box, a backpack, shoes).
const std::vector<SmallObjectKind>& floor_clutter();

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_FURNITURE_CATALOG_H_
