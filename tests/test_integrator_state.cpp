// The integrators' saved states (save_state / restore_state, docs/checkpoint.md) as a damaged
// checkpoint may hold them: a count that is no exact integer in [0, 2^53] is refused (restore_state
// returns false and the integrator starts afresh), never converted (undefined behaviour: found by
// fuzz_checkpoint, a step count of 5.9e90 in Verlet's state), and an intact state restores.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "integrators/integrator.hpp"
#include "src/packing.hpp"
#include "src/system.hpp"

namespace drumdem {
namespace {

// 30 discs in a 30 mm drum under gravity, a few steps taken so that the saved state is primed.
struct SmallPile {
  KernelSetup setup;
  std::vector<Disc> discs;
  std::vector<std::uint32_t> species;
  SmallPile() {
    setup.materials = {{"disc", 1e7, 0.3, 2e-6}};
    setup.species = {{"small", 1e-3, 1000, 0}};
    DrumWall wall;
    wall.radius_m = 0.015;
    setup.drums.push_back(wall);
    setup.gravity_y_m_s2 = -9.8;
    discs = random_discs_in_circle(setup.species, {30}, 0, 0, 0.015, -0.015, 3, 5e-5);
    for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  }
  std::unique_ptr<System> system() const {
    return std::make_unique<System>(ForceKernel(setup, species), discs, PairList{});
  }
};

// The saved state of `name` after a few steps, and the System it belongs to.
std::vector<double> saved_state(const std::string& name, System& sys) {
  auto integrator = make_integrator(name);
  for (int k = 0; k < 5; ++k) integrator->advance(sys, 2e-6);
  std::vector<double> state;
  integrator->save_state(state);
  return state;
}

TEST(SavedCount, OnlyExactIntegersInRangeAreCounts) {
  std::uint64_t v = 7;
  EXPECT_TRUE(saved_count(0.0, v));
  EXPECT_EQ(v, 0u);
  EXPECT_TRUE(saved_count(9007199254740992.0, v));  // 2^53
  EXPECT_EQ(v, 9007199254740992u);
  for (double bad : {-1.0, 0.5, 5.92014e90, 9007199254740994.0, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()})
    EXPECT_FALSE(saved_count(bad, v)) << bad;
}

// Each count position of the state in turn (Verlet: epoch, steps, rejected, evaluations, then the
// two buffers' disc and pair counts; Gear: n, p, epoch and the counters), set to values no count
// can be: refused. The unchanged state restores.
void expect_damaged_counts_refused(const std::string& name, const std::vector<std::size_t>& count_positions) {
  const SmallPile pile;
  auto sys = pile.system();
  const std::vector<double> good = saved_state(name, *sys);
  ASSERT_TRUE(make_integrator(name)->restore_state(*sys, good)) << name;
  for (std::size_t at : count_positions) {
    ASSERT_LT(at, good.size());
    for (double bad : {5.92014e90, -3.0, 2.5, std::numeric_limits<double>::quiet_NaN()}) {
      std::vector<double> damaged = good;
      damaged[at] = bad;
      EXPECT_FALSE(make_integrator(name)->restore_state(*sys, damaged)) << name << ": position " << at << " = " << bad;
    }
  }
}

TEST(IntegratorState, VerletRefusesACountThatIsNoCount) {
  // [tag, primed, current, epoch, steps, rejected, evaluations, discs, pairs, buffer...]
  expect_damaged_counts_refused("verlet", {3, 4, 5, 6, 7, 8});
}

TEST(IntegratorState, GearRefusesACountThatIsNoCount) {
  // [tag, values, primed, n, p, dt, epoch, steps, rejected, evaluations, ...]
  expect_damaged_counts_refused("gear5", {3, 4, 6, 7, 8, 9});
}

TEST(IntegratorState, GearRefusesAStepThatIsNotFinite) {
  const SmallPile pile;
  auto sys = pile.system();
  std::vector<double> state = saved_state("gear5", *sys);
  state[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(make_integrator("gear5")->restore_state(*sys, state));
}

}  // namespace
}  // namespace drumdem
