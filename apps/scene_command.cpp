// `mrmha scene`: load and check a humanoid scene (scenes/*.yaml, docs/scenes.md),
// print what it holds (which staircase or ladder leads where, goals, start
// region), optionally voxelise it, and draw it as SVG (top and side views).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"
#include "mrmha/world/svg.h"
#include "mrmha/world/voxel_grid.h"

#include "cli_args.h"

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
  args.option("pose", "FILE", "robot pose to draw over the scene (needs the robot model)");
  args.option("voxels", "RES", "also voxelise the scene at RES metres and report the counts");
  args.option("ppm", "N", "SVG scale in pixels per metre", "50");
  args.flag("no-labels", "SVG without element names");
  args.flag("help", "this help");
  args.parse(argc, argv, 2);
  if (args.has("help")) {
    std::cout << "usage: mrmha scene [--scene F] [--svg OUT] [--voxels RES] [options]\n" << args.help();
    return 0;
  }
  if (args.has("pose")) {
    throw UsageError(
        "option --pose: robot poses are drawn once the robot model is wired in (representations/humanoid); "
        "run without --pose to draw the scene");
  }
  const double ppm = args.number("ppm");
  if (ppm < 1.0 || ppm > 1000.0) throw UsageError("option --ppm: must be in [1, 1000]");
  double resolution = 0.0;
  if (args.has("voxels")) {
    resolution = args.number("voxels");
    if (!(resolution > 0.0)) throw UsageError("option --voxels: the resolution must be > 0");
  }

  const world::Scene scene = world::load_scene(args.str("scene"));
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
    const world::VoxelGrid grid = world::make_voxel_grid(scene, resolution);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("voxels       %.3f m: %d x %d x %d = %zu, %zu occupied, %zu standable, built in %.3f s\n", resolution,
                grid.nx(), grid.ny(), grid.nz(), grid.size(), grid.occupied_count(), grid.standable_count(), seconds);
  }
  if (args.has("svg")) {
    world::SvgOptions o;
    o.pixels_per_metre = ppm;
    o.labels = !args.has("no-labels");
    world::write_svg(args.str("svg"), scene, {}, o);
    std::printf("svg          %s\n", args.str("svg").c_str());
  }
  return 0;
}

}  // namespace mrmha::cli
