#include "core/map/map_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/map/map_limits.h"

namespace vlpg {
namespace {

namespace fs = std::filesystem;

// map_saver conventions (ROS map_server / nav2_map_server), written by save_map_server_yaml.
constexpr std::uint8_t kSavedOccupiedPixel = 0;
constexpr std::uint8_t kSavedFreePixel = 254;
constexpr std::uint8_t kSavedUnknownPixel = 205;
constexpr double kSavedOccupiedThresh = 0.65;
constexpr double kSavedFreeThresh = 0.196;
// A raw-mode pixel of this value is an unknown cell (the int8 -1 stored as a byte).
constexpr int kRawUnknownPixel = 255;

enum class MapMode { kTrinary, kScale, kRaw };

struct MapParameters {
  fs::path image;
  double resolution = 0.0;
  Pose2 origin;
  bool negate = false;
  double occupied_thresh = 0.0;
  double free_thresh = 0.0;
  MapMode mode = MapMode::kTrinary;
};

struct PgmImage {
  int width = 0;
  int height = 0;
  int maxval = 0;
  std::vector<std::uint8_t> pixels;  // Row-major, row 0 at the top.
};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// Drops a '#' comment that is not inside a quoted string.
std::string_view strip_comment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return line.substr(0, i);
    }
  }
  return line;
}

std::string read_file(const fs::path& path, const std::string& field) {
  // A folder opens but throws std::ios_failure on the first read; devices and pipes may never end.
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw MapIoError(path, field, "'" + path.string() + "' is not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapIoError(path, field, "cannot open file '" + path.string() + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Returns the 'key: value' pairs of 'text' with the values trimmed and unquoted.
std::map<std::string, std::string> parse_flat_yaml(const std::string& text, const fs::path& file) {
  std::map<std::string, std::string> fields;
  std::istringstream lines(text);
  std::string raw_line;
  for (int line_number = 1; std::getline(lines, raw_line); ++line_number) {
    const std::string_view line = trim(strip_comment(raw_line));
    if (line.empty() || line == "---") continue;
    const auto colon = line.find(':');
    const std::string key(trim(line.substr(0, colon == std::string_view::npos ? 0 : colon)));
    if (colon == std::string_view::npos || key.empty()) {
      throw MapIoError(file, "",
                       "line " + std::to_string(line_number) + ": expected 'key: value', got '" +
                           std::string(line) + "'");
    }
    std::string_view value = trim(line.substr(colon + 1));
    if (!value.empty() && (value.front() == '"' || value.front() == '\'')) {
      if (value.size() < 2 || value.back() != value.front()) {
        throw MapIoError(file, key, "unterminated quoted string " + std::string(value));
      }
      value = value.substr(1, value.size() - 2);
    }
    if (!fields.emplace(key, std::string(value)).second) {
      throw MapIoError(file, key, "key '" + key + "' appears twice");
    }
  }
  return fields;
}

double parse_double(std::string_view text, const fs::path& file, const std::string& field) {
  std::string_view s = trim(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
    throw MapIoError(file, field, field + ": '" + std::string(text) + "' is not a finite number");
  }
  return value;
}

Pose2 parse_origin(std::string_view text, const fs::path& file) {
  const std::string_view s = trim(text);
  if (s.size() < 2 || s.front() != '[' || s.back() != ']') {
    throw MapIoError(file, "origin",
                     "origin: '" + std::string(text) + "' is not a [x, y, yaw] list");
  }
  std::vector<double> values;
  std::string_view rest = s.substr(1, s.size() - 2);
  for (std::size_t comma; (comma = rest.find(',')) != std::string_view::npos;) {
    values.push_back(parse_double(rest.substr(0, comma), file, "origin"));
    rest.remove_prefix(comma + 1);
  }
  values.push_back(parse_double(rest, file, "origin"));
  if (values.size() != 3) {
    throw MapIoError(file, "origin",
                     "origin: '" + std::string(text) + "' has " + std::to_string(values.size()) +
                         " values, expected 3 [x, y, yaw]");
  }
  return {values[0], values[1], values[2]};
}

bool parse_negate(const std::string& text, const fs::path& file) {
  if (text == "0" || text == "false") return false;
  if (text == "1" || text == "true") return true;
  throw MapIoError(file, "negate", "negate: '" + text + "' is not 0 or 1");
}

MapMode parse_mode(const std::string& text, const fs::path& file) {
  if (text == "trinary") return MapMode::kTrinary;
  if (text == "scale") return MapMode::kScale;
  if (text == "raw") return MapMode::kRaw;
  throw MapIoError(file, "mode", "mode: '" + text + "' is not trinary, scale or raw");
}

const std::string& required(const std::map<std::string, std::string>& fields,
                            const std::string& key, const fs::path& file) {
  const auto it = fields.find(key);
  if (it == fields.end()) throw MapIoError(file, key, "missing required key '" + key + "'");
  return it->second;
}

void check_unit_interval(double value, const fs::path& file, const std::string& field) {
  if (value < 0.0 || value > 1.0) {
    throw MapIoError(file, field, field + ": " + std::to_string(value) + " is outside [0, 1]");
  }
}

MapParameters parse_parameters(const std::map<std::string, std::string>& fields,
                               const fs::path& file) {
  static constexpr std::array kKnownKeys = {"image",           "resolution",  "origin", "negate",
                                            "occupied_thresh", "free_thresh", "mode"};
  for (const auto& [key, value] : fields) {
    if (std::find(kKnownKeys.begin(), kKnownKeys.end(), key) == kKnownKeys.end()) {
      throw MapIoError(file, key, "unknown key '" + key + "'");
    }
  }
  MapParameters p;
  p.image = required(fields, "image", file);
  if (p.image.empty()) throw MapIoError(file, "image", "image: the file name is empty");
  if (p.image.is_relative()) p.image = file.parent_path() / p.image;
  p.resolution = parse_double(required(fields, "resolution", file), file, "resolution");
  if (p.resolution <= 0.0) {
    throw MapIoError(file, "resolution",
                     "resolution: " + std::to_string(p.resolution) + " must be positive");
  }
  p.origin = parse_origin(required(fields, "origin", file), file);
  p.negate = parse_negate(required(fields, "negate", file), file);
  p.occupied_thresh =
      parse_double(required(fields, "occupied_thresh", file), file, "occupied_thresh");
  p.free_thresh = parse_double(required(fields, "free_thresh", file), file, "free_thresh");
  check_unit_interval(p.occupied_thresh, file, "occupied_thresh");
  check_unit_interval(p.free_thresh, file, "free_thresh");
  if (p.free_thresh >= p.occupied_thresh) {
    throw MapIoError(file, "free_thresh",
                     "free_thresh: " + std::to_string(p.free_thresh) +
                         " must be below occupied_thresh " + std::to_string(p.occupied_thresh));
  }
  if (const auto it = fields.find("mode"); it != fields.end())
    p.mode = parse_mode(it->second, file);
  return p;
}

// Reads the next header integer of a PGM at 'pos', skipping whitespace and '#' comments.
int read_pgm_header_int(const std::string& bytes, std::size_t& pos, const fs::path& file,
                        const std::string& what) {
  while (pos < bytes.size()) {
    if (bytes[pos] == '#') {
      while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
    } else if (std::isspace(static_cast<unsigned char>(bytes[pos])) != 0) {
      ++pos;
    } else {
      break;
    }
  }
  int value = 0;
  const auto [end, ec] = std::from_chars(bytes.data() + pos, bytes.data() + bytes.size(), value);
  if (ec != std::errc()) throw MapIoError(file, "image", "PGM " + what + " is missing or invalid");
  pos = static_cast<std::size_t>(end - bytes.data());
  return value;
}

PgmImage read_pgm(const fs::path& file) {
  const std::string bytes = read_file(file, "image");
  const bool binary = bytes.starts_with("P5");
  if (!binary && !bytes.starts_with("P2")) {
    throw MapIoError(file, "image", "not a P5 or P2 PGM (magic '" + bytes.substr(0, 2) + "')");
  }
  std::size_t pos = 2;
  PgmImage image;
  image.width = read_pgm_header_int(bytes, pos, file, "width");
  image.height = read_pgm_header_int(bytes, pos, file, "height");
  image.maxval = read_pgm_header_int(bytes, pos, file, "maxval");
  if (image.width <= 0 || image.height <= 0 || image.maxval <= 0 || image.maxval > 255) {
    throw MapIoError(file, "image",
                     "PGM size " + std::to_string(image.width) + " x " +
                         std::to_string(image.height) + " or maxval " +
                         std::to_string(image.maxval) + " unsupported (8-bit only)");
  }
  const auto n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (n > bytes.size()) {  // Every pixel takes a byte or more: refuse before allocating them.
    throw MapIoError(file, "image",
                     "PGM declares " + std::to_string(image.width) + " x " +
                         std::to_string(image.height) + " pixels, the file holds " +
                         std::to_string(bytes.size()) + " bytes");
  }
  image.pixels.resize(n);
  if (binary) {
    // Exactly one whitespace byte separates the header from the raster.
    if (pos >= bytes.size() || std::isspace(static_cast<unsigned char>(bytes[pos])) == 0) {
      throw MapIoError(file, "image", "PGM header is not followed by a whitespace byte");
    }
    ++pos;
    if (bytes.size() < pos + n) {
      throw MapIoError(file, "image",
                       "PGM raster holds " + std::to_string(bytes.size() - pos) +
                           " bytes, expected " + std::to_string(n));
    }
    std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(pos), n, image.pixels.begin());
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const int v = read_pgm_header_int(bytes, pos, file, "pixel " + std::to_string(i));
      if (v < 0 || v > image.maxval) {
        throw MapIoError(
            file, "image",
            "PGM pixel " + std::to_string(i) + " = " + std::to_string(v) + " exceeds maxval");
      }
      image.pixels[i] = static_cast<std::uint8_t>(v);
    }
  }
  return image;
}

// Returns the cell value of pixel 'v', or nullopt if it is not representable (raw mode).
std::optional<std::int8_t> cell_of_pixel(int v, int maxval, const MapParameters& p) {
  const int shade = p.negate ? maxval - v : v;
  if (p.mode == MapMode::kRaw) {
    if (shade == kRawUnknownPixel) return OccupancyGrid::kUnknown;
    if (shade > OccupancyGrid::kOccupied) return std::nullopt;
    return static_cast<std::int8_t>(shade);
  }
  const double occupancy = static_cast<double>(maxval - shade) / maxval;
  if (occupancy > p.occupied_thresh) return OccupancyGrid::kOccupied;
  if (occupancy < p.free_thresh) return OccupancyGrid::kFree;
  if (p.mode == MapMode::kTrinary) return OccupancyGrid::kUnknown;
  const double ratio = (occupancy - p.free_thresh) / (p.occupied_thresh - p.free_thresh);
  return static_cast<std::int8_t>(std::lround(ratio * OccupancyGrid::kOccupied));
}

std::vector<std::int8_t> cells_of_image(const PgmImage& image, const MapParameters& p) {
  std::array<std::optional<std::int8_t>, 256> lookup;
  for (int v = 0; v <= image.maxval; ++v)
    lookup[static_cast<std::size_t>(v)] = cell_of_pixel(v, image.maxval, p);
  std::vector<std::int8_t> cells(image.pixels.size());
  const auto w = static_cast<std::size_t>(image.width);
  for (std::size_t row = 0; row < static_cast<std::size_t>(image.height); ++row) {
    const std::size_t y = static_cast<std::size_t>(image.height) - 1 - row;  // PGM top -> y up.
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint8_t v = image.pixels[row * w + x];
      if (!lookup[v]) {
        throw MapIoError(p.image, "image",
                         "pixel (" + std::to_string(x) + ", " + std::to_string(row) +
                             ") = " + std::to_string(v) + " is above maxval " +
                             std::to_string(image.maxval) + " or, in raw mode, not 0..100 or 255");
      }
      cells[y * w + x] = *lookup[v];
    }
  }
  return cells;
}

std::string format_double(double value) {
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), end);
}

std::uint8_t saved_pixel_of_cell(std::int8_t cell) {
  if (cell < 0) return kSavedUnknownPixel;
  if (cell < kSavedFreeThresh * OccupancyGrid::kOccupied) return kSavedFreePixel;
  if (cell >= kSavedOccupiedThresh * OccupancyGrid::kOccupied) return kSavedOccupiedPixel;
  return kSavedUnknownPixel;
}

void write_file(const fs::path& path, const std::string& bytes, const std::string& field) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw MapIoError(path, field, "cannot write file '" + path.string() + "'");
}

}  // namespace

MapIoError::MapIoError(std::filesystem::path file, std::string field, const std::string& message)
    : std::runtime_error(file.string() + (field.empty() ? "" : " [" + field + "]") + ": " +
                         message),
      file_(std::move(file)),
      field_(std::move(field)) {}

OccupancyGrid load_map_server_yaml(const std::filesystem::path& yaml_path) {
  const MapParameters p =
      parse_parameters(parse_flat_yaml(read_file(yaml_path, ""), yaml_path), yaml_path);
  const PgmImage image = read_pgm(p.image);
  if (const auto v = check_map_limits(image.width, image.height, p.resolution, p.origin)) {
    // The YAML's keys: origin is one list, the size is the image's.
    const bool size = v->field == "width" || v->field == "height";
    throw MapIoError(size ? p.image : yaml_path,
                     size ? "image" : v->field.substr(0, v->field.find('.')), v->message);
  }
  return OccupancyGrid(image.width, image.height, p.resolution, p.origin, cells_of_image(image, p));
}

void save_map_server_yaml(const OccupancyGrid& grid, const std::filesystem::path& yaml_path) {
  if (yaml_path.extension() == ".pgm" || yaml_path.filename().empty()) {
    throw MapIoError(yaml_path, "image", "the YAML path must not be a .pgm or a folder");
  }
  const fs::path image_path = fs::path(yaml_path).replace_extension(".pgm");
  std::string pgm = "P5\n# CREATOR: vlpg-nav save_map_server_yaml " +
                    format_double(grid.resolution()) + " m/pix\n" + std::to_string(grid.width()) +
                    " " + std::to_string(grid.height()) + "\n255\n";
  const auto w = static_cast<std::size_t>(grid.width());
  const auto h = static_cast<std::size_t>(grid.height());
  const std::size_t header = pgm.size();
  pgm.resize(header + w * h);
  for (std::size_t row = 0; row < h; ++row) {
    const std::size_t y = h - 1 - row;
    for (std::size_t x = 0; x < w; ++x) {
      pgm[header + row * w + x] = static_cast<char>(saved_pixel_of_cell(grid.data()[y * w + x]));
    }
  }
  write_file(image_path, pgm, "image");
  const Pose2& o = grid.origin();
  const std::string yaml = "image: " + image_path.filename().string() +
                           "\nmode: trinary\nresolution: " + format_double(grid.resolution()) +
                           "\norigin: [" + format_double(o.x) + ", " + format_double(o.y) + ", " +
                           format_double(o.theta) +
                           "]\nnegate: 0\noccupied_thresh: " + format_double(kSavedOccupiedThresh) +
                           "\nfree_thresh: " + format_double(kSavedFreeThresh) + "\n";
  write_file(yaml_path, yaml, "");
}

}  // namespace vlpg
