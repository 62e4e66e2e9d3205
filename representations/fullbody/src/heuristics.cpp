#include "mrmha/fullbody/heuristics.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "mrmha/heuristics/dijkstra.h"
#include "mrmha/robot/stability.h"

namespace mrmha::fullbody {

using footstep::Foot;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// x-y distance of p from the region of polygon `poly` at least `margin` inside it (0 in the region).
double outside(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p, double margin) {
  return std::max(0.0, margin - robot::signed_distance_to_polygon(poly, p));
}

/// Distance from p to a polyline plus the polyline's length left after the nearest point; tail[i] is the
/// length from vertex i to the end.
double along_curve(const std::vector<Eigen::Vector3d>& c, const std::vector<double>& tail, const Eigen::Vector3d& p) {
  double best = kInf;
  double rest = 0.0;
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    const Eigen::Vector3d ab = c[i + 1] - c[i];
    const double l2 = ab.squaredNorm();
    const double t = l2 <= 0.0 ? 0.0 : std::clamp((p - c[i]).dot(ab) / l2, 0.0, 1.0);
    const double d = (p - (c[i] + t * ab)).norm();
    if (d < best) {
      best = d;
      rest = (1.0 - t) * std::sqrt(l2) + tail[i + 1];
    }
  }
  return best + rest;
}

}  // namespace

// ---------------------------------------------------------------- anchor

FullBodyAnchor::FullBodyAnchor(const FullBodyGraph& graph) : graph_(graph) {}

double FullBodyAnchor::value(std::size_t stance, bool swinging, const StateFeatures& f) const {
  const Tunnel& t = graph_.tunnel();
  const FullBodyParams& p = graph_.params();
  const double events = static_cast<double>(t.remaining_events(stance, swinging));
  const double d = outside(graph_.stance_polygon(t.steps()), f.com.head<2>(), 0.0);
  return p.contact_cost * events + p.com_weight * d;
}

double FullBodyAnchor::evaluate(StateId s) const {
  const PackedBody p = graph_.lattice_point(s);
  return value(p.stance, p.swinging != 0, p.features);
}

// ---------------------------------------------------------------- kinds

const char* to_string(FullBodyHeuristicKind k) noexcept {
  switch (k) {
    case FullBodyHeuristicKind::ComDijkstra: return "com_dijkstra";
    case FullBodyHeuristicKind::Heading: return "heading";
    case FullBodyHeuristicKind::ComEuclid: return "com_euclid";
    case FullBodyHeuristicKind::FeetEuclid: return "feet_euclid";
    case FullBodyHeuristicKind::Curve: return "curve";
    case FullBodyHeuristicKind::Steps: return "steps";
  }
  return "?";
}

std::vector<FullBodyHeuristicKind> all_fullbody_heuristics() {
  return {FullBodyHeuristicKind::ComDijkstra, FullBodyHeuristicKind::Heading, FullBodyHeuristicKind::ComEuclid,
          FullBodyHeuristicKind::FeetEuclid,  FullBodyHeuristicKind::Curve,   FullBodyHeuristicKind::Steps};
}

std::vector<FullBodyHeuristicKind> parse_fullbody_heuristics(const std::string& text) {
  std::vector<FullBodyHeuristicKind> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    bool found = false;
    for (const FullBodyHeuristicKind k : all_fullbody_heuristics())
      if (item == to_string(k)) {
        out.push_back(k);
        found = true;
      }
    if (!found)
      throw std::invalid_argument("unknown full-body heuristic '" + item +
                                  "' (expected com_dijkstra, heading, com_euclid, feet_euclid, curve or steps)");
  }
  if (out.empty()) throw std::invalid_argument("the full-body heuristic list is empty");
  return out;
}

// ---------------------------------------------------------------- fields

namespace {

world::VoxelGrid tunnel_grid(const FullBodyGraph& g, double voxel) {
  Eigen::AlignedBox3d box;
  for (const TunnelStance& s : g.tunnel().stances)
    for (const Foot f : {Foot::Left, Foot::Right}) box.extend(s.foot(f).position());
  box.min() -= Eigen::Vector3d(0.8, 0.8, 0.3);
  box.max() += Eigen::Vector3d(0.8, 0.8, 1.8);
  return world::make_voxel_grid(g.world().scene(), voxel, box);
}

}  // namespace

FullBodyFields::FullBodyFields(const FullBodyGraph& graph, FullBodyHeuristicParams params)
    : t0_(std::chrono::steady_clock::now()), params_(params), grid_(tunnel_grid(graph, params.voxel)) {
  const Tunnel& t = graph.tunnel();
  const robot::Robot& robot = graph.robot();
  // The nominal COM height above the soles.
  auto rc = robot.make_context();
  const robot::Configuration nominal = robot.nominal_configuration();
  const double sole_z = robot.end_effector_pose(nominal, graph.foot_effector(Foot::Left), *rc).translation().z();
  const double com_height = robot.center_of_mass(nominal, *rc).z() - sole_z;
  const std::size_t n = t.steps();
  for (std::size_t i = 0; i <= n; ++i) {
    const TunnelStance& s = t.stances[i];
    if (i < n) {
      const footstep::FootPose& hold = s.foot(t.stance_foot(i));
      target_com_.emplace_back(hold.x, hold.y, hold.z + com_height);
    } else {
      const Eigen::Vector3d m = s.midpoint();
      target_com_.emplace_back(m.x(), m.y(), std::max(s.left.z, s.right.z) + com_height);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Foot f = t.moving[i];
    const Eigen::Vector3d a = t.stances[i].foot(f).position();
    const Eigen::Vector3d b = t.stances[i + 1].foot(f).position();
    const double top = std::max(a.z(), b.z()) + params_.curve_apex;
    std::vector<Eigen::Vector3d> c;
    constexpr int kSamples = 20;
    for (int k = 0; k <= kSamples; ++k) {
      const double u = static_cast<double>(k) / kSamples;
      Eigen::Vector3d p = a + u * (b - a);
      p.z() += 4.0 * u * (1.0 - u) * (top - 0.5 * (a.z() + b.z()));
      c.push_back(p);
    }
    std::vector<double> tail(c.size(), 0.0);
    for (std::size_t k = c.size() - 1; k-- > 0;) tail[k] = tail[k + 1] + (c[k + 1] - c[k]).norm();
    curve_tails_.push_back(std::move(tail));
    curves_.push_back(std::move(c));
  }
  // The phase estimates and their suffix sums (heuristics.h): phase 2 i is double support at stance i (the COM
  // shift from the previous target), 2 i + 1 the swing of step i (the curve's length), 2 n the end.
  std::vector<double> est(2 * n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    est[2 * i + 1] = params_.term_weight * curve_tails_[i].front();
    if (i > 0) est[2 * i] = params_.term_weight * (target_com_[i] - target_com_[i - 1]).head<2>().norm();
  }
  est[2 * n] = params_.term_weight * (target_com_[n] - target_com_[n - 1]).head<2>().norm();
  after_.assign(2 * n + 1, 0.0);
  for (std::size_t j = 2 * n; j-- > 0;) after_[j] = after_[j + 1] + est[j + 1];
  // The 3-D Dijkstra from the goal COM over the free voxels (6-connected).
  const std::size_t cells = grid_.size();
  std::vector<heuristics::DijkstraSource> src;
  if (const auto v = grid_.index_of(target_com_.back()))
    src.push_back({static_cast<std::uint32_t>(grid_.linear(v->x, v->y, v->z)), 0.0});
  const double h = grid_.resolution();
  const int nx = grid_.nx(), ny = grid_.ny(), nz = grid_.nz();
  distance_ = heuristics::dense_dijkstra(cells, src, [&](std::uint32_t u, auto&& relax) {
    const int x = static_cast<int>(u % static_cast<std::uint32_t>(nx));
    const int y = static_cast<int>((u / static_cast<std::uint32_t>(nx)) % static_cast<std::uint32_t>(ny));
    const int z = static_cast<int>(u / static_cast<std::uint32_t>(nx * ny));
    const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& o : d) {
      const int a = x + o[0], b = y + o[1], c = z + o[2];
      if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz || grid_.occupied(a, b, c)) continue;
      relax(static_cast<std::uint32_t>(grid_.linear(a, b, c)), h);
    }
  });
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

double FullBodyFields::com_distance(const Eigen::Vector3d& p) const {
  const auto v = grid_.index_of(p);
  if (!v) return kInf;
  double best = distance_[grid_.linear(v->x, v->y, v->z)];
  if (best < kInf) return best;
  // An occupied voxel (the COM near a surface): its best free neighbour.
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int a = v->x + dx, b = v->y + dy, c = v->z + dz;
        if (grid_.in_bounds(a, b, c)) best = std::min(best, distance_[grid_.linear(a, b, c)] + grid_.resolution());
      }
  return best;
}

// ---------------------------------------------------------------- inadmissible

FullBodyHeuristic::FullBodyHeuristic(const FullBodyGraph& graph, const FullBodyFields& fields,
                                     FullBodyHeuristicKind kind)
    : graph_(graph), fields_(fields), kind_(kind) {}

double FullBodyHeuristic::value(std::size_t stance, bool swinging, const StateFeatures& f) const {
  const Tunnel& t = graph_.tunnel();
  const FullBodyHeuristicParams& P = fields_.params();
  const FullBodyParams& G = graph_.params();
  const std::size_t n = t.steps();
  const std::size_t phase = std::min(2 * stance + (swinging ? 1 : 0), 2 * n);
  const double ev = P.event_weight * static_cast<double>(t.remaining_events(stance, swinging));
  // The current phase's remaining term (the curve heuristic's): swinging, along the guiding curve; in double
  // support, the COM's way into the single-support region (at the end: into the last stance's polygon).
  auto current = [&]() {
    if (swinging) {  // along the curve, the COM kept over the stance sole's centre (room for the swing leg),
      // the sole turned to its new foothold's yaw
      const Eigen::Vector4d& sole = f.soles[static_cast<std::size_t>(t.moving[stance])];
      return P.term_weight * (along_curve(fields_.curve(stance), fields_.curve_tail(stance), sole.head<3>()) +
                              (f.com.head<2>() - fields_.target_com(stance).head<2>()).norm()) +
             P.heading_weight * std::abs(world::wrap_angle(sole[3] - t.stances[stance + 1].foot(t.moving[stance]).yaw));
    }
    if (stance < n)
      return P.term_weight *
             outside(graph_.sole_polygon(stance, t.stance_foot(stance)), f.com.head<2>(), G.stability_margin + 0.005);
    return P.term_weight * outside(graph_.stance_polygon(n), f.com.head<2>(), G.stability_margin);
  };
  switch (kind_) {
    case FullBodyHeuristicKind::Steps: return ev;
    case FullBodyHeuristicKind::Curve: return ev + current() + fields_.after(phase);
    case FullBodyHeuristicKind::Heading: {
      const double feet = world::mean_heading(f.soles[0][3], f.soles[1][3]);
      return ev + P.heading_weight * std::abs(world::wrap_angle(f.base_yaw - feet)) + current() + fields_.after(phase);
    }
    case FullBodyHeuristicKind::ComEuclid:
      return ev + P.term_weight * (f.com - fields_.target_com(std::min(stance, n))).norm() + fields_.after(phase);
    case FullBodyHeuristicKind::FeetEuclid: {
      const TunnelStance& next = t.stances[std::min(stance + 1, n)];
      double d = 0.0;
      double yaw = 0.0;
      for (const Foot ft : {Foot::Left, Foot::Right}) {
        const Eigen::Vector4d& sole = f.soles[static_cast<std::size_t>(ft)];
        d += (sole.head<3>() - next.foot(ft).position()).norm();
        yaw += std::abs(world::wrap_angle(sole[3] - next.foot(ft).yaw));
      }
      return ev + P.term_weight * d + P.heading_weight * yaw + fields_.after(std::min(2 * stance + 2, 2 * n));
    }
    case FullBodyHeuristicKind::ComDijkstra:
      // Swinging, the COM stays over the stance foot: the field's distance from there, plus the way to it.
      if (swinging && stance < n)
        return ev + P.term_weight * (fields_.com_distance(fields_.target_com(stance)) +
                                     (f.com - fields_.target_com(stance)).norm());
      return ev + P.term_weight * fields_.com_distance(f.com);
  }
  return kInf;
}

double FullBodyHeuristic::evaluate(StateId s) const {
  const PackedBody p = graph_.lattice_point(s);
  return value(p.stance, p.swinging != 0, p.features);
}

}  // namespace mrmha::fullbody
