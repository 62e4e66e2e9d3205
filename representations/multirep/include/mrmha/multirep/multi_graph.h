#pragma once
// MultiGraph: the low-dimensional representations of thesis 2.5.3 joined into
// one search graph for MR-MHA* (Fig. 2.5): bipedal footsteps (FootstepGraph),
// one ladder representation per ladder of the scene (LadderGraph) and the
// crawl representation (CrawlGraph), all over one borrowed world::World,
// connected by transitions (mount and dismount a ladder, kneel down and stand
// up at the ends of a low passage) at portals built once per graph.
// Ids: local * slots() + slot (slot 0 bipedal, 1 crawl, 2 + i ladder i), no
// lock needed; representation_of() is Rep (all ladders one representation).
// Candidates: the state's own graph's, then one per transition leaving its
// representation. A transition is valid when its source is in the portal's
// region and lifts (check_transition()); its cost is a base cost + 2 |p(s) -
// p(s')|, p = anchor_point() (the joint anchor's proof rests on it).
// The ids, the portals and the transitions with their numbers: docs/multirep.md.
// Threads: successors()/evaluate_candidate() may run on several threads, each
// with its own context (make_context()); clear_states() must not run during a search.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/crawl/crawl_graph.h"
#include "mrmha/crawl/posture.h"
#include "mrmha/engine/graph.h"
#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/ladder/ladder_graph.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

namespace mrmha::robot {
class Robot;
class RobotContext;
}  // namespace mrmha::robot

namespace mrmha::multirep {

/// The representations (RepresentationId values).
enum class Rep : RepresentationId { Bipedal = 0, Ladder = 1, Crawl = 2 };
inline constexpr std::size_t kRepCount = 3;
/// "bipedal", "ladder", "crawl".
[[nodiscard]] const char* to_string(Rep r) noexcept;

enum class TransitionKind : std::uint8_t { MountLadder, DismountLadder, KneelDown, StandUp };
/// "mount_ladder", "dismount_ladder", "kneel_down", "stand_up".
[[nodiscard]] const char* to_string(TransitionKind k) noexcept;

/// A state of the joint graph; the member of its representation is set.
struct JointState {
  Rep rep = Rep::Bipedal;
  std::size_t ladder = 0;  // which ladder of the scene (rep Ladder)
  footstep::FootstepState bipedal;
  ladder::LadderState climb;
  crawl::CrawlState crawl;
};

struct TransitionParams {
  double mount_cost = 2.0;     // base cost of getting onto a ladder (> 0)
  double dismount_cost = 2.0;  // of stepping off its top onto the platform (> 0)
  double kneel_cost = 1.5;     // of going down into the crawling posture (> 0)
  double stand_cost = 1.5;     // of standing up from it (> 0)
  double region_xy = 0.12;     // metres: the source's point within this of the portal's point
  double region_yaw = 0.3;     // radians: its headings within this of the portal's heading
  /// Standing points tried in front of a ladder's foot (metres from the foot
  /// along the ladder's axis, backwards), in order: the first valid one is used.
  std::vector<double> approach_distances = {0.35, 0.40, 0.45, 0.50, 0.60};
  /// Standing points tried beyond a ladder's top (metres past the top rung along the axis), in order.
  std::vector<double> top_distances = {0.45, 0.50, 0.55, 0.60, 0.70, 0.80, 0.90};
  /// Crawl points tried outside each end of a low passage (metres from the end, outwards), in order.
  std::vector<double> passage_distances = {0.70, 0.80, 0.90, 1.00, 1.20};
};

/// Where the robot gets onto and off one ladder.
struct LadderPortal {
  std::size_t ladder = 0;                   // index into scene().ladders
  std::string name;                         // the ladder's name
  bool mount = false;                       // whether the foot side was built
  bool dismount = false;                    // whether the top side was built
  Eigen::Vector3d approach{0.0, 0.0, 0.0};  // the standing point in front of the foot (stance midpoint)
  double yaw = 0.0;                         // the ladder's yaw (heading of the mount and dismount stances)
  footstep::FootPose approach_left, approach_right;
  std::vector<ladder::LadderState> mount_states;  // targets of MountLadder, cheapest first
  ladder::LadderGoal top_region;                  // sources of DismountLadder
  Eigen::Vector3d top{0.0, 0.0, 0.0};             // the standing point beyond the top
  footstep::FootPose top_left, top_right;         // target of DismountLadder
};

/// Where the robot goes down to crawl and stands up, at one end of a low passage.
struct PassagePortal {
  std::size_t passage = 0;                 // index into scene().low_passages
  std::string name;                        // "<passage> end -1" / "<passage> end +1"
  int end = 1;                             // -1: the end behind the passage's pose along -yaw, +1: along +yaw
  Eigen::Vector3d point{0.0, 0.0, 0.0};    // standing point and crawl point (COM), on the surface there
  double inward_yaw = 0.0;                 // heading into the passage
  footstep::FootPose in_left, in_right;    // stance facing in (source of KneelDown)
  footstep::FootPose out_left, out_right;  // stance facing out (target of StandUp)
  crawl::CrawlPose crawl_in;               // target of KneelDown
  crawl::CrawlPose crawl_out;              // sources of StandUp: near this, heading out
};

/// A check a MultiGraph applies to its bipedal edges after its own (adaptive dimensionality,
/// adaptive/adaptive.h: inside a full-dimensional region an edge exists only where a full-body motion of the
/// step does). keep() runs on the search's threads at once, each with its own context (make_context()); it
/// must not change an edge's cost, so the joint anchor stays consistent.
class BipedalEdgeCheck {
 public:
  BipedalEdgeCheck() = default;
  BipedalEdgeCheck(const BipedalEdgeCheck&) = delete;
  BipedalEdgeCheck& operator=(const BipedalEdgeCheck&) = delete;
  virtual ~BipedalEdgeCheck() = default;
  [[nodiscard]] virtual std::unique_ptr<GraphContext> make_context() const = 0;
  /// Whether the bipedal edge `from` -> `to` (valid in the footstep representation) is kept.
  [[nodiscard]] virtual bool keep(const footstep::FootstepState& from, const footstep::FootstepState& to,
                                  GraphContext& ctx) const = 0;
};

struct MultiGraphParams {
  footstep::FootstepParams footstep;
  ladder::LadderParams ladder;
  crawl::CrawlParams crawl = default_multirep_crawl_params();
  TransitionParams transitions;

  /// CrawlParams with costs.distance = 2 (crawling a metre costs twice walking
  /// it, and the joint anchor needs every move to cost at least 2 |dp|).
  [[nodiscard]] static crawl::CrawlParams default_multirep_crawl_params();
};

class MultiGraph final : public Graph {
 public:
  /// Builds the three representations over `world` (all of them borrow it) for
  /// `robot`, and the portals; `world` and `robot` must outlive the graph.
  /// Throws std::invalid_argument for an invalid set or params (crawl costs.distance must be >= 2).
  MultiGraph(const world::World& world, const robot::Robot& robot, footstep::FootstepSet steps,
             MultiGraphParams params = {});
  MultiGraph(const world::World&&, const robot::Robot&, footstep::FootstepSet, MultiGraphParams = {}) = delete;
  ~MultiGraph() override;

  // --- the parts
  [[nodiscard]] footstep::FootstepGraph& bipedal() noexcept { return *bipedal_; }
  [[nodiscard]] const footstep::FootstepGraph& bipedal() const noexcept { return *bipedal_; }
  /// Whether the crawl representation exists (only for scenes with a low passage).
  [[nodiscard]] bool has_crawl() const noexcept { return crawl_ != nullptr; }
  [[nodiscard]] crawl::CrawlGraph& crawl() noexcept { return *crawl_; }
  [[nodiscard]] const crawl::CrawlGraph& crawl() const noexcept { return *crawl_; }
  [[nodiscard]] const crawl::CrawlPosture& posture() const noexcept { return posture_; }
  [[nodiscard]] std::size_t ladder_count() const noexcept { return ladders_.size(); }
  [[nodiscard]] ladder::LadderGraph& ladder(std::size_t i) { return *ladders_.at(i); }
  [[nodiscard]] const ladder::LadderGraph& ladder(std::size_t i) const { return *ladders_.at(i); }
  [[nodiscard]] const std::vector<LadderPortal>& ladder_portals() const noexcept { return ladder_portals_; }
  [[nodiscard]] const std::vector<PassagePortal>& passage_portals() const noexcept { return passage_portals_; }
  /// One line per portal side tried: built, or why not.
  [[nodiscard]] const std::vector<std::string>& portal_log() const noexcept { return portal_log_; }
  [[nodiscard]] const world::World& world() const noexcept { return world_; }
  [[nodiscard]] const world::Scene& scene() const noexcept { return world_.scene(); }
  [[nodiscard]] const robot::Robot& robot() const noexcept { return robot_; }
  [[nodiscard]] const MultiGraphParams& params() const noexcept { return params_; }

  // --- ids
  [[nodiscard]] std::size_t slots() const noexcept { return 2 + ladders_.size(); }
  [[nodiscard]] StateId joint_bipedal(StateId local) const { return join(0, local); }
  [[nodiscard]] StateId joint_crawl(StateId local) const { return join(1, local); }
  [[nodiscard]] StateId joint_ladder(std::size_t ladder, StateId local) const { return join(2 + ladder, local); }
  [[nodiscard]] Rep rep(StateId s) const noexcept;
  /// The id inside the state's own graph, and which ladder (rep Ladder).
  [[nodiscard]] StateId local(StateId s) const noexcept;
  [[nodiscard]] std::size_t ladder_of(StateId s) const noexcept;
  [[nodiscard]] JointState state(StateId s) const;

  /// Forgets every registered state of every part and registers the portals'
  /// target states again (the transitions name them). Not during a search.
  void clear_states();
  /// The check of bipedal edges (nullptr: none, the default); not during a search. The graph shares it.
  void set_bipedal_edge_check(std::shared_ptr<const BipedalEdgeCheck> check) { edge_check_ = std::move(check); }
  [[nodiscard]] const std::shared_ptr<const BipedalEdgeCheck>& bipedal_edge_check() const noexcept {
    return edge_check_;
  }
  /// Places the robot standing (footstep::FootstepGraph::add_start) and gives the joint id.
  [[nodiscard]] footstep::StartResult add_start(double x, double y, double z, double yaw);

  // --- geometry the heuristics and the validator share
  /// The anchor point of a state: bipedal the midpoint of the soles (mean
  /// height), ladder the midpoint of the two foot contacts, crawl the COM
  /// frame's origin (surface height).
  [[nodiscard]] Eigen::Vector3d anchor_point(const JointState& s) const;
  [[nodiscard]] Eigen::Vector3d anchor_point(StateId s) const { return anchor_point(state(s)); }

  /// A transition leaving `s` (candidate order), unchecked.
  struct Transition {
    TransitionKind kind = TransitionKind::MountLadder;
    std::size_t portal = 0;  // into ladder_portals() or passage_portals()
    std::size_t target = 0;  // which mount state (MountLadder); 0 otherwise
  };
  [[nodiscard]] std::vector<Transition> transitions_from(const JointState& s) const;
  /// The state a transition leads to (its id in this graph's current registry).
  [[nodiscard]] StateId transition_target(const Transition& t) const;
  /// Why a transition from `s` is invalid ("" when valid): region, lift of the source.
  [[nodiscard]] std::string check_transition(const JointState& s, const Transition& t, GraphContext& ctx) const;
  [[nodiscard]] double transition_cost(const JointState& from, const JointState& to, TransitionKind k) const;
  [[nodiscard]] double transition_base_cost(TransitionKind k) const;

  // --- Graph
  void successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const override;
  [[nodiscard]] std::unique_ptr<GraphContext> make_context() const override;
  [[nodiscard]] std::size_t state_capacity() const override;
  [[nodiscard]] bool is_valid_state(StateId s) const override;
  [[nodiscard]] double min_edge_cost() const override;
  [[nodiscard]] bool costly_edges() const override { return true; }
  [[nodiscard]] std::size_t candidate_count(StateId s) const override;
  [[nodiscard]] bool evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const override;
  [[nodiscard]] RepresentationId representation_of(StateId s) const override {
    return static_cast<RepresentationId>(rep(s));
  }
  [[nodiscard]] std::size_t representation_count() const override { return kRepCount; }
  [[nodiscard]] std::string representation_name(RepresentationId r) const override;
  [[nodiscard]] std::string describe(StateId s) const override;

 private:
  [[nodiscard]] StateId join(std::size_t slot, StateId local) const;
  [[nodiscard]] std::size_t slot_of(StateId s) const noexcept { return s.value() % slots(); }
  /// A stance standing at `at` (its height: the surface's) facing yaw that
  /// passes the footstep checks and lifts; nullopt with `why` otherwise.
  [[nodiscard]] std::optional<footstep::FootstepState> level_stance(const Eigen::Vector3d& at, double yaw,
                                                                    robot::RobotContext& ctx, std::string& why,
                                                                    const std::string& what);
  /// level_stance() at point(d) for the first d of `distances` where it passes ("standing point <d><where>").
  [[nodiscard]] std::optional<footstep::FootstepState> first_level_stance(
      const std::vector<double>& distances, const std::function<Eigen::Vector3d(double)>& point, double yaw,
      robot::RobotContext& ctx, std::string& why, const std::string& where);
  /// The mount states of a ladder portal whose approach stance is set (cheapest transition first, at most 4).
  [[nodiscard]] std::vector<ladder::LadderState> find_mount_states(const LadderPortal& p) const;
  void build_ladder_portal(std::size_t i);
  void build_passage_portals(std::size_t i);
  void register_targets();

  const world::World& world_;
  const robot::Robot& robot_;
  MultiGraphParams params_;
  std::unique_ptr<footstep::FootstepGraph> bipedal_;
  crawl::CrawlPosture posture_;
  std::unique_ptr<crawl::CrawlGraph> crawl_;
  std::vector<std::unique_ptr<ladder::LadderGraph>> ladders_;
  std::vector<LadderPortal> ladder_portals_;
  std::vector<PassagePortal> passage_portals_;
  std::vector<std::string> portal_log_;
  std::shared_ptr<const BipedalEdgeCheck> edge_check_;

  // Registered after every clear_states(): joint ids of the transitions' targets.
  std::vector<std::vector<StateId>> mount_ids_;  // [ladder portal][mount state]
  std::vector<StateId> top_ids_;                 // [ladder portal]
  std::vector<StateId> crawl_in_ids_;            // [passage portal]
  std::vector<StateId> stand_out_ids_;           // [passage portal]
};

}  // namespace mrmha::multirep
