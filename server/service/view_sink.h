#ifndef VLPG_SERVER_SERVICE_VIEW_SINK_H_
#define VLPG_SERVER_SERVICE_VIEW_SINK_H_

#include <cstdint>
#include <optional>
#include <string>

#include "core/perception/camera_frame.h"

namespace vlpg::server {

// Counters of a ViewSink since it was made (for /metrics and an activity's progress).
struct ViewSinkStats {
  std::uint64_t offered = 0;   // Frames handed to offer().
  std::uint64_t embedded = 0;  // Frames the encoder turned into an embedding.
  std::uint64_t inserted = 0;  // Of those, views the VLPG kept as new nodes (eq. 2).
  std::uint64_t dropped = 0;   // Frames replaced by a newer one before they were embedded.
  std::uint64_t failed = 0;    // Frames the encoder could not read (no pixels, bad size).
};

// What a mission knows of a frame it offers: which mission, the object it looks for and whether
// its detector saw that object there (a detection of confirmed strength, not yet lost). Graph
// upkeep reads it.
struct MissionSight {
  std::int64_t mission_id = 0;
  std::string object;
  bool object_detected = false;
};

// Where the robot's activities (missions, explorations) hand the camera frames they see at the
// node period: the owner embeds each with the graph's encoder, offers the view to the VLPG under
// its novelty rule (paper eq. 2) and links consecutive views of the robot by odometry edges.
// offer() never blocks a control cycle for long; what it keeps is committed to the store.
class ViewSink {
 public:
  ViewSink() = default;
  virtual ~ViewSink() = default;
  ViewSink(const ViewSink&) = delete;
  ViewSink& operator=(const ViewSink&) = delete;

  // 'mission' when a mission offers the frame (its views may retire stale nodes), nullopt for an
  // exploration's.
  virtual void offer(const CameraFrame& frame, const std::optional<MissionSight>& mission) = 0;
  // Returns once every frame offered before the call has been embedded and offered (or
  // dropped): an exploration's end reports the nodes it added.
  virtual void flush() = 0;
  // Starts a new odometry chain: the next kept view is not linked to the previous one (another
  // robot connection, or a jump of the robot's pose estimate).
  virtual void break_chain() = 0;
  virtual ViewSinkStats stats() const = 0;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_VIEW_SINK_H_
