#ifndef VLPG_CORE_MAP_MAP_IO_H_
#define VLPG_CORE_MAP_MAP_IO_H_

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/map/occupancy_grid.h"

namespace vlpg {

// A map file that cannot be read or written. 'file' is the offending file (the YAML or its image)
// and 'field' the YAML key or image part at fault (empty when the whole file is at fault).
class MapIoError : public std::runtime_error {
 public:
  MapIoError(std::filesystem::path file, std::string field, const std::string& message);

  const std::filesystem::path& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::filesystem::path file_;
  std::string field_;
};

// Loads a ROS map_server map: the YAML at 'yaml_path' (flat 'key: value' lines, '#' comments,
// quoted strings, '[x, y, yaw]' lists) with the keys image, resolution, origin, negate,
// occupied_thresh, free_thresh and the optional mode (trinary (default) | scale | raw). Unknown or
// repeated keys are errors. 'image' is a binary (P5) or ASCII (P2) PGM, relative to the YAML's
// folder unless absolute. A pixel v (of maxval m) has occupancy p = (m - v) / m, or v / m when
// negate; p > occupied_thresh gives 100, p < free_thresh gives 0, otherwise -1 (trinary) or the
// rounded 100 * (p - free_thresh) / (occupied_thresh - free_thresh) (scale). Raw mode stores v
// (after negate) as is: 0..100, or 255 for unknown. PGM row 0 is the top of the map. The size,
// resolution and origin must be within MapLimits (core/map/map_limits.h).
// Throws MapIoError naming the file, the field and the offending value.
OccupancyGrid load_map_server_yaml(const std::filesystem::path& yaml_path);

// Writes 'grid' as a map_saver map: the YAML at 'yaml_path' and, next to it, a P5 PGM of the same
// stem. Unknown cells are written 205, cells <= 19 (free_thresh 0.196) 254, cells >= 65
// (occupied_thresh 0.65) 0 and other values 205, with negate 0: a trinary grid round-trips
// exactly through load_map_server_yaml. Throws MapIoError when a file cannot be written.
void save_map_server_yaml(const OccupancyGrid& grid, const std::filesystem::path& yaml_path);

}  // namespace vlpg

#endif  // VLPG_CORE_MAP_MAP_IO_H_
