#ifndef VLPG_SERVER_CLI_DATASET_SCORE_H_
#define VLPG_SERVER_CLI_DATASET_SCORE_H_

#include <filesystem>
#include <ostream>
#include <string>

#include "server/cli/perception_options.h"

namespace vlpg::server {

// `vlpg-nav dataset score`: the held-out figures of a CLIP model on a rendered dataset.
struct DatasetScoreOptions {
  std::filesystem::path frames;  // A `dataset render` folder; required.
  std::string split = "test";    // Frames scored: "test", "train" or "all".
  // Categories are those of 'frames' that this dataset folder also holds (the world the model
  // was trained on); empty: every category of 'frames'.
  std::filesystem::path vocabulary_from;
  int max_frames = 300;          // Frames scored at most (the first of the split), >= 1.
  double present_share = 0.05;   // Objects this large count as present, image share.
  double logit_scale = 100.0;    // Paper eq. 3's scale, as the viewpoint query uses it.
  PerceptionOptions perception;  // The model (kind is forced to clip).

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// What score_dataset() measured; the fractions are over the counted cases.
struct DatasetScore {
  int frames = 0;
  int categories = 0;
  int present_cases = 0;                // (frame, category) with share >= present_share.
  int absent_cases = 0;                 // (frame, category) not in view at all.
  double p_present_above_0_9 = 0.0;     // Share of present cases with p(object) > 0.9.
  double p_absent_below_0_1 = 0.0;      // Share of absent cases with p(object) < 0.1.
  double detection_recall = 0.0;        // Present cases whose box centre lies in an instance's box.
  double median_centre_error_px = 0.0;  // Box centre to the nearest instance's box centre.
  double mean_iou = 0.0;                // With the best-overlapping instance, present cases.
  double false_positives_per_frame = 0.0;  // Boxes returned for absent categories.
  double encode_image_ms = 0.0;            // Mean wall time of one image embedding.
  double detect_ms = 0.0;                  // Mean wall time of one detection (text cached).
  double encode_image_cpu_ms = 0.0;        // The same as the thread's CPU time (what a free
  double detect_cpu_ms = 0.0;              // core would take; wall time counts neighbours).
};

// Scores the model of options.perception on the frames of options.frames (see DatasetScore);
// progress goes to 'progress'. Throws on unreadable frames or a bad model (UsageError).
DatasetScore score_dataset(const DatasetScoreOptions& options, std::ostream& progress);

// The figures as a Markdown table, with the command's settings.
std::string format_dataset_score(const DatasetScore& score, const DatasetScoreOptions& options);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_DATASET_SCORE_H_
