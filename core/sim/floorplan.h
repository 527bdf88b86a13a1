#ifndef VLPG_CORE_SIM_FLOORPLAN_H_
#define VLPG_CORE_SIM_FLOORPLAN_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sim/world_geometry.h"

namespace vlpg {

// An axis-aligned rectangle of the map frame, metres.
struct Rect {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();

  Eigen::Vector2d centre() const { return 0.5 * (min + max); }
  Eigen::Vector2d size() const { return max - min; }
  bool contains(const Eigen::Vector2d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  // Whether the two rectangles share interior once this one is grown by 'gap_m' on every side.
  bool overlaps(const Rect& other, double gap_m = 0.0) const {
    return (min.array() - gap_m < other.max.array()).all() &&
           (other.min.array() < max.array() + gap_m).all();
  }
};

// A room of a generated floor plan: its kind picks its furniture (core/sim/furniture_catalog.h).
struct FloorplanRoom {
  std::string name;  // Unique, e.g. "bedroom 2".
  std::string kind;  // A furniture_catalog room kind, e.g. "bedroom".
  Rect walls;        // Between the centre lines of its walls.
  Rect interior;     // The floor inside its walls.
};

// A doorway: the gap between two collinear wall segments.
struct FloorplanDoor {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // Map frame, metres.
  bool wall_along_x = true;                          // The wall runs along x (else along y).
  double width_m = 0.9;                              // Clear width, metres.
};

// A generated furnished floor plan: the geometry `world generate` rasterizes, with its rooms.
struct Floorplan {
  WorldGeometry geometry;
  std::vector<FloorplanRoom> rooms;
  std::vector<FloorplanDoor> doors;
  std::vector<int> room_of_object;  // Index into 'rooms' per geometry.objects entry.
  Pose2 start;                      // Where the robot starts: the middle of the corridor.
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_FLOORPLAN_H_
