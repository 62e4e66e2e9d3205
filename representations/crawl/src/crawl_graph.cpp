#include "mrmha/crawl/crawl_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "mrmha/robot/robot.h"

namespace mrmha::crawl {

const char* to_string(CrawlCheck c) noexcept {
  switch (c) {
    case CrawlCheck::Ok: return "ok";
    case CrawlCheck::Unsupported: return "a contact has no support surface under it";
    case CrawlCheck::MixedSupport: return "the contacts are on different support surfaces";
    case CrawlCheck::TooFar: return "move longer than max_step";
    case CrawlCheck::TooMuchTurn: return "move turns more than max_turn";
    case CrawlCheck::TooHigh: return "surface height changes more than max_rise";
    case CrawlCheck::BodyCollision: return "body in collision";
    case CrawlCheck::SweepCollision: return "swept volume in collision";
  }
  return "?";
}

std::vector<CrawlPrimitive> default_crawl_primitives() {
  const double turn = std::numbers::pi / 8.0;
  return {{0.1, 0.0, 0.0},  {0.2, 0.0, 0.0},   {-0.1, 0.0, 0.0}, {0.0, 0.1, 0.0},  {0.0, -0.1, 0.0},
          {0.0, 0.0, turn}, {0.0, 0.0, -turn}, {0.1, 0.0, turn}, {0.1, 0.0, -turn}};
}

namespace {

class CrawlContext final : public GraphContext {
 public:
  explicit CrawlContext(std::unique_ptr<world::WorldQueryContext> w) : world(std::move(w)) {}
  std::unique_ptr<world::WorldQueryContext> world;
};

std::string text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

constexpr double kEps = 1e-9;

}  // namespace

std::size_t PackedCrawlPoseHash::operator()(const PackedCrawlPose& p) const noexcept {
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](std::uint64_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6U) + (h >> 2U); };
  mix(static_cast<std::uint32_t>(p.x));
  mix(static_cast<std::uint32_t>(p.y));
  mix(static_cast<std::uint16_t>(p.th));
  mix(p.surface);
  return static_cast<std::size_t>(h);
}

CrawlGraph::CrawlGraph(const world::World& world, const robot::Robot& robot, CrawlPosture posture, CrawlParams params)
    : world_(world), robot_(robot), posture_(std::move(posture)), params_(std::move(params)) {
  const CrawlParams& p = params_;
  if (!(p.resolution > 0.0) || !std::isfinite(p.resolution) || p.headings < 1 || p.headings > 3600)
    throw std::invalid_argument("crawl graph: resolution must be finite and > 0, headings in 1..3600");
  if (!(p.costs.move > 0.0) || !std::isfinite(p.costs.move) || !(p.costs.turn >= 0.0) || !std::isfinite(p.costs.turn) ||
      !(p.costs.distance >= 1.0) || !std::isfinite(p.costs.distance))
    throw std::invalid_argument(
        "crawl graph: costs.move must be finite and > 0, costs.turn finite and >= 0, costs.distance finite and >= 1");
  if (!(p.limits.max_step > 0.0) || !(p.limits.max_turn >= 0.0) || !(p.limits.max_rise >= 0.0) ||
      !std::isfinite(p.limits.max_step) || !std::isfinite(p.limits.max_turn) || !std::isfinite(p.limits.max_rise))
    throw std::invalid_argument("crawl graph: limits must be finite, max_step > 0, max_turn and max_rise >= 0");
  if (p.sweep_samples < 1 || p.sweep_samples > 1000)
    throw std::invalid_argument("crawl graph: sweep_samples must be in 1..1000");
  if (surfaces().surfaces().size() > UINT16_MAX)
    throw std::invalid_argument("crawl graph: more than 65535 support surfaces");
  if (p.primitives.empty()) throw std::invalid_argument("crawl graph: no primitives");
  if (posture_.contacts.empty() || !(posture_.body_min.array() < posture_.body_max.array()).all())
    throw std::invalid_argument("crawl graph: the posture has no contacts or an empty body box");
  const double hstep = 2.0 * std::numbers::pi / p.headings;
  for (std::size_t k = 0; k < p.primitives.size(); ++k) {
    const CrawlPrimitive& m = p.primitives[k];
    const std::string name = "crawl graph: primitive " + std::to_string(k) + " (" + text(m.dx) + ", " + text(m.dy) +
                             ", " + text(m.dtheta) + ")";
    if (!std::isfinite(m.dx) || !std::isfinite(m.dy) || !std::isfinite(m.dtheta))
      throw std::invalid_argument(name + " is not finite");
    const double turns = m.dtheta / hstep;
    if (std::abs(turns - std::round(turns)) > 1e-6)
      throw std::invalid_argument(name + ": dtheta is not a whole number of headings (" + text(hstep) + " rad)");
    turn_steps_.push_back(static_cast<int>(std::lround(turns)));
    const double travel = std::hypot(m.dx, m.dy);
    if (travel < 0.5 * p.resolution && turn_steps_.back() == 0)
      throw std::invalid_argument(name + " does not move on the lattice");
    const double snapped = travel + p.resolution / std::sqrt(2.0);
    if (snapped > p.limits.max_step + kEps)
      throw std::invalid_argument(name + ": its travel after snapping (up to " + text(snapped) +
                                  " m) exceeds limits.max_step " + text(p.limits.max_step));
    if (std::abs(m.dtheta) > p.limits.max_turn + kEps)
      throw std::invalid_argument(name + ": |dtheta| exceeds limits.max_turn " + text(p.limits.max_turn));
  }
  for (const double x : {posture_.body_min.x(), posture_.body_max.x()}) {
    for (const double y : {posture_.body_min.y(), posture_.body_max.y()})
      corner_radius_ = std::max(corner_radius_, std::hypot(x, y));
  }
  if (p.volume_checks == world::VolumeChecks::Field) {
    try {
      field_ = &world_.field();  // built once per World, shared with every other graph over it
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("crawl graph: volume_checks 'field': the scene's distance field cannot "
                                              "be built (") +
                                  e.what() + "); use volume_checks 'fcl'");
    }
  } else if (p.volume_checks != world::VolumeChecks::Fcl) {
    throw std::invalid_argument("crawl graph: volume_checks is neither Field nor Fcl");
  }
}

CrawlGraph::~CrawlGraph() = default;

std::unique_ptr<GraphContext> CrawlGraph::make_context() const {
  return std::make_unique<CrawlContext>(world_.collision().make_context());
}

world::WorldQueryContext& CrawlGraph::world_context(GraphContext& ctx) {
  return *context_cast<CrawlContext>(ctx).world;
}

CrawlPose CrawlGraph::unpack(const PackedCrawlPose& p) const {
  CrawlPose pose;
  pose.x = p.x * params_.resolution;
  pose.y = p.y * params_.resolution;
  pose.yaw = wrap_angle(p.th * 2.0 * std::numbers::pi / params_.headings);
  pose.z = surfaces().surfaces().at(p.surface).height;
  return pose;
}

CrawlState CrawlGraph::state(StateId s) const {
  const PackedCrawlPose p = packed(s);
  CrawlState st;
  st.pose = unpack(p);
  st.surface = p.surface;
  return st;
}

std::vector<CrawlState> CrawlGraph::states(const std::vector<StateId>& path) const {
  std::vector<CrawlState> out;
  out.reserve(path.size());
  for (const StateId s : path) out.push_back(state(s));
  return out;
}

std::vector<CrawlMove> CrawlGraph::moves(const std::vector<StateId>& path) const {
  std::vector<CrawlMove> out;
  for (std::size_t i = 1; i < path.size(); ++i) {
    CrawlMove m;
    m.from = state(path[i - 1]);
    m.to = state(path[i]);
    m.cost = move_cost(m.from.pose, m.to.pose);
    m.controller_executable = controller_executable(m.from.pose, m.to.pose);
    out.push_back(m);
  }
  return out;
}

std::size_t CrawlGraph::candidate_count(StateId /*s*/) const { return params_.primitives.size(); }

std::string CrawlGraph::representation_name(RepresentationId /*r*/) const { return "crawl"; }

std::string CrawlGraph::describe(StateId s) const {
  const CrawlState st = state(s);
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << "COM (" << st.pose.x << ", " << st.pose.y << ", " << st.pose.z << ") yaw " << st.pose.yaw << " on "
    << surfaces().surfaces().at(st.surface).name;
  return o.str();
}

std::optional<world::SupportHit> CrawlGraph::support(const CrawlPose& pose, double z_min, double z_max,
                                                     CrawlCheck* why) const {
  std::optional<world::SupportHit> first;
  for (std::size_t c = 0; c < posture_.contacts.size(); ++c) {
    const Eigen::Vector3d p = posture_.contact_at(c, pose);
    const auto hit = surfaces().support_at(p.head<2>(), z_min, z_max);
    if (!hit) {
      if (why != nullptr) *why = CrawlCheck::Unsupported;
      return std::nullopt;
    }
    if (!first) {
      first = hit;
    } else if (hit->surface != first->surface) {
      if (why != nullptr) *why = CrawlCheck::MixedSupport;
      return std::nullopt;
    }
  }
  return first;
}

double CrawlGraph::move_cost(const CrawlPose& from, const CrawlPose& to) const {
  return params_.costs.move + params_.costs.distance * (to.position() - from.position()).norm() +
         params_.costs.turn * std::abs(wrap_angle(to.yaw - from.yaw));
}

bool CrawlGraph::box_hits(const Eigen::Isometry3d& frame, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                          world::WorldQueryContext& ctx) const {
  return world::box_collides(world_.collision(), field_, frame, lo, hi, ctx);
}

CrawlCheck CrawlGraph::check_pose(const CrawlPose& pose, world::WorldQueryContext& ctx) const {
  CrawlCheck why = CrawlCheck::Ok;
  const auto hit = support(pose, pose.z - 1e-6, pose.z + 1e-6, &why);
  if (!hit) return why;
  if (std::abs(hit->height - pose.z) > 1e-6) return CrawlCheck::Unsupported;
  if (box_hits(pose.transform(), posture_.body_min, posture_.body_max, ctx)) return CrawlCheck::BodyCollision;
  return CrawlCheck::Ok;
}

CrawlCheck CrawlGraph::check_move_body(const CrawlPose& from, const CrawlPose& to,
                                       world::WorldQueryContext& ctx) const {
  const CrawlLimits& lim = params_.limits;
  const Eigen::Vector2d d = to.planar() - from.planar();
  const double travel = d.norm();
  const double dth = wrap_angle(to.yaw - from.yaw);
  const double dz = to.z - from.z;
  if (travel > lim.max_step + kEps) return CrawlCheck::TooFar;
  if (std::abs(dth) > lim.max_turn + kEps) return CrawlCheck::TooMuchTurn;
  if (std::abs(dz) > lim.max_rise + kEps) return CrawlCheck::TooHigh;
  const Eigen::Vector3d& lo = posture_.body_min;
  const Eigen::Vector3d& hi = posture_.body_max;
  if (box_hits(to.transform(), lo, hi, ctx)) return CrawlCheck::BodyCollision;
  if (std::abs(dth) < 1e-12) {
    // The box in the old pose's frame, stretched over the move (the same heading throughout).
    const double c = std::cos(from.yaw);
    const double s = std::sin(from.yaw);
    const Eigen::Vector3d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), dz);
    if (box_hits(from.transform(), lo.cwiseMin(lo + local), hi.cwiseMax(hi + local), ctx))
      return CrawlCheck::SweepCollision;
    return CrawlCheck::Ok;
  }
  const int n = params_.sweep_samples;
  const double delta = (travel + corner_radius_ * std::abs(dth)) / n;
  const Eigen::Vector3d grow(0.5 * delta, 0.5 * delta, 0.0);
  for (int j = 0; j <= n; ++j) {
    const double t = static_cast<double>(j) / n;
    CrawlPose p;
    p.x = from.x + t * d.x();
    p.y = from.y + t * d.y();
    p.z = std::min(from.z, to.z);
    p.yaw = from.yaw + t * dth;
    const Eigen::Vector3d top(0.0, 0.0, std::abs(dz));
    if (box_hits(p.transform(), lo - grow, hi + grow + top, ctx)) return CrawlCheck::SweepCollision;
  }
  return CrawlCheck::Ok;
}

CrawlCheck CrawlGraph::check_move(const CrawlPose& from, const CrawlPose& to, world::WorldQueryContext& ctx) const {
  const double rise = params_.limits.max_rise;
  if (std::abs(to.z - from.z) > rise + kEps) return CrawlCheck::TooHigh;
  CrawlCheck why = CrawlCheck::Ok;
  const auto hit = support(to, to.z - 1e-6, to.z + 1e-6, &why);
  if (!hit) return why;
  if (std::abs(hit->height - to.z) > 1e-6) return CrawlCheck::Unsupported;
  return check_move_body(from, to, ctx);
}

CrawlStartResult CrawlGraph::add_start(double x, double y, double z, double yaw) {
  CrawlStartResult r;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(yaw))
    throw std::invalid_argument("CrawlGraph::add_start: non-finite start");
  const double res = params_.resolution;
  const double hstep = 2.0 * std::numbers::pi / params_.headings;
  PackedCrawlPose p;
  p.x = static_cast<std::int32_t>(std::lround(x / res));
  p.y = static_cast<std::int32_t>(std::lround(y / res));
  long t = std::lround(wrap_angle(yaw) / hstep) % params_.headings;
  if (t < 0) t += params_.headings;
  p.th = static_cast<std::int16_t>(t);
  CrawlPose pose;
  pose.x = p.x * res;
  pose.y = p.y * res;
  pose.yaw = wrap_angle(p.th * hstep);
  pose.z = z;
  CrawlCheck why = CrawlCheck::Ok;
  const auto hit = support(pose, z - 0.3, z + 0.3, &why);
  auto ctx = world_.collision().make_context();
  if (!hit) {
    r.state.pose = pose;
    const bool hits = box_hits(pose.transform(), posture_.body_min, posture_.body_max, *ctx);
    r.status = hits ? CrawlStartStatus::InCollision : CrawlStartStatus::Unsupported;
    r.message = std::string("the crawl start is invalid: ") + to_string(why) +
                (hits ? " (and the body box hits the world)" : "");
    return r;
  }
  p.surface = static_cast<std::uint16_t>(hit->surface);
  pose.z = hit->height;
  r.state.pose = pose;
  r.state.surface = hit->surface;
  const CrawlCheck c = check_pose(pose, *ctx);
  if (c != CrawlCheck::Ok) {
    r.status = c == CrawlCheck::BodyCollision ? CrawlStartStatus::InCollision : CrawlStartStatus::Unsupported;
    r.message = std::string("the crawl start is invalid: ") + to_string(c);
    return r;
  }
  r.id = intern(p);
  return r;
}

bool CrawlGraph::evaluate_candidate(StateId s, std::size_t k, GraphContext& gctx, Edge& out) const {
  const PackedCrawlPose from_p = packed(s);
  const CrawlPose from = unpack(from_p);
  const CrawlPrimitive& m = params_.primitives.at(k);
  const double c = std::cos(from.yaw);
  const double sn = std::sin(from.yaw);
  const double res = params_.resolution;
  PackedCrawlPose to_p;
  to_p.x = static_cast<std::int32_t>(std::lround((from.x + c * m.dx - sn * m.dy) / res));
  to_p.y = static_cast<std::int32_t>(std::lround((from.y + sn * m.dx + c * m.dy) / res));
  int th = (from_p.th + turn_steps_[k]) % params_.headings;
  if (th < 0) th += params_.headings;
  to_p.th = static_cast<std::int16_t>(th);
  if (to_p.x == from_p.x && to_p.y == from_p.y && to_p.th == from_p.th) return false;  // snapped onto itself
  CrawlPose to;
  to.x = to_p.x * res;
  to.y = to_p.y * res;
  to.yaw = wrap_angle(to_p.th * 2.0 * std::numbers::pi / params_.headings);
  const double rise = params_.limits.max_rise;
  const auto hit = support(to, from.z - rise - 1e-6, from.z + rise + 1e-6);
  if (!hit) return false;
  to.z = hit->height;
  if (check_move_body(from, to, world_context(gctx)) != CrawlCheck::Ok) return false;
  to_p.surface = static_cast<std::uint16_t>(hit->surface);
  out.to = intern(to_p);
  out.cost = move_cost(from, to);
  return true;
}

}  // namespace mrmha::crawl
