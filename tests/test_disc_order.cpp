// Space-filling-curve renumbering of the discs: a permutation, physics unchanged by it, kept by
// checkpoints, and applied by maintain_neighbours on large scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "integrators/integrator.hpp"
#include "src/disc_order.hpp"
#include "src/neighbours.hpp"
#include "src/packing.hpp"
#include "src/system.hpp"

namespace drumdem {
namespace {

KernelSetup pile_setup() {
  KernelSetup k;
  k.materials = {{"disc", 1e7, 0.3, 2e-6}};
  k.species = {{"small", 1e-3, 1000, 0}, {"big", 1.5e-3, 1000, 0}};
  DrumWall wall;
  wall.radius_m = 0.03;
  k.drums.push_back(wall);
  k.gravity_y_m_s2 = -9.8;
  return k;
}

// A settled-ish pile: 400 discs dropped in a 60 mm drum, run with Verlet for 20 ms.
struct Pile {
  KernelSetup setup = pile_setup();
  std::vector<Disc> discs;
  std::vector<std::uint32_t> species;
  Pile() {
    discs = random_discs_in_circle(setup.species, {200, 80}, 0, 0, 0.03, -0.03, 3, 5e-5);
    for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  }
  std::unique_ptr<System> system() const {
    return std::make_unique<System>(ForceKernel(setup, species), discs, PairList{});
  }
};

TEST(DiscOrder, MortonOrderIsAPermutationThatGroupsNeighbours) {
  const Pile pile;
  auto sys = pile.system();
  const auto order = morton_order(sys->state().view(), 3.5e-3);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> ids(order.size());
  std::iota(ids.begin(), ids.end(), 0u);
  EXPECT_EQ(sorted, ids);
  // consecutive discs along the curve are close: mean step far below the drum size
  const auto s = sys->state().view();
  double mean = 0;
  for (std::size_t k = 1; k < order.size(); ++k)
    mean += std::hypot(s.x()[order[k]] - s.x()[order[k - 1]], s.y()[order[k]] - s.y()[order[k - 1]]);
  mean /= static_cast<double>(order.size() - 1);
  EXPECT_LT(mean, 0.01);  // drum diameter 0.06 m; random order gives ~0.03 m
}

TEST(DiscOrder, ForcesAreEquivariantUnderRenumbering) {
  const Pile pile;
  auto sys = pile.system();
  NeighbourList nl(1e-3, {0, 0});  // no automatic reordering here
  maintain_neighbours(*sys, nl);
  auto verlet = make_integrator("verlet");
  for (int k = 0; k < 4000; ++k) {  // contacts with stretched tangential springs
    verlet->advance(*sys, 2e-6);
    maintain_neighbours(*sys, nl);
  }
  Rates before(sys->state().layout());
  sys->evaluate(sys->state().view(), sys->time(), before.view());
  const std::vector<double> ax(before.view().ax().begin(), before.view().ax().end());
  const std::vector<double> al(before.view().alpha().begin(), before.view().alpha().end());
  const auto order = morton_order(sys->state().view(), 3.5e-3);
  sys->reorder_discs(order);
  Rates after(sys->state().layout());
  sys->evaluate(sys->state().view(), sys->time(), after.view());
  double scale = 0, worst = 0;
  for (double a : ax) scale = std::max(scale, std::abs(a));
  for (std::size_t k = 0; k < order.size(); ++k) {
    worst = std::max(worst, std::abs(after.view().ax()[k] - ax[order[k]]));
    worst = std::max(worst, std::abs(after.view().alpha()[k] - al[order[k]]) * 1e-3);  // alpha r ~ a
  }
  EXPECT_LT(worst, 1e-12 * scale);  // only the summation order differs
  for (std::size_t p = 0; p < sys->pairs().size(); ++p) {
    if (sys->pairs().j[p] < order.size()) {
      EXPECT_LT(sys->pairs().i[p], sys->pairs().j[p]);
    }
  }
}

TEST(DiscOrder, MaintainNeighboursRenumbersLargeScenesAndSnapshotsKeepTheOrder) {
  const Pile pile;
  auto sys = pile.system();
  NeighbourList nl(1e-3, {2, 100});  // every second build, scenes of 100 discs or more
  maintain_neighbours(*sys, nl);
  auto verlet = make_integrator("verlet");
  for (int k = 0; k < 3000; ++k) {
    verlet->advance(*sys, 2e-6);
    maintain_neighbours(*sys, nl);
  }
  EXPECT_NE(sys->kernel().discs().species, pile.species);  // renumbered
  // A snapshot restores into a System built in the original order, and both go on identically.
  const SystemSnapshot snap = sys->snapshot();
  const NeighbourList::Snapshot nsnap = nl.snapshot();
  std::vector<double> vstate;
  verlet->save_state(vstate);
  auto copy = pile.system();
  copy->restore(snap);
  EXPECT_EQ(copy->kernel().discs().species, sys->kernel().discs().species);
  EXPECT_EQ(copy->kernel().discs().radius_m, sys->kernel().discs().radius_m);
  NeighbourList nl2(1e-3, {2, 100});
  nl2.restore(nsnap);
  auto verlet2 = make_integrator("verlet");
  ASSERT_TRUE(verlet2->restore_state(*copy, vstate));
  for (int k = 0; k < 2000; ++k) {
    verlet->advance(*sys, 2e-6);
    maintain_neighbours(*sys, nl);
    verlet2->advance(*copy, 2e-6);
    maintain_neighbours(*copy, nl2);
  }
  EXPECT_EQ(sys->state().buffer(), copy->state().buffer());  // bitwise
}

}  // namespace
}  // namespace drumdem
