// The gate (verification/gate.hpp, `drumdem verify`) and `drumdem run` in front of it: a step the
// scene's collisions miss is refused (exit 2, the failing numbers, nothing written); a passing step
// runs and summary.json says "verified": true; --no-verify says so on stderr and in summary.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "src/drum/scene_io.hpp"
#include "tests/process_helpers.hpp"
#include "verification/gate.hpp"

namespace drumdem {
namespace {

using namespace drumdem::testing;
namespace fs = std::filesystem;

const std::string small_scene = std::string(DRUMDEM_SCENES) + "/small_test.toml";

// The small test scene made short: no settling, 0.02 rotations.
std::vector<std::string> short_run(const std::string& out, const std::string& fraction) {
  return {"run",
          small_scene,
          "--quiet",
          "--threads",
          "1",
          "--set",
          "fill.settle_max_s=0",
          "--set",
          "output.rotations=0.02",
          "--set",
          "output.sample_every_rotations=0.01",
          "--set",
          "output.summary_last_rotations=0.02",
          "--set",
          "time_step.fraction_of_tc=" + fraction,
          "--out",
          out};
}

TEST(Gate, CollisionsOfTheSmallSceneFollowTheStep) {
  // At t_c/100 every check passes; at t_c/20 (within the hard bound 0.2 and the stability bound)
  // the collisions miss the suite's tolerances, and the failing checks are collisions.
  const drum::Scene fine = drum::load_scene(small_scene, {"time_step.fraction_of_tc=0.01"});
  const verification::GateResult ok = verification::run_gate(fine, {true, false, {}});
  EXPECT_TRUE(ok.passed) << verification::gate_failures(ok);
  // 3 species pairs + 2 species on the wall, 2 speeds, 2 angles; stability; 2 momentum checks
  EXPECT_EQ(ok.checks.size(), 20u + 1 + 2);
  const drum::Scene coarse = drum::load_scene(small_scene, {"time_step.fraction_of_tc=0.05"});
  const verification::GateResult bad = verification::run_gate(coarse, {true, true, {"verlet"}});
  EXPECT_FALSE(bad.passed);
  for (const verification::GateCheck& g : bad.checks) {
    if (!g.passed) {
      EXPECT_EQ(g.kind, "collision") << g.name;
    }
  }
  // the recommendation: a tried step, finer than the failing one, that passes
  const auto& rec = bad.recommended.at("verlet");
  ASSERT_TRUE(rec.at("dt_over_tc").is_number()) << rec.dump();
  EXPECT_LT(rec.at("dt_over_tc").get<double>(), 0.05);
  const drum::Scene at_rec =
      drum::load_scene(small_scene, {"time_step.fraction_of_tc=" + std::to_string(rec.at("dt_over_tc").get<double>())});
  EXPECT_TRUE(verification::run_gate(at_rec, {true, false, {}}).passed);
}

// The gate checks the scene's model: its collisions carry the scene's tangential law and wall
// geometry (they were always truncated on a concave wall, whatever the scene said).
TEST(Gate, CollisionsCarryTheScenesTangentialLawAndWallGeometry) {
  const drum::Scene s = drum::load_scene(
      small_scene, {"contact.tangential_law=\"untruncated\"", "drum.wall_geometry=\"convex_particle\""});
  const std::vector<verification::SceneCollision> cs = verification::scene_collisions(s);
  ASSERT_FALSE(cs.empty());
  std::size_t walls = 0;
  for (const auto& c : cs) {
    EXPECT_EQ(c.collision.tangential_law, TangentialLaw::untruncated) << c.label;
    if (c.collision.partner == verification::Partner::concave_wall) {
      ++walls;
      EXPECT_EQ(c.collision.wall_geometry, WallGeometry::convex_particle) << c.label;
    }
  }
  EXPECT_GT(walls, 0u);
}

TEST(Gate, StabilityBoundRefusesAStepTheDrumDoesNotSurvive) {
  // verlet blew up while settling the small scene at 0.2 t_c and the S-type scene at 0.15, and ran
  // through at 0.15 and 0.12 (docs/verification.md "Stability in the drum"): the bound is the
  // smaller over the margin, 0.12 / 2; 0.1 is within the hard bound 0.2 but fails the gate's
  // stability check.
  const drum::Scene s = drum::load_scene(small_scene, {"time_step.fraction_of_tc=0.1"});
  const verification::GateResult r = verification::run_gate(s, {true, false, {}});
  EXPECT_FALSE(r.passed);
  bool stability_failed = false;
  for (const verification::GateCheck& g : r.checks)
    if (g.kind == "stability") {
      stability_failed = !g.passed;
      EXPECT_DOUBLE_EQ(g.tolerance, 0.06);
      EXPECT_DOUBLE_EQ(g.numbers.at("measured_small_test_dt_over_tc").get<double>(), 0.15);
      EXPECT_DOUBLE_EQ(g.numbers.at("measured_s_type_dt_over_tc").get<double>(), 0.12);
    }
  EXPECT_TRUE(stability_failed);
}

TEST(Gate, RunRefusesAStepTheGateFailsAndWritesNothing) {
  const std::string dir = fresh_dir("drumdem_test_gate", "refused");
  const std::string log = dir + ".log";
  EXPECT_EQ(wait_status(spawn_drumdem(short_run(dir, "0.05"), log)), 2) << slurp(log);
  const std::string text = slurp(log);
  EXPECT_NE(text.find("time_step.fraction_of_tc = 0.05"), std::string::npos) << text;
  EXPECT_NE(text.find("fails the gate"), std::string::npos) << text;
  EXPECT_NE(text.find("error/tolerance"), std::string::npos) << text;  // the failing numbers
  EXPECT_NE(text.find("recommended for verlet"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir + "/summary.json"));
}

TEST(Gate, RunPassesAGoodStepAndRecordsTheGate) {
  const std::string dir = fresh_dir("drumdem_test_gate", "passed");
  const std::string log = dir + ".log";
  ASSERT_EQ(wait_status(spawn_drumdem(short_run(dir, "0.01"), log)), 0) << slurp(log);
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/summary.json"));
  EXPECT_TRUE(j.at("verified").get<bool>());
  EXPECT_TRUE(j.at("verification").at("passed").get<bool>());
  EXPECT_LT(j.at("verification").at("seconds").get<double>(), 5.0);  // the gate costs seconds at most
}

TEST(Gate, NoVerifySaysSoOnStderrAndInTheSummary) {
  const std::string dir = fresh_dir("drumdem_test_gate", "skipped");
  const std::string log = dir + ".log";
  std::vector<std::string> args = short_run(dir, "0.05");  // a step the gate would refuse
  args.push_back("--no-verify");
  ASSERT_EQ(wait_status(spawn_drumdem(args, log)), 0) << slurp(log);
  EXPECT_NE(slurp(log).find("--no-verify: the gate was skipped"), std::string::npos) << slurp(log);
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/summary.json"));
  EXPECT_FALSE(j.at("verified").get<bool>());
  EXPECT_TRUE(j.at("verification").contains("skipped"));
}

TEST(Gate, VerifyWritesItsJson) {
  const std::string dir = fresh_dir("drumdem_test_gate", "verify");
  const std::string log = dir + "/verify.log", json = dir + "/gate.json";
  EXPECT_EQ(wait_status(spawn_drumdem(
                {"verify", small_scene, "--quick", "--set", "time_step.fraction_of_tc=0.01", "--json", json}, log)),
            0)
      << slurp(log);
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_TRUE(j.at("passed").get<bool>());
  for (const auto& c : j.at("checks")) {
    EXPECT_TRUE(c.contains("tolerance") && c.contains("passed") && c.contains("numbers")) << c.dump();
  }
  EXPECT_TRUE(j.at("recommended_dt_over_tc").at("verlet").at("dt_over_tc").is_number());
  EXPECT_TRUE(j.at("recommended_dt_over_tc").at("arkode").at("dt_over_tc").is_null());  // adaptive: says why
  EXPECT_NE(slurp(log).find("stability"), std::string::npos);                           // the table
}

}  // namespace
}  // namespace drumdem
