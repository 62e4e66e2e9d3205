#include "mrmha/crawl/validator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrmha/world/text.h"

namespace mrmha::crawl {

namespace {

/// A number for messages: 6 decimals, trailing zeros dropped ("0.412", "0.25", "2").
std::string trimmed(double v) { return world::trimmed_text(v); }
using world::pose_text;

void add(CrawlValidationReport& rep, std::size_t index, std::string what) {
  rep.ok = false;
  rep.violations.push_back({index, std::move(what)});
}

/// The heading change from a to b in (-pi, pi].
double turn(double a, double b) {
  double d = std::fmod(b - a, 2.0 * std::numbers::pi);
  if (d > std::numbers::pi) d -= 2.0 * std::numbers::pi;
  if (d <= -std::numbers::pi) d += 2.0 * std::numbers::pi;
  return d;
}

}  // namespace

std::string CrawlValidationReport::summary() const {
  std::string out;
  for (const CrawlViolation& v : violations) out += v.what + "\n";
  return out;
}

CrawlPlanValidator::CrawlPlanValidator(world::WorldHolder world, const robot::Robot& robot, CrawlPosture posture,
                                       CrawlLimits limits, CrawlValidateOptions options)
    : world_(std::move(world)),
      robot_(robot),
      posture_(std::move(posture)),
      limits_(limits),
      options_(std::move(options)),
      ctx_(robot.make_context(&world_.get().collision())),
      wctx_(world_.get().collision().make_context()) {
  if (!(options_.sweep_spacing > 0.0) || !std::isfinite(options_.sweep_spacing))
    throw std::invalid_argument("crawl validator: sweep_spacing must be finite and > 0");
}

CrawlPlanValidator::~CrawlPlanValidator() = default;

bool CrawlPlanValidator::box_free(const CrawlPose& pose, double grow, double extra_top) const {
  const Eigen::Vector3d lo = posture_.body_min - Eigen::Vector3d(grow, grow, 0.0);
  const Eigen::Vector3d hi = posture_.body_max + Eigen::Vector3d(grow, grow, extra_top);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(pose.position());
  t.rotate(Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()));
  t.translate(0.5 * (lo + hi));
  return !world_.get().collision().box_collides(hi - lo, t, *wctx_);
}

void CrawlPlanValidator::check_state(const CrawlState& st, std::size_t i, CrawlValidationReport& rep) const {
  const std::string where = "state " + std::to_string(i) + " " + pose_text(st.pose);
  if (!st.pose.position().allFinite() || !std::isfinite(st.pose.yaw)) {
    add(rep, i, where + ": not finite");
    return;
  }
  const std::vector<world::SupportSurface>& all = world_.get().surfaces().surfaces();
  if (st.surface >= all.size()) {
    add(rep, i,
        where + ": surface index " + std::to_string(st.surface) + " out of range (" + std::to_string(all.size()) +
            " surfaces)");
    return;
  }
  const world::SupportSurface& surf = all[st.surface];
  if (std::abs(surf.height - st.pose.z) > options_.height_tolerance) {
    add(rep, i,
        where + ": z " + trimmed(st.pose.z) + " is not the height " + trimmed(surf.height) + " of " + surf.name);
    return;
  }
  const double c = std::cos(st.pose.yaw);
  const double s = std::sin(st.pose.yaw);
  for (const CrawlContact& ct : posture_.contacts) {
    const Eigen::Vector2d p(st.pose.x + c * ct.point.x() - s * ct.point.y(),
                            st.pose.y + s * ct.point.x() + c * ct.point.y());
    if (!surf.contains(p, world::SupportSurfaces::kEdgeTolerance)) {
      add(rep, i,
          where + ": contact " + ct.name + " at (" + trimmed(p.x()) + ", " + trimmed(p.y()) + ") is off " + surf.name);
      continue;
    }
    const auto hit = world_.get().surfaces().support_at(p, st.pose.z - options_.height_tolerance,
                                                        st.pose.z + options_.height_tolerance);
    if (!hit || hit->surface != st.surface)
      add(rep, i,
          where + ": contact " + ct.name + " at (" + trimmed(p.x()) + ", " + trimmed(p.y()) + ") is not supported by " +
              surf.name + (hit ? " (" + all[hit->surface].name + " is)" : " (something stands on it)"));
  }
  if (!box_free(st.pose, 0.0, 0.0)) add(rep, i, where + ": the body box hits the world");
  if (options_.lift) {
    const CrawlLiftResult r = lift_crawl_state(robot_, posture_, st.pose, *ctx_, options_.lift_options);
    if (r.ok()) {
      ++rep.lifted;
      rep.min_stability_margin = std::min(rep.min_stability_margin, r.stability_margin);
    } else {
      add(rep, i, where + ": lift failed (" + to_string(r.failure) + "): " + r.message);
    }
  }
}

void CrawlPlanValidator::check_move(const CrawlState& a, const CrawlState& b, std::size_t i,
                                    CrawlValidationReport& rep) const {
  const std::string where = "move " + std::to_string(i);
  const double dx = b.pose.x - a.pose.x;
  const double dy = b.pose.y - a.pose.y;
  const double dz = b.pose.z - a.pose.z;
  const double travel = std::sqrt(dx * dx + dy * dy);
  const double dth = turn(a.pose.yaw, b.pose.yaw);
  const double tol = options_.tolerance;
  bool limits_ok = true;
  if (travel > limits_.max_step + tol) {
    add(rep, i, where + ": planar travel " + trimmed(travel) + " > max_step " + trimmed(limits_.max_step));
    limits_ok = false;
  }
  if (std::abs(dth) > limits_.max_turn + tol) {
    add(rep, i, where + ": heading change " + trimmed(dth) + " exceeds max_turn " + trimmed(limits_.max_turn));
    limits_ok = false;
  }
  if (std::abs(dz) > limits_.max_rise + tol) {
    add(rep, i, where + ": height change " + trimmed(dz) + " exceeds max_rise " + trimmed(limits_.max_rise));
    limits_ok = false;
  }
  if (!limits_ok) return;  // no sweep for a move the controller cannot make
  // The fastest point of the box: its farthest corner from the COM axis.
  double radius = 0.0;
  for (const double x : {posture_.body_min.x(), posture_.body_max.x()}) {
    for (const double y : {posture_.body_min.y(), posture_.body_max.y()}) radius = std::max(radius, std::hypot(x, y));
  }
  const double path = travel + radius * std::abs(dth);
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(path / options_.sweep_spacing)));
  const double grow = 0.5 * path / static_cast<double>(n);
  for (std::size_t j = 0; j <= n; ++j) {
    const double t = static_cast<double>(j) / static_cast<double>(n);
    CrawlPose p;
    p.x = a.pose.x + t * dx;
    p.y = a.pose.y + t * dy;
    p.z = std::min(a.pose.z, b.pose.z);
    p.yaw = a.pose.yaw + t * dth;
    ++rep.sweep_boxes;
    if (!box_free(p, grow, std::abs(dz))) {
      add(rep, i, where + ": the swept volume hits the world at " + trimmed(t) + " of the move " + pose_text(p));
      return;
    }
  }
}

CrawlValidationReport CrawlPlanValidator::validate(const std::vector<CrawlState>& states) const {
  CrawlValidationReport rep;
  rep.min_stability_margin = std::numeric_limits<double>::infinity();
  if (states.empty()) {
    add(rep, 0, "empty plan");
    return rep;
  }
  for (std::size_t i = 0; i < states.size(); ++i) {
    check_state(states[i], i, rep);
    if (i > 0) {
      ++rep.moves;
      check_move(states[i - 1], states[i], i, rep);
    }
  }
  return rep;
}

CrawlValidationReport validate_crawl_plan(const world::Scene& scene, const robot::Robot& robot,
                                          const CrawlPosture& posture, const std::vector<CrawlState>& states,
                                          const CrawlLimits& limits, const CrawlValidateOptions& options) {
  return CrawlPlanValidator(scene, robot, posture, limits, options).validate(states);
}

double crawl_plan_cost(const CrawlCosts& costs, const std::vector<CrawlState>& states) {
  double sum = 0.0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    const CrawlPose& a = states[i - 1].pose;
    const CrawlPose& b = states[i].pose;
    const double d = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z));
    sum += costs.move + costs.distance * d + costs.turn * std::abs(turn(a.yaw, b.yaw));
  }
  return sum;
}

}  // namespace mrmha::crawl
