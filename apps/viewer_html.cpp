#include "viewer_html.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <Eigen/Geometry>

#include "mrmha/robot/mesh.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/input_text.h"
#include "mrmha/world/output_file.h"
#include "mrmha/world/svg.h"

#include "plan_colours.h"
#include "viewer_js.h"  // kViewerJs: apps/viewer/viewer.js, embedded at build time

#ifndef MRMHA_THREE_JS_DIR
#define MRMHA_THREE_JS_DIR "/usr/share/javascript/three"
#endif

namespace mrmha::cli {
namespace {

using nlohmann::json;

/// x rounded to `unit` (a page of shortest decimal numbers: 0.1234, not 0.12340000000000001).
double rounded(double x, double unit) { return std::round(x / unit) * unit; }
constexpr double kMm = 1e-3;
constexpr double kFine = 1e-4;

json vec(const Eigen::Vector3d& v, double unit) {
  return json::array({rounded(v.x(), unit), rounded(v.y(), unit), rounded(v.z(), unit)});
}
json quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return json::array({rounded(q.x(), kFine), rounded(q.y(), kFine), rounded(q.z(), kFine), rounded(q.w(), kFine)});
}

std::string read_script(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file + " not found: install libjs-three (scripts/setup.sh)");
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = std::move(text).str();
  std::string lower = s;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("</script") != std::string::npos || lower.find("<!--") != std::string::npos)
    throw std::runtime_error(file + ": holds '</script' or '<!--': cannot be inlined into a page");
  return s;
}

/// The JSON value at `key` of `j`, or throws naming `path`.
const json& at(const json& j, const char* key, const std::string& path) {
  if (!j.is_object() || !j.contains(key)) throw std::runtime_error(path + ": expected a field '" + key + "'");
  return j.at(key);
}
double number(const json& j, const std::string& path) {
  if (!j.is_number()) throw std::runtime_error(path + ": expected a number");
  return j.get<double>();
}
std::array<double, 4> numbers4(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() < 3) throw std::runtime_error(path + ": expected 3 or 4 numbers");
  std::array<double, 4> out{0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < j.size() && i < 4; ++i) out[i] = number(j[i], path);
  return out;
}
/// three.js's notice (libjs-three's copyright file: Files: *, Expat), put before the inlined scripts: the
/// license asks for it in every copy, and a page is one.
constexpr const char* kThreeNotice =
    "/* three.js r111 and its OrbitControls, from Debian's libjs-three 111+dfsg1-3.\n"
    "   Copyright (c) 2010-2017 three.js authors. License: MIT (Expat):\n"
    "   Permission is hereby granted, free of charge, to any person obtaining a copy of this software and\n"
    "   associated documentation files (the \"Software\"), to deal in the Software without restriction, including\n"
    "   without limitation the rights to use, copy, modify, merge, publish, distribute, sublicense, and/or sell\n"
    "   copies of the Software, and to permit persons to whom the Software is furnished to do so, subject to the\n"
    "   following conditions:\n"
    "   The above copyright notice and this permission notice shall be included in all copies or substantial\n"
    "   portions of the Software.\n"
    "   THE SOFTWARE IS PROVIDED \"AS IS\", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING BUT NOT\n"
    "   LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO\n"
    "   EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER\n"
    "   IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR\n"
    "   THE USE OR OTHER DEALINGS IN THE SOFTWARE. */\n";

std::string text_of(const json& j, const char* key) {
  return j.is_object() && j.contains(key) && j.at(key).is_string() ? j.at(key).get<std::string>() : std::string();
}

json scene_data(const world::Scene& scene, ViewerSummary& sum) {
  json solids = json::array();
  const std::vector<world::Solid> all = world::scene_solids(scene);
  for (const world::Solid& s : all) {
    const world::SolidColours c = world::solid_colours(s.role);
    solids.push_back({{"shape", s.shape == world::SolidShape::Box ? "box" : "cylinder"},
                      {"role", world::to_string(s.role)},
                      {"name", world::describe(scene, s)},
                      {"size", vec(s.size, kMm)},
                      {"p", vec(s.pose.translation(), kMm)},
                      {"q", quat(s.pose.rotation())},
                      {"fill", c.fill},
                      {"stroke", c.stroke},
                      {"opacity", c.opacity}});
  }
  sum.solids = all.size();
  json goals = json::array();
  for (const world::Goal& g : scene.goals)
    goals.push_back({{"name", g.name}, {"p", vec({g.pose.x, g.pose.y, g.pose.z}, kMm)}, {"yaw", g.pose.yaw}});
  json start = nullptr;
  if (scene.start)
    start = {{"name", scene.start->name},
             {"min", json::array({scene.start->min.x(), scene.start->min.y()})},
             {"max", json::array({scene.start->max.x(), scene.start->max.y()})},
             {"z", scene.start->z}};
  const Eigen::AlignedBox3d b = world::solids_bounds(all);
  json bounds = b.isEmpty() ? json(nullptr) : json::array({vec(b.min(), kMm), vec(b.max(), kMm)});
  return {{"name", scene.name}, {"solids", solids}, {"goals", goals}, {"start", start}, {"bounds", bounds}};
}

json shape_data(const robot::CollisionShape& shape, ViewerSummary& sum) {
  switch (shape.type) {
    case robot::ShapeType::Box:
      return {{"type", "box"},
              {"size", vec(shape.box_size, kMm)},
              {"p", vec(shape.origin.translation(), kMm)},
              {"q", quat(shape.origin.rotation())}};
    case robot::ShapeType::Cylinder:
      return {{"type", "cylinder"},
              {"radius", shape.radius},
              {"length", shape.length},
              {"p", vec(shape.origin.translation(), kMm)},
              {"q", quat(shape.origin.rotation())}};
    case robot::ShapeType::Sphere:
      return {{"type", "sphere"},
              {"radius", shape.radius},
              {"p", vec(shape.origin.translation(), kMm)},
              {"q", quat(shape.origin.rotation())}};
    case robot::ShapeType::Mesh: break;
  }
  if (!shape.mesh || shape.mesh->empty()) return nullptr;
  robot::TriangleMesh d = robot::decimate_mesh(*shape.mesh, kViewerMeshCell);
  if (d.empty()) d = *shape.mesh;  // smaller than a cube: drawn as it is
  sum.source_triangles += shape.mesh->triangles.size();
  sum.triangles += d.triangles.size();
  json v = json::array();
  for (const Eigen::Vector3d& p : d.vertices)  // in the link frame
    for (const double x : vec(shape.origin * p, kMm)) v.push_back(x);
  json idx = json::array();
  for (const std::array<std::uint32_t, 3>& t : d.triangles)
    for (const std::uint32_t i : t) idx.push_back(i);
  return {{"type", "mesh"}, {"vertices", v}, {"triangles", idx}};
}

const char* joint_type(robot::JointType t) {
  switch (t) {
    case robot::JointType::Revolute:
    case robot::JointType::Continuous: return "revolute";
    case robot::JointType::Prismatic: return "prismatic";
    case robot::JointType::Fixed: break;
  }
  return "fixed";
}

/// The kinematic tree (the page does the forward kinematics: a frame is the base and the joint values).
json robot_data(const robot::RobotModel& model, ViewerSummary& sum) {
  json links = json::array();
  for (const robot::Link& link : model.links()) {
    json l = {{"name", link.name}, {"parent", -1}, {"type", "fixed"}, {"dof", -1}};
    if (link.parent_joint != robot::kNone) {
      const robot::Joint& j = model.joint(link.parent_joint);
      l["parent"] = static_cast<long long>(link.parent_link);
      l["type"] = joint_type(j.type);
      l["dof"] = j.dof == robot::kNone ? -1LL : static_cast<long long>(j.dof);
      l["p"] = vec(j.origin.translation(), 1e-6);
      const Eigen::Quaterniond q(j.origin.rotation());
      l["q"] = json::array({q.x(), q.y(), q.z(), q.w()});
      l["axis"] = vec(j.axis, 1e-9);
    }
    json shapes = json::array();
    for (const robot::CollisionShape& s : link.collision) {
      json d = shape_data(s, sum);
      if (!d.is_null()) shapes.push_back(std::move(d));
    }
    l["shapes"] = std::move(shapes);
    links.push_back(std::move(l));
  }
  return {{"name", model.name()}, {"dofs", model.dof_count()}, {"links", links}};
}

/// One frame: [t, x, y, z, qx, qy, qz, qw, joints...].
json frame_of(double t, const robot::Configuration& q) {
  json f = json::array({rounded(t, kFine)});
  for (const double x : vec(q.base.translation(), kFine)) f.push_back(x);
  for (const double x : quat(q.base.rotation())) f.push_back(x);
  for (Eigen::Index i = 0; i < q.joints.size(); ++i) f.push_back(rounded(q.joints[i], kFine));
  return f;
}

/// The forward kinematics of frame 0 of one link, for the page to compare its own with ("fk" check).
json fk_check(const robot::RobotModel& model, const robot::Configuration& q) {
  std::vector<Eigen::Isometry3d> poses;
  model.forward_kinematics(q, poses);
  const std::size_t link = model.links().size() - 1;
  return {{"link", link}, {"p", vec(poses[link].translation(), 1e-6)}};
}

robot::Configuration configuration_of(const json& w, const robot::RobotModel& model, const std::string& path) {
  robot::Configuration q = model.zero_configuration();
  const json& base = at(w, "base", path);
  const std::array<double, 4> p = numbers4(at(base, "xyz", path + ".base"), path + ".base.xyz");
  const json& o = at(base, "quaternion", path + ".base");
  const Eigen::Quaterniond r(
      number(at(o, "w", path), path + ".base.quaternion.w"), number(at(o, "x", path), path + ".base.quaternion.x"),
      number(at(o, "y", path), path + ".base.quaternion.y"), number(at(o, "z", path), path + ".base.quaternion.z"));
  q.base = Eigen::Translation3d(p[0], p[1], p[2]) * r.normalized();
  const json& joints = at(w, "joints", path);
  if (!joints.is_object()) throw std::runtime_error(path + ".joints: expected an object");
  for (auto it = joints.begin(); it != joints.end(); ++it) {
    const std::optional<std::size_t> j = model.find_joint(it.key());
    if (!j || model.joint(*j).dof == robot::kNone)
      throw std::runtime_error(path + ".joints." + it.key() + ": not a joint of the robot " + model.name());
    q.joints[static_cast<Eigen::Index>(model.joint(*j).dof)] = number(it.value(), path + ".joints." + it.key());
  }
  return q;
}

/// The plan's part of the page; `frame0` becomes frame 0's configuration when there are frames.
json plan_data(const json& doc, std::size_t run_index, const robot::RobotModel* model, ViewerSummary& sum,
               std::optional<robot::Configuration>& frame0) {
  const json& runs = at(doc, "runs", "the document");
  if (!runs.is_array() || run_index >= runs.size())
    throw std::runtime_error("runs: there is no run " + std::to_string(run_index));
  const std::string rp = "runs[" + std::to_string(run_index) + "]";
  const json& run = runs[run_index];
  const json& states = at(run, "states", rp);
  const json& segments = at(run, "segments", rp);
  json out = {{"status", text_of(run, "status")}, {"route", text_of(run, "route")}};
  // Segments: first..last; a state's executable flag is its segment's (the SVG's rule: first < i <= last).
  std::vector<std::array<double, 2>> ranges;
  std::vector<bool> exec;
  json segs = json::array();
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const std::string sp = rp + ".segments[" + std::to_string(k) + "]";
    const json& s = segments[k];
    ranges.push_back({number(at(s, "first", sp), sp + ".first"), number(at(s, "last", sp), sp + ".last")});
    exec.push_back(at(s, "executable", sp).is_boolean() && at(s, "executable", sp).get<bool>());
    segs.push_back({{"rep", text_of(s, "rep")}, {"element", text_of(s, "element")}, {"executable", exec.back()}});
  }
  const auto executable_at = [&](std::size_t i) {
    for (std::size_t k = 0; k < ranges.size(); ++k)
      if (ranges[k][0] < static_cast<double>(i) && static_cast<double>(i) <= ranges[k][1]) return bool(exec[k]);
    return true;
  };
  json footsteps = json::array();
  json ladder = json::array();
  json crawl = json::array();
  json path = json::array();
  std::set<std::array<double, 5>> seen_feet;
  std::set<std::array<double, 4>> seen_contacts;
  const json* body = doc.contains("crawl_body") && doc.at("crawl_body").is_object() ? &doc.at("crawl_body") : nullptr;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::string sp = rp + ".states[" + std::to_string(i) + "]";
    const json& s = states[i];
    const std::string rep = text_of(s, "rep");
    const std::array<double, 4> point = numbers4(at(s, "point", sp), sp + ".point");
    path.push_back(json::array({point[0], point[1], point[2]}));
    if (rep == "bipedal") {
      const bool ex = executable_at(i);
      for (const char* foot : {"left", "right"}) {
        const std::array<double, 4> f = numbers4(at(s, foot, sp), sp + "." + foot);
        if (!seen_feet.insert({foot[0] == 'l' ? 0.0 : 1.0, f[0], f[1], f[2], f[3]}).second) continue;
        const char* colour = !ex ? kTracking : (foot[0] == 'l' ? kLeft : kRight);
        footsteps.push_back({{"foot", foot},
                             {"state", i},
                             {"p", json::array({f[0], f[1], f[2]})},
                             {"yaw", f[3]},
                             {"executable", ex},
                             {"colour", colour}});
      }
    } else if (rep == "ladder" && s.contains("contact_points")) {
      for (const json& c : s.at("contact_points")) {
        const std::array<double, 4> p = numbers4(at(c, "point", sp), sp + ".contact_points[].point");
        const bool arm = c.contains("arm") && c.at("arm").is_boolean() && c.at("arm").get<bool>();
        if (!seen_contacts.insert({p[0], p[1], p[2], arm ? 1.0 : 0.0}).second) continue;
        ladder.push_back(
            {{"p", json::array({p[0], p[1], p[2]})}, {"arm", arm}, {"limb", text_of(c, "limb")}, {"state", i}});
      }
    } else if (rep == "crawl" && body != nullptr) {
      const std::array<double, 4> c = numbers4(at(s, "com", sp), sp + ".com");
      crawl.push_back({{"p", json::array({c[0], c[1], c[2]})}, {"yaw", c[3]}, {"state", i}});
    }
  }
  json transitions = json::array();
  if (run.contains("transitions")) {
    for (const json& t : run.at("transitions")) {
      const json& from = at(t, "from", rp + ".transitions[]");
      if (!from.is_number_unsigned() || states.empty() || from.get<std::size_t>() >= states.size() - 1)
        throw std::runtime_error(rp + ".transitions[].from: expected the index of a state before the last");
      const std::size_t to = from.get<std::size_t>() + 1;
      const std::array<double, 4> p = numbers4(at(states[to], "point", rp), rp + ".states[].point");
      transitions.push_back(
          {{"label", text_of(t, "kind") + " " + text_of(t, "portal")}, {"p", json::array({p[0], p[1], p[2]})}});
    }
  }
  sum.footsteps = footsteps.size();
  sum.ladder_contacts = ladder.size();
  sum.crawl_poses = crawl.size();
  sum.transitions = transitions.size();
  out["segments"] = std::move(segs);
  out["footsteps"] = std::move(footsteps);
  out["ladder"] = std::move(ladder);
  out["crawl"] = std::move(crawl);
  out["crawl_body"] = body != nullptr ? *body : json(nullptr);
  out["path"] = std::move(path);
  out["transitions"] = std::move(transitions);
  out["sole"] = doc.contains("sole") ? doc.at("sole") : json(nullptr);

  // The frames: every waypoint of every tracked chain, ladder and crawl motion (runs[].tracking.ladders,
  // runs[].tracking.crawls), in the order of their first segments.
  json frames = json::array();
  json frame_segment = json::array();
  const json* tracking = run.contains("tracking") && run.at("tracking").is_object() ? &run.at("tracking") : nullptr;
  if (tracking != nullptr && model != nullptr) {
    const json& chains = at(*tracking, "chains", rp + ".tracking");
    const json empty = json::array();
    const json& tsegs = tracking->contains("segments") ? tracking->at("segments") : empty;
    const json& ladders = tracking->contains("ladders") ? tracking->at("ladders") : empty;
    const json& crawls = tracking->contains("crawls") ? tracking->at("crawls") : empty;
    struct Motion {
      long long segment = 0;       // its first segment
      const json* item = nullptr;  // the chain, ladder or crawl object
      std::size_t index = 0;
      const char* array = "chains";  // "chains", "ladders", "crawls"
    };
    std::vector<Motion> motions;
    for (std::size_t c = 0; c < chains.size(); ++c) {
      const json& chain_segs = chains[c].contains("segments") ? chains[c].at("segments") : empty;
      motions.push_back({chain_segs.empty() ? 0 : chain_segs.at(0).get<long long>(), &chains[c], c, "chains"});
    }
    for (std::size_t l = 0; l < ladders.size(); ++l)
      motions.push_back({ladders[l].at("segment").get<long long>(), &ladders[l], l, "ladders"});
    for (std::size_t l = 0; l < crawls.size(); ++l)
      motions.push_back({crawls[l].at("segment").get<long long>(), &crawls[l], l, "crawls"});
    std::stable_sort(motions.begin(), motions.end(),
                     [](const Motion& a, const Motion& b) { return a.segment < b.segment; });
    double offset = 0.0;
    for (const Motion& m : motions) {
      const bool chain = std::string(m.array) == "chains";
      const std::string cp = rp + ".tracking." + m.array + "[" + std::to_string(m.index) + "]";
      const json& traj = at(*m.item, "trajectory", cp);
      if (!traj.is_object()) continue;  // not tracked
      const json& way = at(traj, "waypoints", cp + ".trajectory");
      // Which segment each waypoint belongs to: a ladder's or crawl's, or the tracking segments of this chain,
      // first_waypoint on.
      std::vector<long long> seg_of(way.size(), m.segment);
      if (chain) {
        for (const json& ts : tsegs) {
          if (!ts.contains("chain") || !ts.contains("first_waypoint") || !ts.contains("waypoints")) continue;
          if (ts.at("chain").get<std::size_t>() != m.index) continue;
          const std::size_t first = ts.at("first_waypoint").get<std::size_t>();
          const std::size_t n = ts.at("waypoints").get<std::size_t>();
          for (std::size_t k = first; k < first + n && k < way.size(); ++k)
            seg_of[k] = ts.at("segment").get<long long>();
        }
      }
      double last = 0.0;
      for (std::size_t k = 0; k < way.size(); ++k) {
        const std::string wp = cp + ".trajectory.waypoints[" + std::to_string(k) + "]";
        const double t = number(at(way[k], "t", wp), wp + ".t");
        const robot::Configuration q = configuration_of(way[k], *model, wp);
        if (!frame0) frame0 = q;
        frames.push_back(frame_of(offset + t, q));
        frame_segment.push_back(seg_of[k]);
        last = t;
      }
      offset += last;
    }
  }
  sum.frames = frames.size();
  out["frames"] = std::move(frames);
  out["frame_segment"] = std::move(frame_segment);
  return out;
}

std::string default_title(const ViewerInput& in) {
  std::string t = "mrmha: " + (in.scene->name.empty() ? in.scene->file : in.scene->name);
  if (in.plan != nullptr) {
    t += ", goal " + text_of(*in.plan, "goal");
    const json& runs = in.plan->contains("runs") ? in.plan->at("runs") : json();
    if (runs.is_array() && in.run < runs.size()) {
      t += ", " + text_of(runs[in.run], "status");
      const std::string route = text_of(runs[in.run], "route");
      if (!route.empty()) t += ", route " + route;
    }
  }
  return t;
}

}  // namespace

std::string three_js_dir() {
  const char* env = std::getenv("MRMHA_THREE_JS_DIR");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string(MRMHA_THREE_JS_DIR);
}

ViewerScripts load_viewer_scripts() {
  const std::string dir = three_js_dir();
  return {read_script(dir + "/three.min.js"), read_script(dir + "/examples/js/controls/OrbitControls.js")};
}

std::string script_json(const json& j) {
  const std::string text = j.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '<': out += "\\u003c"; break;
      case '>': out += "\\u003e"; break;
      case '&': out += "\\u0026"; break;
      default: out += c;
    }
  }
  return out;
}

std::string ViewerSummary::text() const {
  std::ostringstream s;
  s << bytes << " bytes; " << solids << " solids, " << footsteps << " footsteps, " << ladder_contacts
    << " ladder contacts, " << crawl_poses << " crawl poses, " << transitions << " transitions, " << expanded
    << " expanded states, " << frames << " frames";
  if (source_triangles > 0) s << ", robot " << triangles << " of " << source_triangles << " triangles";
  return s.str();
}

std::string viewer_html(const ViewerInput& in, const ViewerScripts& scripts, ViewerSummary* summary) {
  if (in.scene == nullptr) throw std::invalid_argument("viewer_html: no scene");
  ViewerSummary sum;
  json data;
  data["title"] = in.title.empty() ? default_title(in) : in.title;
  data["scene"] = scene_data(*in.scene, sum);
  data["robot"] = in.robot != nullptr ? robot_data(*in.robot, sum) : json(nullptr);
  json points = json::array();
  for (const Eigen::Vector3d& p : in.expanded)
    for (const double x : vec(p, kMm)) points.push_back(x);
  sum.expanded = in.expanded.size();
  data["expanded"] = std::move(points);
  data["expanded_total"] = in.expanded_total;
  if (in.plan != nullptr) {
    std::optional<robot::Configuration> first;
    json p = [&] {
      try {
        return plan_data(*in.plan, in.run, in.robot, sum, first);
      } catch (const json::exception& e) {  // a value of the wrong type where no check above looked
        throw std::runtime_error(in.plan_name + ": " + e.what());
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(in.plan_name + ": " + e.what());
      }
    }();
    if (first && in.robot != nullptr) data["fk"] = fk_check(*in.robot, *first);
    data["plan"] = std::move(p);
  } else {
    json plan = {{"frames", json::array()}, {"frame_segment", json::array()}};
    if (in.pose && in.robot != nullptr) {
      plan["frames"].push_back(frame_of(0.0, *in.pose));
      plan["frame_segment"].push_back(-1);
      data["fk"] = fk_check(*in.robot, *in.pose);
      sum.frames = 1;
    }
    data["plan"] = std::move(plan);
  }
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  html += world::markup_text(data["title"].get<std::string>());
  html += "</title>\n<meta name=\"generator\" content=\"mrmha (docs/viewer.md)\">\n";
  html +=
      "<script>window.mrmhaErrors=[];window.addEventListener('error',function(e){window.mrmhaErrors.push("
      "String(e.message));var s=document.getElementById('viewer-errors');if(s)s.textContent=window."
      "mrmhaErrors.join('\\n');});</script>\n";
  html += "</head>\n<body>\n<script type=\"application/json\" id=\"mrmha-data\">";
  html += script_json(data);
  html += "</script>\n<script>\n";
  html += kThreeNotice;
  html += scripts.three;
  html += "\n</script>\n<script>";
  html += scripts.orbit;
  html += "\n</script>\n<script>";
  html += std::string_view(kViewerJs, sizeof kViewerJs);
  html += "\n</script>\n</body>\n</html>\n";
  sum.bytes = html.size();
  if (summary != nullptr) *summary = sum;
  return html;
}

ViewerSummary write_viewer_html(const std::string& path, const ViewerInput& in, const ViewerScripts& scripts) {
  ViewerSummary sum;
  const std::string html = viewer_html(in, scripts, &sum);
  world::write_output_file(path, html);
  return sum;
}

}  // namespace mrmha::cli
