// `mrmha scene`: load and check a humanoid scene (scenes/*.yaml, docs/scenes.md),
// print what it holds (which staircase or ladder leads where, goals, start
// region), optionally voxelise it, and draw it as SVG (top and side views) or as a 3D page (--html).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "mrmha/cli/args.h"
#include "mrmha/cli/data_files.h"
#include "mrmha/cli/outputs.h"
#include "mrmha/engine/input_error.h"
#include "mrmha/robot/pose_file.h"
#include "mrmha/robot/robot.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/distance_field.h"
#include "mrmha/world/distance_field_cache.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"
#include "mrmha/world/svg.h"
#include "mrmha/world/voxel_grid.h"

#include "viewer_html.h"

namespace mrmha::cli {

namespace {

std::string surface_name(const world::SupportSurfaces& s, const std::optional<world::SupportHit>& hit) {
  return hit ? s.surfaces()[hit->surface].name : std::string("nothing (ends in the air)");
}

std::string count_text(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

int scene_command(int argc, char** argv) {
  Args args;
  args.option("scene", "FILE", "humanoid scene (scenes/*.yaml, format in docs/scenes.md)", "scenes/industrial.yaml");
  args.option("svg", "FILE", "write the top and side views as SVG to FILE");
  args.option("html", "FILE", "write the scene (and the robot at --pose) as a 3D page to FILE (docs/viewer.md)");
  args.option("pose", "FILE", "robot pose to draw over the scene: 'base X Y Z YAW' and 'joint NAME VALUE' lines");
  args.option("robot", "FILE", "robot description (YAML naming its URDF)", "robots/atlas_v3.yaml");
  args.option("voxels", "RES", "also voxelise the scene at RES metres and report the counts");
  args.option("ppm", "N", "SVG scale in pixels per metre", "50");
  args.option("cache-dir", "DIR", "keep the scene's distance field in DIR (docs/robot.md, \"Sphere mode\")");
  args.flag("cache", "keep the distance field in $XDG_CACHE_HOME/mrmha (else ~/.cache/mrmha)");
  args.flag("no-labels", "SVG without element names");
  args.flag("help", "this help");
  if (args.parse_help(argc, argv, 2, "usage: mrmha scene [--scene F] [--svg OUT] [--voxels RES] [options]")) return 0;
  const double ppm = args.number("ppm");
  if (ppm < 1.0 || ppm > 1000.0) throw UsageError("option --ppm: must be in [1, 1000]");
  double resolution = 0.0;
  if (args.has("voxels")) {
    resolution = args.number("voxels");
    if (!(resolution > 0.0)) throw UsageError("option --voxels: the resolution must be > 0");
  }

  check_outputs(args);
  ViewerScripts scripts;
  if (args.has("html")) scripts = load_viewer_scripts();  // a missing libjs-three before any work
  const world::Scene scene = world::load_scene(data_option(args, "scene"));
  const world::CollisionWorld collision(scene);
  const world::SupportSurfaces surfaces(scene);
  const Eigen::AlignedBox3d b = collision.bounds();

  std::printf("scene        %s (%s)\n", scene.name.empty() ? "(unnamed)" : scene.name.c_str(), scene.file.c_str());
  std::printf("elements     %s%s, %s, %s, %s, %s, %s, %s\n", scene.ground ? "ground, " : "",
              count_text(scene.boxes.size(), "box", "boxes").c_str(),
              count_text(scene.obstacles.size(), "obstacle", "obstacles").c_str(),
              count_text(scene.platforms.size(), "platform", "platforms").c_str(),
              count_text(scene.staircases.size(), "staircase", "staircases").c_str(),
              count_text(scene.ladders.size(), "ladder", "ladders").c_str(),
              count_text(scene.handrails.size(), "handrail", "handrails").c_str(),
              count_text(scene.low_passages.size(), "low passage", "low passages").c_str());
  std::printf("solids       %zu collision objects, %zu support surfaces\n", collision.object_count(),
              surfaces.surfaces().size());
  std::printf("bounds       x [%.3f, %.3f]  y [%.3f, %.3f]  z [%.3f, %.3f] m\n", b.min().x(), b.max().x(), b.min().y(),
              b.max().y(), b.min().z(), b.max().z());
  for (const world::Staircase& s : scene.staircases) {
    std::printf("staircase    '%s': %d treads, rise %.3f, run %.3f, climb %.3f m; from %s to %s\n", s.name.c_str(),
                s.steps, s.rise, s.run, s.climb(), surface_name(surfaces, surfaces.staircase_bottom(s)).c_str(),
                surface_name(surfaces, surfaces.staircase_top(s)).c_str());
  }
  for (const world::Ladder& l : scene.ladders) {
    std::printf("ladder       '%s': %d rungs %.3f apart, top rung at %.3f m, incline %.3f rad; from %s to %s\n",
                l.name.c_str(), l.rungs, l.spacing, l.pose.z + l.top_rung_height(), l.incline,
                surface_name(surfaces, surfaces.ladder_bottom(l)).c_str(),
                surface_name(surfaces, surfaces.ladder_top(l)).c_str());
  }
  for (const world::LowPassage& p : scene.low_passages) {
    std::printf("low passage  '%s': clearance %.3f m, %.3f m long, %.3f m wide\n", p.name.c_str(), p.clearance,
                p.length, p.width);
  }
  for (const world::Goal& g : scene.goals) {
    const auto hit = surfaces.support_at({g.pose.x, g.pose.y}, g.pose.z - 1e-3, g.pose.z + 1e-3);
    std::printf("goal         '%s' at (%.3f, %.3f, %.3f), yaw %.3f, on %s\n", g.name.c_str(), g.pose.x, g.pose.y,
                g.pose.z, g.pose.yaw, surface_name(surfaces, hit).c_str());
  }
  if (scene.start) {
    std::printf("start        '%s': x [%.3f, %.3f]  y [%.3f, %.3f] at z %.3f\n", scene.start->name.c_str(),
                scene.start->min.x(), scene.start->max.x(), scene.start->min.y(), scene.start->max.y(), scene.start->z);
  }
  if (resolution > 0.0) {
    const auto t0 = std::chrono::steady_clock::now();
    const world::VoxelGrid grid = [&] {
      try {
        return world::make_voxel_grid(scene, resolution);
      } catch (const std::invalid_argument& e) {  // too many voxels for this scene: the option's value
        throw UsageError(std::string("option --voxels: ") + e.what());
      }
    }();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("voxels       %.3f m: %d x %d x %d = %zu, %zu occupied, %zu standable, built in %.3f s\n", resolution,
                grid.nx(), grid.ny(), grid.nz(), grid.size(), grid.occupied_count(), grid.standable_count(), seconds);
  }
  // The distance field of the sphere mode (world/distance_field.h), built or from the cache.
  {
    std::filesystem::path dir;
    if (args.has("cache-dir")) {
      dir = args.str("cache-dir");
    } else if (args.has("cache")) {
      dir = world::default_cache_dir();
      if (dir.empty()) throw UsageError("option --cache: neither XDG_CACHE_HOME nor HOME is set; use --cache-dir");
    }
    world::CachedField cached;
    bool built = true;
    try {
      if (dir.empty()) {
        const auto t0 = std::chrono::steady_clock::now();
        cached.field = world::DistanceField(collision);
        cached.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      } else {
        cached = world::load_or_build_field(collision, dir);
      }
    } catch (const std::invalid_argument& e) {  // a scene too large for the field's cell limit
      std::printf("field        not built: %s\n", e.what());
      built = false;
    }
    const world::DistanceField& f = cached.field;
    if (built) {
      std::printf(
          "field        %.3f m cells: %d x %d x %d = %zu, %zu near geometry, %zu list entries, %.2f MB, %s %.3f s\n",
          f.options().cell, f.dims().x(), f.dims().y(), f.dims().z(), f.cell_count(), f.near_cell_count(),
          f.list_entries(), static_cast<double>(f.memory_bytes()) / 1e6, cached.from_cache ? "loaded in" : "built in",
          cached.seconds);
    }
    if (built && !dir.empty()) {
      std::printf("field cache  %s (%s)%s%s\n", cached.file.string().c_str(),
                  cached.from_cache ? "used" : (cached.written ? "written" : "not written"),
                  cached.note.empty() ? "" : ": ", cached.note.c_str());
    }
  }
  // The robot at --pose: its fast-mode capsules in the world, collision and stability.
  world::SvgOverlay overlay;
  std::optional<robot::Robot> robot_at_pose;
  std::optional<robot::Configuration> pose;
  if (args.has("pose")) {
    const std::string robot_file = data_option(args, "robot");
    const robot::Robot& robot = robot_at_pose.emplace(robot::load_robot(robot_file));
    const robot::Configuration q = robot::load_pose_file(args.str("pose"), robot);
    pose = q;
    auto ctx = robot.make_context(&collision);
    const std::vector<Eigen::Isometry3d>& poses = robot.forward_kinematics(q, *ctx);
    for (const robot::LinkCapsule& c : robot.collision_model().capsules()) {
      world::OverlayCapsule oc;
      oc.a = poses[c.link] * c.capsule.a;
      oc.b = poses[c.link] * c.capsule.b;
      oc.radius = c.capsule.radius;
      overlay.capsules.push_back(oc);
    }
    robot::CollisionQuery check;
    const auto& d = robot.description();
    check.world_exempt_links = {d.end_effector(robot::Limb::LeftLeg).link, d.end_effector(robot::Limb::RightLeg).link};
    const bool fast_hit = robot.in_collision(q, *ctx, check);
    check.mode = robot::CollisionMode::Exact;
    const bool exact_hit = robot.in_collision(q, *ctx, check);
    const std::vector<std::size_t> feet = {d.limb(robot::Limb::LeftLeg).end_effector,
                                           d.limb(robot::Limb::RightLeg).end_effector};
    const robot::StabilityReport st = robot::static_stability(robot, q, feet, 0.02, *ctx);
    std::printf("robot        %s, %zu DOF, base (%.3f, %.3f, %.3f)\n", robot_file.c_str(), robot.dof_count() + 6,
                q.base.translation().x(), q.base.translation().y(), q.base.translation().z());
    std::printf("collision    fast: %s, exact: %s (feet may touch the world)\n", fast_hit ? "yes" : "no",
                exact_hit ? "yes" : "no");
    std::printf("stability    %s on both feet (2 cm margin)\n", st.stable ? "stable" : "not stable");
  }

  if (args.has("svg")) {
    world::SvgOptions o;
    o.pixels_per_metre = ppm;
    o.labels = !args.has("no-labels");
    world::write_svg(args.str("svg"), scene, overlay, o);
    std::printf("svg          %s\n", args.str("svg").c_str());
  }
  if (args.has("html")) {
    ViewerInput v;
    v.scene = &scene;
    if (robot_at_pose) v.robot = &robot_at_pose->model();
    v.pose = pose;
    const ViewerSummary done = write_viewer_html(args.str("html"), v, scripts);
    std::printf("html         %s (%s)\n", args.str("html").c_str(), done.text().c_str());
  }
  return 0;
}

}  // namespace mrmha::cli
