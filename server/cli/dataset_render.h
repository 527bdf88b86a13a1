#ifndef VLPG_SERVER_CLI_DATASET_RENDER_H_
#define VLPG_SERVER_CLI_DATASET_RENDER_H_

#include <cstdint>
#include <filesystem>
#include <ostream>

#include "core/geometry/camera_model.h"

namespace vlpg::server {

// `vlpg-nav dataset render`: camera frames of a world with their ground truth, for training and
// scoring an image model of the simulator (docs/sim_clip_model.md).
struct DatasetRenderOptions {
  std::filesystem::path world = "server/worlds/two_bedroom_house";  // World folder.
  std::filesystem::path out;  // Dataset folder: frames/, masks/, labels.jsonl; required.
  int frames = 1000;          // Frames to render, >= 1.
  std::uint64_t seed = 1;     // Seeds every pose, so one seed always gives the same frames.
  // Share of the frames taken along an exploration trajectory (the views a robot really has);
  // the rest at uniformly random reachable poses, in [0, 1].
  double trajectory_fraction = 0.3;
  // Poses are split by square tiles of this side so test poses are not neighbours of training
  // poses, m, > 0.
  double split_tile_m = 1.5;
  double test_fraction = 0.2;  // Share of the tiles whose poses form the test split, in [0, 1].
  CameraOptions camera;        // The camera, as exploration and missions use it.

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// Renders options.frames frames of options.world into options.out: frames/NNNNNN.png (8-bit
// BGR, what the camera sees), masks/NNNNNN.png (8-bit, object index + 1 per pixel, 0 for wall,
// floor and ceiling) and labels.jsonl (one line per frame: pose, split, source and every visible
// object with category, aliases, image share, pixel box and occluded share). Progress goes to
// 'progress'. Returns the number of frames written. Throws on a bad world or options.
int render_dataset(const DatasetRenderOptions& options, std::ostream& progress);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_DATASET_RENDER_H_
