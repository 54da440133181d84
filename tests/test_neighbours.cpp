// The neighbour search against brute force, the Verlet-skin rebuild rule, history carried over
// rebuilds, the random packings, and a settling drum as a physics smoke test.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "integrators/factories.hpp"
#include "src/error.hpp"
#include "src/force_kernel.hpp"
#include "src/neighbours.hpp"
#include "src/packing.hpp"
#include "src/system.hpp"

namespace drumdem {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Uniform on [lo, hi) from raw words, as in packing.cpp, so the test scenes are the same everywhere.
double uniform(std::mt19937_64& g, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(g() >> 11) * 0x1.0p-53;
}

// The reference: every pair tested, same criteria as the header states, in (i, j) order.
PairList brute_force(ConstStateView s, const DiscProperties& d, const KernelSetup& k, double skin) {
  PairList out;
  const std::size_t n = s.layout.discs;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = s.x()[i] - s.x()[j], dy = s.y()[i] - s.y()[j];
      const double reach = d.radius_m[i] + d.radius_m[j] + skin;
      if (dx * dx + dy * dy < reach * reach) out.add(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    }
    for (std::size_t w = 0; w < k.flat_walls.size(); ++w) {
      const FlatWall& f = k.flat_walls[w];
      if ((s.x()[i] - f.x_m) * f.nx + (s.y()[i] - f.y_m) * f.ny < d.radius_m[i] + skin)
        out.add(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(n + w));
    }
    for (std::size_t w = 0; w < k.drums.size(); ++w) {
      const DrumWall& dr = k.drums[w];
      const double rx = s.x()[i] - dr.cx_m, ry = s.y()[i] - dr.cy_m;
      if (dr.radius_m - std::sqrt(rx * rx + ry * ry) < d.radius_m[i] + skin)
        out.add(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(n + k.flat_walls.size() + w));
    }
  }
  return out;
}

// n discs of radius 1 or 1.5 mm at independent uniform positions (overlaps allowed: the search
// must not care) in a square of side `side_m`.
struct Scene {
  State state;
  DiscProperties discs;
  KernelSetup setup;
};
Scene random_scene(std::size_t n, double side_m, std::uint64_t seed, bool walls) {
  Scene sc;
  sc.state = State(Layout{n, 0});
  std::mt19937_64 g(seed);
  auto v = sc.state.view();
  for (std::size_t i = 0; i < n; ++i) {
    v.x()[i] = uniform(g, 0, side_m);
    v.y()[i] = uniform(g, 0, side_m);
    sc.discs.radius_m.push_back(g() % 2 ? 1.0e-3 : 1.5e-3);
  }
  if (walls) {
    sc.setup.flat_walls = {FlatWall{0, 0.01, 0, 1}, FlatWall{side_m, 0, -std::sqrt(0.5), std::sqrt(0.5)}};
    sc.setup.drums = {DrumWall{0.5 * side_m, 0.5 * side_m, 0.45 * side_m},
                      DrumWall{0.3 * side_m, 0.6 * side_m, 0.1 * side_m}};
  }
  return sc;
}

void expect_same_pairs(const PairList& got, const PairList& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  EXPECT_EQ(got.i, want.i) << what;
  EXPECT_EQ(got.j, want.j) << what;
}

TEST(NeighbourList, MatchesBruteForce) {
  for (const bool walls : {false, true}) {
    Scene sc = random_scene(2000, 0.15, 42, walls);
    for (const double skin : {0.1e-3, 0.5e-3, 1e-3, 4e-3}) {
      NeighbourList nl(skin);
      const PairList got = nl.build(sc.state.view(), sc.discs, sc.setup);
      const PairList want = brute_force(sc.state.view(), sc.discs, sc.setup, skin);
      const std::string what = "skin " + std::to_string(skin) + (walls ? " with walls" : " without walls");
      EXPECT_GT(want.size(), 1000u) << what;  // the scene is dense enough to mean something
      expect_same_pairs(got, want, what);
      // Reusing the cell arrays gives the same answer.
      expect_same_pairs(nl.build(sc.state.view(), sc.discs, sc.setup), want, what + ", second build");
    }
  }
}

TEST(NeighbourList, StrayDiscDoesNotBlowUpTheGrid) {
  Scene sc = random_scene(500, 0.05, 7, true);
  sc.state.view().x()[123] = 1.0e3;  // one disc a kilometre away
  NeighbourList nl(0.5e-3);
  expect_same_pairs(nl.build(sc.state.view(), sc.discs, sc.setup),
                    brute_force(sc.state.view(), sc.discs, sc.setup, 0.5e-3), "stray disc");
  EXPECT_LE(nl.cells_x() * nl.cells_y(), 4u * 500u);
}

TEST(NeighbourList, NeedsRebuildAtHalfTheSkin) {
  const double skin = 1e-3;
  Scene sc = random_scene(100, 0.03, 3, false);
  NeighbourList nl(skin);
  EXPECT_TRUE(nl.needs_rebuild(sc.state.view()));  // never built
  nl.build(sc.state.view(), sc.discs, sc.setup);
  EXPECT_EQ(nl.builds(), 1u);
  EXPECT_FALSE(nl.needs_rebuild(sc.state.view()));
  auto v = sc.state.view();
  const double c = std::sqrt(0.5);
  v.x()[17] += 0.499 * skin * c;  // diagonal: the displacement, not each component, counts
  v.y()[17] += 0.499 * skin * c;
  EXPECT_FALSE(nl.needs_rebuild(sc.state.view()));
  v.x()[17] += 0.002 * skin * c;
  v.y()[17] += 0.002 * skin * c;
  EXPECT_TRUE(nl.needs_rebuild(sc.state.view()));
  nl.build(sc.state.view(), sc.discs, sc.setup);
  EXPECT_FALSE(nl.needs_rebuild(sc.state.view()));
  v.y()[99] -= 0.501 * skin;
  EXPECT_TRUE(nl.needs_rebuild(sc.state.view()));
  // A state with another disc count always asks for a rebuild.
  EXPECT_TRUE(nl.needs_rebuild(ConstStateView{Layout{99, 0}, sc.state.buffer().data()}));
}

TEST(NeighbourList, SkinMustBePositive) {
  for (const double skin : {0.0, -1e-3, std::nan("")}) {
    try {
      NeighbourList nl(skin);
      FAIL() << "no error for skin " << skin;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("neighbour.skin_m"), std::string::npos) << e.what();
    }
  }
}

KernelSetup drum_setup(double drum_radius_m) {
  KernelSetup k;
  k.materials = {{"m", 1e7, 0.3, 2e-6}};
  k.species = {{"small", 1.0e-3, 1000, 0}, {"big", 1.5e-3, 1000, 0}};
  k.contact.friction_mu = 0.5;
  k.drums = {DrumWall{0, 0, drum_radius_m}};
  k.gravity_y_m_s2 = -9.81;
  return k;
}

std::vector<std::uint32_t> species_of(const std::vector<Disc>& discs) {
  std::vector<std::uint32_t> s;
  for (const Disc& d : discs) s.push_back(static_cast<std::uint32_t>(d.species));
  return s;
}

std::size_t find_pair(const PairList& l, std::uint32_t i, std::uint32_t j) {
  for (std::size_t p = 0; p < l.size(); ++p)
    if (l.i[p] == i && l.j[p] == j) return p;
  return l.size();
}

TEST(NeighbourList, MaintainKeepsHistoryOfPersistingPairs) {
  // A row of touching discs on a drum floor, plus one free disc far from them.
  KernelSetup k = drum_setup(0.05);
  std::vector<Disc> discs;
  const double rho = 0.05 - 1e-3 + 1e-5;  // 10 um into the wall
  for (int q = 0; q < 6; ++q) {           // and 10 um into each other
    const double theta = (q - 2.5) * 1.99e-3 / rho;
    discs.push_back(Disc{rho * std::sin(theta), -rho * std::cos(theta)});
  }
  discs.push_back(Disc{0.0, 0.02});
  System sys(ForceKernel(k, species_of(discs)), discs, PairList{});
  NeighbourList nl(1e-3);
  maintain_neighbours(sys, nl);
  EXPECT_EQ(nl.builds(), 1u);
  maintain_neighbours(sys, nl);  // nothing moved: no rebuild
  EXPECT_EQ(nl.builds(), 1u);
  sys.commit(0);  // opens the contacts of the new list and fixes their k_t
  ASSERT_GT(sys.last_commit().contacts, 4u);
  const PairList before = sys.pairs();
  const std::vector<double> kt_before = sys.history().k_t;
  auto z = sys.state().view().zeta();
  for (std::size_t p = 0; p < z.size(); ++p) z[p] = sys.history().touching[p] ? 1e-8 * double(p + 1) : 0.0;
  const std::vector<double> zeta_before(z.begin(), z.end());

  sys.state().view().y()[6] = 0.03;  // the free disc moves a full centimetre: rebuild
  maintain_neighbours(sys, nl);
  EXPECT_EQ(nl.builds(), 2u);
  std::size_t carried = 0;
  for (std::size_t p = 0; p < before.size(); ++p) {
    const std::size_t q = find_pair(sys.pairs(), before.i[p], before.j[p]);
    ASSERT_LT(q, sys.pairs().size()) << "pair " << before.i[p] << "-" << before.j[p] << " lost";
    EXPECT_EQ(sys.state().view().zeta()[q], zeta_before[p]);
    EXPECT_EQ(sys.history().k_t[q], kt_before[p]);
    carried += kt_before[p] > 0;
  }
  EXPECT_GT(carried, 4u);
}

TEST(System, ReplacePairsMergesSortedAndUnsortedAlike) {
  KernelSetup k = drum_setup(0.05);
  const std::vector<Disc> discs = random_discs_in_circle(k.species, {60, 40}, 0, 0, 0.05, -inf, 11, 0.0);
  System sys(ForceKernel(k, species_of(discs)), discs, PairList{});
  NeighbourList nl(3e-3);
  maintain_neighbours(sys, nl);
  auto z = sys.state().view().zeta();
  for (std::size_t p = 0; p < z.size(); ++p) z[p] = double(sys.pairs().i[p]) * 1e4 + sys.pairs().j[p];
  // The same pairs in a scrambled order, with some dropped: zeta follows identity.
  PairList scrambled;
  std::mt19937_64 g(5);
  for (std::size_t p = 0; p < sys.pairs().size(); ++p)
    if (g() % 4) scrambled.add(sys.pairs().i[p], sys.pairs().j[p]);
  for (std::size_t p = scrambled.size(); p > 1; --p) {
    const std::size_t q = g() % p;
    std::swap(scrambled.i[p - 1], scrambled.i[q]);
    std::swap(scrambled.j[p - 1], scrambled.j[q]);
  }
  scrambled.add(0, 99);  // a pair the old list did not have (unless it did: then it carries too)
  const bool had = find_pair(sys.pairs(), 0, 99) < sys.pairs().size();
  sys.replace_pairs(scrambled);
  const auto l = sys.pairs();
  for (std::size_t p = 0; p + 1 < l.size(); ++p) EXPECT_EQ(sys.state().view().zeta()[p], double(l.i[p]) * 1e4 + l.j[p]);
  EXPECT_EQ(sys.state().view().zeta()[l.size() - 1], had ? 99.0 : 0.0);
}

// ---- packing ----

void expect_valid_packing(const std::vector<Disc>& discs, const std::vector<Species>& sp,
                          const std::vector<std::size_t>& counts, double gap) {
  std::vector<std::size_t> seen(sp.size(), 0);
  for (const Disc& d : discs) ++seen.at(d.species);
  EXPECT_EQ(seen, counts);
  std::size_t overlaps = 0;
  for (std::size_t a = 0; a < discs.size(); ++a)
    for (std::size_t b = a + 1; b < discs.size(); ++b) {
      const double dx = discs[a].x_m - discs[b].x_m, dy = discs[a].y_m - discs[b].y_m;
      overlaps += std::hypot(dx, dy) < sp[discs[a].species].radius_m + sp[discs[b].species].radius_m + gap;
    }
  EXPECT_EQ(overlaps, 0u);
  for (const Disc& d : discs) EXPECT_EQ(d.vx_m_s, 0.0);
}

TEST(Packing, BoxIsOverlapFreeCountedAndDeterministic) {
  const std::vector<Species> sp = {{"small", 1.0e-3, 1000, 0}, {"big", 1.5e-3, 1000, 0}};
  const std::vector<std::size_t> counts = {300, 200};
  const double gap = 0.1e-3;
  const auto a = random_discs_in_box(sp, counts, -0.02, 0.0, 0.08, 0.06, 1234, gap);  // fill 0.42
  expect_valid_packing(a, sp, counts, gap);
  for (const Disc& d : a) {
    const double r = sp[d.species].radius_m + gap;
    EXPECT_TRUE(d.x_m >= -0.02 + r && d.x_m <= 0.08 - r && d.y_m >= r && d.y_m <= 0.06 - r);
  }
  const auto b = random_discs_in_box(sp, counts, -0.02, 0.0, 0.08, 0.06, 1234, gap);
  const auto c = random_discs_in_box(sp, counts, -0.02, 0.0, 0.08, 0.06, 1235, gap);
  bool same = true, differ = false;
  for (std::size_t q = 0; q < a.size(); ++q) {
    same = same && a[q].x_m == b[q].x_m && a[q].y_m == b[q].y_m && a[q].species == b[q].species;
    differ = differ || a[q].x_m != c[q].x_m;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differ);
  // Species are mixed along the index: both appear among the first and the last 50 discs.
  auto bigs = [&](std::size_t from) {
    std::size_t m = 0;
    for (std::size_t q = from; q < from + 50; ++q) m += a[q].species;
    return m;
  };
  EXPECT_GT(bigs(0), 5u);
  EXPECT_LT(bigs(0), 45u);
  EXPECT_GT(bigs(a.size() - 50), 5u);
  EXPECT_LT(bigs(a.size() - 50), 45u);
}

TEST(Packing, CircleAboveAHeight) {
  const std::vector<Species> sp = {{"small", 1.0e-3, 1000, 0}, {"big", 2.0e-3, 1000, 0}};
  const std::vector<std::size_t> counts = {200, 50};
  const double gap = 0.05e-3, R = 0.05, y_min = -0.01;
  const auto discs = random_discs_in_circle(sp, counts, 0.01, 0.0, R, y_min, 99, gap);
  expect_valid_packing(discs, sp, counts, gap);
  for (const Disc& d : discs) {
    const double r = sp[d.species].radius_m;
    EXPECT_LE(std::hypot(d.x_m - 0.01, d.y_m) + r + gap, R * (1 + 1e-12));
    EXPECT_GE(d.y_m - r - gap, y_min);
  }
}

TEST(Packing, ImpossibleFillIsAnInputError) {
  const std::vector<Species> sp = {{"small", 1.0e-3, 1000, 0}};
  // 0.69 of the box: below hexagonal packing, above the RSA jamming limit; and 3x the box.
  for (const std::size_t count : {std::size_t(22), std::size_t(100)}) {
    try {
      random_discs_in_box(sp, {count}, 0, 0, 0.01, 0.01, 1, 0.0);
      FAIL() << "no error for " << count << " discs";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("random_discs_in_box"), std::string::npos) << m;
      EXPECT_NE(m.find("counts = {" + std::to_string(count) + "}"), std::string::npos) << m;
      EXPECT_NE(m.find("cannot fit"), std::string::npos) << m;
      EXPECT_NE(m.find("area fraction of " + std::string(count == 22 ? "0.691" : "3.142")), std::string::npos) << m;
    }
  }
  EXPECT_THROW(random_discs_in_circle(sp, {10}, 0, 0, 0.5e-3, -inf, 1, 0.0), InputError);  // no room for one
  EXPECT_THROW(random_discs_in_box(sp, {1, 2}, 0, 0, 0.01, 0.01, 1, 0.0), InputError);     // counts per species
}

// ---- physics smoke test ----

// 300 discs dropped into a resting drum settle: no instability, kinetic energy decays to < 1% of
// its peak, nobody leaves the drum. Also reports the neighbour-list cost for the settled pile.
TEST(NeighbourList, DrumSettlesUnderGravity) {
  const double R = 0.05, dt = 2e-6, t_end = 0.3, skin = 1e-3;
  KernelSetup k = drum_setup(R);
  const std::vector<Disc> discs = random_discs_in_circle(k.species, {150, 150}, 0, 0, R, -inf, 2024, 0.2e-3);
  System sys(ForceKernel(k, species_of(discs)), discs, PairList{});
  const DiscProperties& d = sys.kernel().discs();
  auto integrator = make_velocity_verlet();
  NeighbourList nl(skin);
  auto kinetic = [&] {
    const auto s = std::as_const(sys).state().view();
    double e = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      e += 0.5 * d.mass_kg[i] * (s.vx()[i] * s.vx()[i] + s.vy()[i] * s.vy()[i]) +
           0.5 * d.inertia_kg_m2[i] * s.spin()[i] * s.spin()[i];
    return e;
  };
  const auto steps = static_cast<std::size_t>(std::llround(t_end / dt));
  double ke_max = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t step = 0; step < steps; ++step) {
    maintain_neighbours(sys, nl);
    ASSERT_NO_THROW(integrator->advance(sys, dt)) << "step " << step;
    if (step % 20 == 0) ke_max = std::max(ke_max, kinetic());
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double ke_end = kinetic();
  EXPECT_LT(ke_end, 0.01 * ke_max) << "KE end " << ke_end << " J, max " << ke_max << " J";
  const auto s = std::as_const(sys).state().view();
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_LT(std::hypot(s.x()[i], s.y()[i]), R) << "disc " << i;

  std::printf(
      "[ settle   ] %zu steps in %.2f s, %llu builds (%.0f steps per build) at skin %.1f mm, "
      "KE max %.3g J end %.3g J, max overlap %.3g of r\n",
      steps, wall_s, static_cast<unsigned long long>(nl.builds()), double(steps) / double(nl.builds()), skin * 1e3,
      ke_max, ke_end, sys.last_commit().max_overlap_fraction);
  for (const double sk : {0.5e-3, 1e-3}) {  // build cost and list size for the settled pile
    NeighbourList probe(sk);
    PairList out;
    probe.build_into(s, d, k, out);
    constexpr int reps = 2000;
    const auto b0 = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; ++r) probe.build_into(s, d, k, out);
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - b0).count();
    std::printf(
        "[ settle   ] skin %.1f mm: %.1f ns per disc per build, %.2f pairs per disc (%zu pairs, "
        "%zu touching at the end)\n",
        sk * 1e3, ns / reps / double(d.size()), double(out.size()) / double(d.size()), out.size(),
        sys.last_commit().contacts);
  }
}

}  // namespace
}  // namespace drumdem
