#ifndef VLPG_CORE_GRAPH_STALE_VIEWS_H_
#define VLPG_CORE_GRAPH_STALE_VIEWS_H_

#include <cstdint>
#include <vector>

#include "core/geometry/fov_rasterizer.h"
#include "core/graph/pose_graph.h"
#include "core/graph/viewpoint_query.h"
#include "core/map/occupancy_grid.h"

namespace vlpg {

// When a mission's views say a stored view no longer shows the mission's object where the graph
// says it is (the object was moved or taken away). A whole-embedding cosine cannot tell a change
// from a viewpoint shift (docs/robot_link.md), but the object's probability (paper eq. 3) can.
// A mission's view is "without the object" when it scores p(object) <= 'absent_probability' (an
// object in view lifts p far above that, even at a few percent of the image) and the mission's
// detector saw nothing in it; the middle of its FOV, near (where the object would fill enough of
// the image to show), is then seen without the object. A stored node that scored p(object) >=
// 'shown_probability' is stale once the mission has seen >= 'min_coverage' of the node's sight
// (its FOV, as near) without the object: the views that gave the node its p are gone. Views
// turned away or shifted leave the edges of the node's sight unseen (the object may be there),
// so a mission that stands where the node stood and looks around retires it, one passing by does
// not. Only a mission knows the object: views without one (exploration) retire nothing.
struct StaleViewOptions {
  bool enabled = true;               // Off: views are only ever added (the paper's graph).
  double shown_probability = 0.5;    // Eq. 3, in (0, 1]: the query's candidate cut.
  double absent_probability = 1e-4;  // Eq. 3, in [0, shown_probability).
  // A view without the object speaks for the middle of its camera's FOV, this wide, rad, in
  // (0, pi), and this near, m, > 0: there the object would fill enough of the image to show.
  double absent_hfov_rad = 1.05;
  double absent_range_m = 2.5;
  double min_coverage = 0.9;  // Share of the node's sight (its FOV that near), in (0, 1].

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// A mission's view offered to the graph: the object it looks for (the two prompts of eq. 3 in
// 'text', the graph's logit scale in 'logit_scale') and whether its detector saw the object.
struct MissionView {
  TextQuery text;
  double logit_scale = 100.0;
  bool object_detected = false;
};

// Eq. 3's p(object) of node 'id' of 'graph' for the two prompts of 'text' (any norm) under
// 'logit_scale'. Asserts that 'id' is a live node and the prompts have the graph's length.
double object_probability(const PoseGraph& graph, NodeId id, const TextQuery& text,
                          double logit_scale);

// The rule over the views of one mission (one object): what the mission has seen without its
// object so far, and which stored nodes that makes stale. Not thread-safe; one per mission.
class StaleViews {
 public:
  // Keeps a reference to 'map' (the graph's: the FOVs are clipped by it), which must outlive
  // this. Throws std::invalid_argument for bad 'fov' or 'options'.
  StaleViews(const OccupancyGrid& map, const FovOptions& fov, const StaleViewOptions& options);

  // Takes in the mission's view 'fresh' (validated by the caller) and returns the live nodes of
  // 'graph' it makes stale, by ascending id; none when !options.enabled.
  std::vector<NodeId> review(const PoseGraph& graph, const NodeInput& fresh,
                             const MissionView& mission);

 private:
  // Share of the sight of a node at 'camera' the mission saw without its object.
  double sight_coverage(const Pose2& camera);

  StaleViewOptions options_;
  FovRasterizer absent_;                    // The cone a view without the object speaks for.
  FovRasterizer sight_;                     // A node's sight.
  std::vector<std::uint8_t> seen_without_;  // Per map cell: seen without the object.
  std::vector<std::int32_t> scratch_;
};

// What becomes of a fresh view: eq. 2's verdict on it, and the nodes it retires.
struct ViewReview {
  InsertResult insert;
  std::vector<NodeId> retired;  // Ascending.
};

// Validates 'fresh' (throws GraphError) and reviews it: the nodes 'stale' finds when a 'mission'
// offers it (both given, or neither: nothing retired), and eq. 2's verdict, overruled when the
// view retires nodes: it is then kept even where eq. 2 calls it redundant (the node it resembled
// may be a stale one).
ViewReview review_view(const PoseGraph& graph, const NodeInput& fresh, StaleViews* stale,
                       const MissionView* mission);

}  // namespace vlpg

#endif  // VLPG_CORE_GRAPH_STALE_VIEWS_H_
