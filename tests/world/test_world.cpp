// World (world.h): the one set of a scene's collision world, support surfaces
// and rung solids that the representations borrow. It holds what the pieces
// built on their own would hold, validates the scene, and is not copyable.
// The message texts (text.h): one spelling of each number format.
#include <cmath>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "mrmha/world/collision_world.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/support.h"
#include "mrmha/world/text.h"
#include "mrmha/world/world.h"

#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

static_assert(!std::is_copy_constructible_v<World> && !std::is_move_constructible_v<World>);

TEST(World, HoldsWhatThePiecesBuildOnTheirOwn) {
  const Scene scene = load_scene(test::kScenes / "industrial.yaml");
  const World world(scene);
  EXPECT_EQ(world.scene().name, scene.name);
  EXPECT_EQ(&world.scene(), &world.collision().scene());  // one copy of the scene
  EXPECT_EQ(world.collision().solids().size(), scene_solids(scene).size());
  const SupportSurfaces alone(scene);
  ASSERT_EQ(world.surfaces().surfaces().size(), alone.surfaces().size());
  for (std::size_t i = 0; i < alone.surfaces().size(); ++i) {
    EXPECT_EQ(world.surfaces().surfaces()[i].name, alone.surfaces()[i].name);
    EXPECT_EQ(world.surfaces().surfaces()[i].height, alone.surfaces()[i].height);
  }
}

TEST(World, KnowsTheSolidOfEveryRung) {
  const World world(load_scene(test::kScenes / "industrial.yaml"));
  const Scene& scene = world.scene();
  ASSERT_FALSE(scene.ladders.empty());
  for (std::size_t l = 0; l < scene.ladders.size(); ++l) {
    const std::vector<std::size_t>& rungs = world.rung_solids(l);
    ASSERT_EQ(rungs.size(), static_cast<std::size_t>(scene.ladders[l].rungs));
    for (std::size_t k = 0; k < rungs.size(); ++k) {
      const Solid& s = world.collision().solids().at(rungs[k]);
      EXPECT_EQ(s.role, SolidRole::Rung);
      EXPECT_EQ(s.element, (ElementRef{ElementKind::Ladder, l}));
      EXPECT_EQ(s.part, k);
    }
  }
  EXPECT_THROW((void)world.rung_solids(scene.ladders.size()), std::out_of_range);
}

TEST(World, ValidatesTheScene) {
  Scene bad;
  Box b;
  b.name = "flat";
  b.size = {1.0, 1.0, 0.0};
  bad.boxes.push_back(b);
  EXPECT_EQ(test::validation_error(bad).find("<no error>"), std::string::npos);
  EXPECT_THROW(World{bad}, std::invalid_argument);
  EXPECT_NO_THROW(World{Scene{}});  // an empty world
}

TEST(Text, OneSpellingOfEachFormat) {
  EXPECT_EQ(shortest_text(0.1), "0.1");
  EXPECT_EQ(shortest_text(2.0), "2");
  EXPECT_EQ(shortest_text(1e-9), "1e-09");
  EXPECT_EQ(shortest_text(std::nan("")), "nan");
  EXPECT_EQ(shortest_text(-HUGE_VAL), "-inf");
  EXPECT_EQ(fixed_text(0.41249), "0.412");
  EXPECT_EQ(fixed_text(-0.0001), "-0.000");
  EXPECT_EQ(fixed_text(2.5, 1), "2.5");
  EXPECT_EQ(trimmed_text(0.081), "0.081");
  EXPECT_EQ(trimmed_text(0.14), "0.14");
  EXPECT_EQ(trimmed_text(2.0), "2");
  EXPECT_EQ(trimmed_text(-1e-9), "0");
  EXPECT_EQ(trimmed_text(1234.5678, 2), "1234.57");
  SurfacePose p;
  p.x = 1.5;
  p.y = -2.0;
  p.z = 0.16;
  p.yaw = wrap_angle(3.0 * 3.14159265358979323846);
  EXPECT_EQ(pose_text(p), "(1.5, -2, 0.16, yaw 3.141593)");
}

}  // namespace
}  // namespace mrmha::world
