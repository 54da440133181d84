// The wall's own friction coefficient (drum.wall_friction_mu; DrumWall::friction_mu): the drum
// wall's column of the pair table takes it, the discs keep contact.friction_mu, a frictionless
// disc pair still feels a frictional wall, and the scene key reads, writes only when given, and
// names itself when bad; the gate's wall collisions take it. In a drum: a frictionless wall cannot turn the bed (the
// normal forces of a circular wall point through its centre), a frictional one drags it along.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>
#include <string>

#include "src/drum/checkpoint.hpp"
#include "src/drum/drum_run.hpp"
#include "src/drum/scene_io.hpp"
#include "src/force_kernel.hpp"
#include "src/pair_table.hpp"
#include "verification/gate.hpp"
#include "tests/test_helpers.hpp"

namespace drumdem {
namespace {

namespace fs = std::filesystem;

KernelSetup setup(double contact_mu, std::optional<double> wall_mu) {
  KernelSetup k;
  k.materials = {{"m", 1e7, 0.3, 2e-6}};
  k.species = {{"small", 1.0e-3, 1000, 0}, {"big", 1.5e-3, 1000, 0}};
  k.contact.friction_mu = contact_mu;
  k.flat_walls = {FlatWall{0, -0.04, 0, 1, 0}};
  DrumWall drum;
  drum.radius_m = 0.05;
  drum.friction_mu = wall_mu;
  k.drums = {drum};
  return k;
}

TEST(WallFriction, TheDrumColumnHasTheWallsMuTheDiscsAndFlatWallsTheContacts) {
  const KernelSetup k = setup(0.5, 0.2);
  const PairTable t(k.materials, k.species, 1e-3, k.contact, k.flat_walls, k.drums);
  for (std::size_t a = 0; a < 2; ++a) {
    EXPECT_EQ(t.disc(a, 0).mu, 0.5);
    EXPECT_EQ(t.disc(a, 1).mu, 0.5);
    EXPECT_EQ(t.wall(a, 0).mu, 0.5);  // the flat wall
    EXPECT_EQ(t.wall(a, 1).mu, 0.2);  // the drum
  }
  const KernelSetup same = setup(0.5, std::nullopt);
  const PairTable u(same.materials, same.species, 1e-3, same.contact, same.flat_walls, same.drums);
  EXPECT_EQ(u.wall(1, 1).mu, 0.5);  // none given: the contacts' mu
  // Only mu differs: the rest of the wall's law is the same with and without its own mu.
  EXPECT_EQ(t.wall(1, 1).k_n, u.wall(1, 1).k_n);
  EXPECT_EQ(t.wall(1, 1).kt_factor, u.wall(1, 1).kt_factor);
}

TEST(WallFriction, AFrictionalWallKeepsTheKernelsFrictionOnAndABadMuIsNamed) {
  const std::vector<std::uint32_t> species{0};
  EXPECT_TRUE(ForceKernel(setup(0.0, 0.3), species).capabilities().friction);
  EXPECT_FALSE(ForceKernel(setup(0.0, 0.0), species).capabilities().friction);
  EXPECT_FALSE(ForceKernel(setup(0.0, std::nullopt), species).capabilities().friction);
  const std::string msg = drumdem::testing::input_error([&] { ForceKernel(setup(0.5, -0.1), species); });
  EXPECT_NE(msg.find("drums[0].friction_mu"), std::string::npos) << msg;
}

TEST(WallFriction, TheSceneKeyIsReadWrittenOnlyWhenGivenAndNamedWhenBad) {
  const drum::Scene plain = drum::load_scene("", {});
  EXPECT_EQ(drum::to_toml(plain).find("wall_friction_mu"), std::string::npos);  // older scenes read the same
  const drum::Scene given = drum::load_scene("", {"drum.wall_friction_mu=0.3"});
  ASSERT_TRUE(given.drum.wall_friction_mu.has_value());
  EXPECT_EQ(*given.drum.wall_friction_mu, 0.3);
  const std::string text = drum::to_toml(given);
  EXPECT_NE(text.find("wall_friction_mu = 0.3"), std::string::npos) << text;
  EXPECT_EQ(drum::to_toml(drum::parse_scene(text, "round trip")), text);
  EXPECT_EQ(drum::first_scene_difference(drum::to_toml(plain), text).key, "drum.wall_friction_mu");
  for (const char* bad : {"drum.wall_friction_mu=-0.1", "drum.wall_friction_mu=inf"}) {
    const std::string msg = drumdem::testing::input_error([&] { drum::load_scene("", {bad}); });
    EXPECT_NE(msg.find("drum.wall_friction_mu"), std::string::npos) << msg;
    EXPECT_NE(msg.find("contact.friction_mu"), std::string::npos) << msg;  // what leaving it out means
  }
}

// The quick gate checks the scene's own collisions: on the wall at the wall's mu, between discs at
// the contacts'.
TEST(WallFriction, TheGatesWallCollisionsUseTheWallsMu) {
  const drum::Scene scene = drum::load_scene("", {"drum.wall_friction_mu=0.2"});
  std::size_t walls = 0, discs = 0;
  for (const verification::SceneCollision& c : verification::scene_collisions(scene)) {
    const bool wall = c.pair.find("wall") != std::string::npos;
    EXPECT_EQ(c.collision.mu, wall ? 0.2 : 0.5) << c.label;
    (wall ? walls : discs) += 1;
  }
  EXPECT_GT(walls, 0u);
  EXPECT_GT(discs, 0u);
}

// The summary of a short run of the small scene in a 30 mm drum at 300 rpm (the fill settled for
// 0.15 s: a disc falls across the drum in ~0.08 s), averaged over its last rotation, with the given
// discs' and wall's mu.
nlohmann::json drum_summary(const std::string& dir, const std::string& disc_mu, const std::string& wall_mu) {
  const drum::Scene scene =
      drum::load_scene(std::string(DRUMDEM_SCENES) + "/small_test.toml",
                       {"drum.diameter_m=0.03", "contact.friction_mu=" + disc_mu, "drum.wall_friction_mu=" + wall_mu,
                        "output.rotations=2", "fill.settle_max_s=0.15", "drum.spin_up_s=0.05",
                        "output.sample_every_rotations=0.1", "output.summary_last_rotations=1"});
  drum::RunOptions opt;
  opt.out_dir = ::testing::TempDir() + dir;
  opt.progress = false;
  fs::remove_all(opt.out_dir);
  drum::run_drum(scene, opt);
  std::ifstream in(opt.out_dir + "/summary.json");
  return nlohmann::json::parse(in);
}

// The mean over both species of a per-species summary entry ("orbital_rad_s", "omega_rad_s").
double both(const nlohmann::json& s, const char* key) {
  return 0.5 * (s[key]["big"]["mean"].get<double>() + s[key]["small"]["mean"].get<double>());
}

// Frictional discs in a frictionless wall cannot be turned (the wall's normal forces point through
// its centre); with a frictional wall the bed is dragged along. Frictionless discs on a frictional
// wall (the kernel's friction pass kept on by the wall alone) are set spinning by it, where with
// no friction anywhere no disc ever spins; a disc free to spin rolls on the wall rather than
// being carried, so the frictionless bed is hardly dragged.
TEST(WallFriction, AFrictionlessWallCannotTurnTheBedAFrictionalOneDragsIt) {
  const double wall = 300 * 2 * std::numbers::pi / 60;  // clockwise: rates < 0
  const nlohmann::json frictionless_wall = drum_summary("wall_mu_0", "0.5", "0.0");
  const nlohmann::json frictional = drum_summary("both_mu_05", "0.5", "0.5");
  const nlohmann::json frictionless_discs = drum_summary("disc_mu_0", "0.0", "0.5");
  const nlohmann::json none = drum_summary("no_mu", "0.0", "0.0");
  std::printf(
      "over the wall's rate (clockwise positive): orbital: wall mu 0 %.3f, both 0.5 %.3f, disc mu 0 %.3f; "
      "spin: disc mu 0 %.3f, none %.3g\n",
      -both(frictionless_wall, "orbital_rad_s") / wall, -both(frictional, "orbital_rad_s") / wall,
      -both(frictionless_discs, "orbital_rad_s") / wall, -both(frictionless_discs, "omega_rad_s") / wall,
      -both(none, "omega_rad_s") / wall);
  EXPECT_LT(std::abs(both(frictionless_wall, "orbital_rad_s")), 0.1 * wall);
  EXPECT_LT(both(frictional, "orbital_rad_s"), -0.5 * wall);
  EXPECT_LT(both(frictionless_discs, "omega_rad_s"), -0.5 * wall);
  for (const char* species : {"big", "small"}) EXPECT_EQ(none["omega_rad_s"][species]["mean"].get<double>(), 0.0);
}

}  // namespace
}  // namespace drumdem
