// Sharing a step among OpenMP threads: the partition of discs and pairs, and Verlet's shared step
// (docs/performance.md "Two threads"): deterministic for a thread count, and the same physics as
// one thread within round-off.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "integrators/integrator.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"
#include "src/thread_partition.hpp"
#include "tests/kernel_scenes.hpp"

namespace drumdem {
namespace {

using testing::Threads;
using Dense = testing::StirredDrum;

// A run of a scene (Verlet unless named): the System, its neighbour list and the integrator.
struct Sim {
  System sys;
  NeighbourList nl;
  std::unique_ptr<Integrator> integ;
  Sim(const Dense& scene, double skin_m, const std::string& integrator = "verlet")
      : sys(ForceKernel(scene.setup, scene.species), scene.discs, PairList{}),
        nl(skin_m),
        integ(make_integrator(integrator)) {
    maintain_neighbours(sys, nl);
  }
  void steps(int k) {
    for (int s = 0; s < k; ++s) {
      integ->advance(sys, 2e-6);
      maintain_neighbours(sys, nl);
    }
  }
};

// The state and ledger after `steps` Verlet steps with `threads` OpenMP threads.
struct Outcome {
  std::vector<double> state;
  EnergyLedger ledger;
  std::size_t pairs = 0;
};
Outcome run(const Dense& scene, int threads, int steps) {
  const Threads use(threads);
  Sim sim(scene, 1e-3);
  sim.steps(steps);
  return {sim.sys.state().buffer(), sim.sys.ledger(), sim.sys.pairs().size()};
}

TEST(ThreadPartition, SharesEveryDiscAndPairOnceWithPairsOfOwnedDiscs) {
  const Dense scene;
  System sys(ForceKernel(scene.setup, scene.species), scene.discs, PairList{});
  NeighbourList nl(1e-3);
  maintain_neighbours(sys, nl);
  const PairList& pairs = sys.pairs();
  const std::size_t n = scene.discs.size();
  for (const int threads : {1, 2, 3, 8}) {
    const ThreadPartition part = partition_pairs(pairs, n, threads);
    ASSERT_EQ(part.disc_begin.size(), std::size_t(threads) + 1);
    EXPECT_EQ(part.disc_begin.front(), 0u);
    EXPECT_EQ(part.disc_begin.back(), n);
    EXPECT_EQ(part.pair_begin.front(), 0u);
    EXPECT_EQ(part.pair_begin.back(), pairs.size());
    for (int t = 0; t < threads; ++t) {
      const std::size_t lo = part.disc_begin[t], hi = part.disc_begin[t + 1];
      EXPECT_LE(lo, hi);
      std::vector<std::uint32_t> crossing;
      for (std::size_t p = part.pair_begin[t]; p < part.pair_begin[t + 1]; ++p) {
        ASSERT_GE(pairs.i[p], lo);
        ASSERT_LT(pairs.i[p], hi);
        if (pairs.j[p] < n && (pairs.j[p] < lo || pairs.j[p] >= hi)) crossing.push_back(pairs.j[p]);
      }
      std::sort(crossing.begin(), crossing.end());
      crossing.erase(std::unique(crossing.begin(), crossing.end()), crossing.end());
      EXPECT_EQ(part.crossing[t], crossing) << "thread " << t;
      // balanced by pairs: no share above twice the mean
      EXPECT_LT(double(part.pair_begin[t + 1] - part.pair_begin[t]), 2.0 * pairs.size() / threads + 16);
    }
  }
  EXPECT_THROW(partition_pairs(pairs, n, 0), std::invalid_argument);
}

TEST(ThreadPartition, TheNeighbourListBuiltByTwoThreadsIsTheOneOfOne) {
  const Dense scene;
  System sys(ForceKernel(scene.setup, scene.species), scene.discs, PairList{});
  auto build = [&](int threads) {
    const Threads use(threads);
    NeighbourList nl(1e-3);
    return nl.build(sys.state().view(), sys.kernel().discs(), sys.kernel().setup());
  };
  const PairList one = build(1), two = build(2);
  ASSERT_GT(one.size(), 4096u);
  EXPECT_EQ(one.i, two.i);
  EXPECT_EQ(one.j, two.j);
}

TEST(ThreadPartition, AListNotSortedByDiscGoesToThreadZeroWhole) {
  PairList l;
  l.add(5, 6);
  l.add(1, 2);
  l.add(3, 9);
  const ThreadPartition part = partition_pairs(l, 10, 2);
  EXPECT_EQ(part.pair_begin, (std::vector<std::size_t>{0, 3, 3}));
  EXPECT_EQ(part.disc_begin, (std::vector<std::size_t>{0, 10, 10}));
  EXPECT_TRUE(part.crossing[0].empty());
}

TEST(SharedStep, TwoThreadsAreDeterministicAndAgreeWithOneThread) {
  const Dense scene;
  const int steps = 400;
  const Outcome one = run(scene, 1, steps);
  ASSERT_GE(one.pairs, 4096u) << "the scene must be large enough for the shared step";
  const Outcome two = run(scene, 2, steps), again = run(scene, 2, steps);
  EXPECT_EQ(two.state, again.state);  // bitwise, for a given thread count
  EXPECT_EQ(two.ledger.damping_J, again.ledger.damping_J);
  EXPECT_EQ(two.ledger.friction_J, again.ledger.friction_J);
  // Against one thread only the summation order differs: agreement to round-off, grown little in
  // 400 steps (positions to 1e-12 of the drum radius, the ledger to 1e-9 relative).
  ASSERT_EQ(one.state.size(), two.state.size());
  const std::size_t n = scene.discs.size();
  double worst_x = 0;
  for (std::size_t k = 0; k < 2 * n; ++k) worst_x = std::max(worst_x, std::abs(one.state[k] - two.state[k]));
  EXPECT_LT(worst_x, 1e-12 * 0.1);
  EXPECT_NE(one.ledger.damping_J, 0.0);
  EXPECT_NEAR(two.ledger.damping_J, one.ledger.damping_J, 1e-9 * one.ledger.damping_J);
  EXPECT_NEAR(two.ledger.friction_J, one.ledger.friction_J, 1e-9 * one.ledger.friction_J);
  EXPECT_NEAR(two.ledger.wall_work_J, one.ledger.wall_work_J, 1e-9 * std::abs(one.ledger.wall_work_J));
}

// Verlet's kick measures the largest displacement since the last neighbour build (at one thread
// and in the shared step); maintain_neighbours decides from that note exactly as from its own pass.
TEST(SharedStep, TheKickNotesTheDisplacementThatDecidesRebuilds) {
  const Dense scene;
  for (const int threads : {1, 2}) {
    const Threads use(threads);
    Sim sim(scene, 1e-3);
    System& sys = sim.sys;
    NeighbourList& nl = sim.nl;
    auto& verlet = sim.integ;
    int rebuilds = 0, crossings = 0;
    for (int k = 0; k < 600; ++k) {
      verlet->advance(sys, 2e-6);
      ASSERT_TRUE(sys.neighbour_watch().max_d2_m2.has_value()) << "step " << k;
      const double noted = *sys.neighbour_watch().max_d2_m2;
      const NeighbourList::Snapshot ref = nl.snapshot();
      const auto v = sys.state().view();
      double direct = 0;
      for (std::size_t i = 0; i < scene.discs.size(); ++i)
        direct =
            std::max(direct, std::pow(v.x()[i] - ref.x_at_build[i], 2) + std::pow(v.y()[i] - ref.y_at_build[i], 2));
      ASSERT_NEAR(noted, direct, 1e-18) << "step " << k;
      ASSERT_EQ(nl.needs_rebuild_for(noted), nl.needs_rebuild(v)) << "step " << k;
      crossings += nl.needs_rebuild(v);
      const std::uint64_t builds = nl.builds();
      maintain_neighbours(sys, nl);
      rebuilds += nl.builds() > builds;
    }
    EXPECT_GT(rebuilds, 0) << threads << " threads";  // the run does cross the skin
    EXPECT_EQ(rebuilds, crossings);
    // a restored System has no note until the next step
    const SystemSnapshot snap = sys.snapshot();
    sys.restore(snap);
    EXPECT_FALSE(sys.neighbour_watch().max_d2_m2.has_value());
  }
}

// Verlet carries its cached rates, and Gear its pair values, across a neighbour rebuild
// (System::last_pair_carry) instead of evaluating again or restarting: on one thread the trajectory
// is then bitwise independent of when the list is rebuilt, i.e. of the skin (a scene below the
// renumbering threshold, so the disc order is fixed).
class SkinFree : public ::testing::TestWithParam<std::string> {};

TEST_P(SkinFree, TheTrajectoryDoesNotDependOnTheSkin) {
  Dense scene;
  scene.discs.resize(1500);
  scene.species.resize(1500);
  const Threads use(1);
  auto final_state = [&](double skin_m, std::uint64_t& builds, std::uint64_t& evaluations) {
    Sim sim(scene, skin_m, GetParam());
    sim.steps(1500);
    builds = sim.nl.builds();
    evaluations = sim.sys.evaluations();
    const auto& b = sim.sys.state().buffer();
    return std::vector<double>(b.begin(), b.begin() + 5 * static_cast<std::ptrdiff_t>(scene.discs.size()));
  };
  std::uint64_t builds_fine = 0, builds_coarse = 0, evals_fine = 0, evals_coarse = 0;
  const std::vector<double> fine = final_state(3e-4, builds_fine, evals_fine),
                            coarse = final_state(2e-3, builds_coarse, evals_coarse);
  EXPECT_GT(builds_fine, builds_coarse + 2);  // the schedules differ
  EXPECT_EQ(evals_fine, evals_coarse);        // no evaluation at a rebuild
  EXPECT_EQ(fine, coarse);
}

INSTANTIATE_TEST_SUITE_P(Integrators, SkinFree, ::testing::Values("verlet", "gear5", "gear6"));

// A System and its Verlet (or Gear) saved right after a rebuild (before the step that carries the
// rates or pair values across it) and restored into fresh objects go on bitwise as the originals.
// Also on two threads with the full scene (the shared step, whose partition must come out the
// same after a restore, and disc renumbering every 16 builds), and saved 50 steps after the
// rebuild (the partition of the restored run is then computed at another step than the original).
class Restore : public ::testing::TestWithParam<std::tuple<int, int, std::string>> {};

TEST_P(Restore, AfterARebuildTheRunGoesOnBitForBit) {
  const auto [threads, steps_after, integrator] = GetParam();
  Dense scene;
  if (threads == 1) {
    scene.discs.resize(1500);
    scene.species.resize(1500);
  }
  const Threads use(threads);
  const double skin = threads == 1 ? 3e-4 : 1e-3;  // the full scene needs 1 mm for 4,096 pairs
  Sim sim(scene, skin, integrator);
  System& sys = sim.sys;
  NeighbourList& nl = sim.nl;
  auto& verlet = sim.integ;
  const std::uint64_t builds = nl.builds();
  for (int k = 0; k < 5000 && nl.builds() < builds + 2; ++k) sim.steps(1);  // up to the second rebuild
  ASSERT_EQ(nl.builds(), builds + 2);
  sim.steps(steps_after);
  ASSERT_EQ(nl.builds(), builds + 2);
  const SystemSnapshot snap = sys.snapshot();
  const NeighbourList::Snapshot nl_snap = nl.snapshot();
  std::vector<double> saved;
  verlet->save_state(saved);
  auto go_on = [&](System& s, NeighbourList& l, Integrator& it) {
    for (int k = 0; k < 300; ++k) {
      it.advance(s, 2e-6);
      maintain_neighbours(s, l);
    }
    return s.state().buffer();
  };
  const std::vector<double> straight = go_on(sys, nl, *verlet);
  System again(ForceKernel(scene.setup, scene.species), scene.discs, PairList{});
  again.restore(snap);
  NeighbourList nl2(skin);
  nl2.restore(nl_snap);
  auto verlet2 = make_integrator(integrator);
  ASSERT_TRUE(verlet2->restore_state(again, saved));
  const std::vector<double> resumed = go_on(again, nl2, *verlet2);
  if (threads > 1) {
    ASSERT_GE(sys.pairs().size(), 4096u);  // the shared step was taken
  }
  EXPECT_EQ(resumed, straight);
}

INSTANTIATE_TEST_SUITE_P(Threads, Restore,
                         ::testing::Values(std::tuple{1, 0, "verlet"}, std::tuple{2, 0, "verlet"},
                                           std::tuple{2, 50, "verlet"}, std::tuple{1, 0, "gear5"}));

}  // namespace
}  // namespace drumdem
