#ifndef VLPG_CORE_PERCEPTION_ENCODER_H_
#define VLPG_CORE_PERCEPTION_ENCODER_H_

#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace vlpg {

// A vision-language encoder (CLIP or its simulated stand-in): text and images map into one
// embedding space, compared by cosine similarity (docs/architecture.md, "The interfaces").
// Implementations are immutable after construction and safe to call concurrently.
class Encoder {
 public:
  Encoder() = default;
  virtual ~Encoder() = default;
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;

  // Length of every embedding this encoder returns.
  virtual int dim() const = 0;
  // Names the embedding space; stored with every graph node, and a graph built under one id is
  // never queried under another.
  virtual std::string id() const = 0;
  // Embeds 'text', e.g. "A photo of stove". Returns a unit vector of length dim().
  virtual std::vector<float> encode_text(std::string_view text) const = 0;
  // Embeds the camera frame 'image' (8-bit BGR). Returns a unit vector of length dim().
  virtual std::vector<float> encode_image(const cv::Mat& image) const = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_ENCODER_H_
