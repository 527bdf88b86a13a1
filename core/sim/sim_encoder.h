#ifndef VLPG_CORE_SIM_SIM_ENCODER_H_
#define VLPG_CORE_SIM_SIM_ENCODER_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/perception/encoder.h"
#include "core/sim/camera_view.h"
#include "core/sim/concept_space.h"
#include "core/sim/sim_encoder_options.h"
#include "core/sim/world.h"

namespace vlpg {

// The simulator's stand-in for CLIP (docs/architecture.md, "Choices the paper leaves open"). It
// knows what the camera sees rather than its pixels, so views are embedded by encode_view();
// encode_image() throws. A view embeds as the normalized sum of
//   (room_weight + wall_weight * uncovered^share_exponent) * room()
//   + sum over the objects the camera really sees (CameraView.objects, occlusion applied) of
//     image_share^share_exponent * concept of the object's category,
// then Gaussian noise seeded by the caller. The exponent (< 1) compresses shares the way CLIP
// still notices a small object in a busy image; walls and floor look like "something else".
// Text: "A photo of {object}" embeds as the object's concept (ConceptSpace), "A photo of
// something else" as room().
class SimEncoder final : public Encoder {
 public:
  // 'objects' (a world's) give the known categories and aliases.
  SimEncoder(const std::vector<WorldObject>& objects, SimEncoderOptions options);

  int dim() const override { return space_.dim(); }
  // "sim-concept-v2/d<dim>/s<seed>/<digest of options and vocabulary>".
  std::string id() const override { return id_; }
  std::vector<float> encode_text(std::string_view text) const override;
  // Throws std::logic_error: the simulated encoder embeds camera views, not pixels.
  std::vector<float> encode_image(const cv::Mat& image) const override;

  // Embeds 'view' of 'world' (its object indices index world.objects); 'noise_seed' seeds the
  // noise, so one view under one seed always embeds alike. Throws std::invalid_argument when an
  // object index is outside 'world'.
  std::vector<float> encode_view(const CameraView& view, const World& world,
                                 std::uint64_t noise_seed) const;

 private:
  SimEncoderOptions options_;
  ConceptSpace space_;
  std::string id_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_SIM_ENCODER_H_
