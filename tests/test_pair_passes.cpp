// The one pair evaluator through its passes: the kernel's plain evaluate() followed by commit(),
// and velocity Verlet's fused evaluate-and-commit pass (integrators/verlet_step.*), given the same
// drum-like many-disc state, agree. The state has a turning drum wall and a flat floor, friction
// and damping, contacts that begin, last, slide and end, and is run under both end criteria, on
// one thread and shared among two, with the lever arm at the radius and to the contact point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "integrators/integrator.hpp"
#include "integrators/verlet_step.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"
#include "tests/kernel_scenes.hpp"

namespace drumdem {
namespace {

constexpr double kDt = 2e-6;

using testing::Threads;

// The stirred drum (tests/kernel_scenes.hpp) with a floor across its lower part (flat-wall pairs
// too), the given end criterion and lever arm.
KernelSetup drum_setup(EndCriterion end, LeverArm arm) {
  KernelSetup k = testing::stirred_drum_setup();
  k.contact.end = end;
  k.contact.lever_arm = arm;
  FlatWall floor;
  floor.y_m = -0.06;
  k.flat_walls.push_back(floor);
  return k;
}

// The stirred drum above the floor, spinning too, after 300 Verlet steps.
System drum_state(EndCriterion end, LeverArm arm) {
  const testing::StirredDrum scene(drum_setup(end, arm), -0.06, 30.0);
  System sys(ForceKernel(scene.setup, scene.species), scene.discs, PairList{});
  NeighbourList nl(1e-3);
  maintain_neighbours(sys, nl);
  auto verlet = make_integrator("verlet");
  for (int k = 0; k < 300; ++k) {
    verlet->advance(sys, kDt);
    maintain_neighbours(sys, nl);
  }
  return sys;
}

// Largest |a - b| over the entries, relative to the largest |a|.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0, worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    scale = std::max(scale, std::abs(a[k]));
    worst = std::max(worst, std::abs(a[k] - b[k]));
  }
  return scale > 0 ? worst / scale : worst;
}

struct Case {
  EndCriterion end;
  int threads;
  double dt_s;  // the fused pass's spring prediction (0: the state's own spring)
  LeverArm arm = LeverArm::radius;
};
std::string name(const ::testing::TestParamInfo<Case>& info) {
  return std::string(to_string(info.param.end)) + "_" + std::to_string(info.param.threads) + "threads_" +
         (info.param.dt_s > 0 ? "predicted" : "own") + "_spring" +
         (info.param.arm == LeverArm::radius ? "" : "_contact_point_arm");
}

class PairPasses : public ::testing::TestWithParam<Case> {};

TEST_P(PairPasses, PlainEvaluateAndCommitAgreeWithTheFusedPass) {
  const Case c = GetParam();
  const Threads use(c.threads);
  System plain = drum_state(c.end, c.arm);
  const Layout layout = plain.state().layout();
  ASSERT_GE(layout.pairs, 4096u);
  // The slips s_n the prediction uses: those at the committed state.
  Rates before(layout);
  plain.evaluate(plain.state().view(), plain.time(), before.view());
  // A trial state 40 steps of free flight on, not committed: contacts begin (not yet committed)
  // and end (committed, now apart).
  {
    auto s = plain.state().view();
    for (std::size_t i = 0; i < layout.discs; ++i) {
      s.x()[i] += 40 * kDt * s.vx()[i];
      s.y()[i] += 40 * kDt * s.vy()[i];
    }
  }
  System fused = plain;
  const ContactHistory h0 = plain.history();
  const EnergyLedger l0 = plain.ledger();

  // Plain: the spring prediction and the trapezoid correction written out here, around the
  // kernel's evaluate() and commit().
  Rates plain_rates(layout), fused_rates(layout);
  auto zeta = plain.state().view().zeta();
  for (std::size_t p = 0; p < layout.pairs; ++p) zeta[p] = zeta[p] + c.dt_s * before.view().slip()[p];
  plain.evaluate(plain.state().view(), plain.time(), plain_rates.view());
  for (std::size_t p = 0; p < layout.pairs; ++p)
    zeta[p] = zeta[p] + 0.5 * c.dt_s * (plain_rates.view().slip()[p] - before.view().slip()[p]);
  // ... and a contact that begins in the step: the slip over the time in contact (pair::onset_spring)
  for (std::size_t p = 0; p < layout.pairs; ++p) {
    if (h0.touching[p]) continue;
    const PairKinematics k = plain.kernel().kinematics(plain.state().view(), plain.pairs(), p, plain.time());
    if (!(k.xi_m > 0)) continue;
    pair::Geometry g{};
    g.xi_m = k.xi_m;
    g.vn_m_s = k.vn_m_s;
    g.vs_m_s = k.slip_m_s;
    zeta[p] = pair::onset_spring(g, c.dt_s);
  }
  const CommitReport plain_report = plain.commit(plain.time());
  // Fused: one pass.
  VerletStep step;
  const CommitReport fused_report = step.evaluate_and_commit(fused, c.dt_s, before.view(), fused_rates.view());

  // The state exercises every rule: onsets, separations, sliding contacts, walls, the clamp.
  const ContactHistory& h = plain.history();
  std::size_t onsets = 0, separations = 0, floor_contacts = 0, drum_contacts = 0, clamped = 0;
  for (std::size_t p = 0; p < layout.pairs; ++p) {
    onsets += h.touching[p] && !h0.touching[p];
    separations += !h.touching[p] && h0.touching[p];
    floor_contacts += h.touching[p] && plain.pairs().j[p] == layout.discs;
    drum_contacts += h.touching[p] && plain.pairs().j[p] == layout.discs + 1;
    if (h.touching[p])
      clamped += plain.kernel().kinematics(plain.state().view(), plain.pairs(), p, plain.time()).force_n == 0;
  }
  EXPECT_GT(onsets, 50u);
  EXPECT_GT(separations, 50u);
  EXPECT_GT(floor_contacts, 0u);
  EXPECT_GT(drum_contacts, 5u);
  if (c.end == EndCriterion::force) {
    EXPECT_GT(clamped, 0u);
  }
  EXPECT_GT(plain.ledger().friction_J, l0.friction_J);  // springs were truncated
  EXPECT_NE(plain.ledger().wall_power_W, 0.0);

  // The two paths run the same formulas in the same order, but the compiler contracts a product
  // and a sum into one fused multiply-add differently in the two contexts (e.g. in a drum pair's
  // slip, and in F_n where the fused pass reuses k_n xi for the elastic part), so results that
  // depend on those roundings agree to round-off: measured 3e-23 of the largest rate, 3e-24 of
  // the largest state entry, 5e-16 relative in the powers. What is decided, not rounded, agrees
  // bit for bit: the contact set, the onset speeds and the k_t they fix.
  EXPECT_EQ(plain.history().touching, fused.history().touching);
  EXPECT_EQ(plain.history().impact_speed_m_s, fused.history().impact_speed_m_s);
  EXPECT_EQ(plain.history().k_t, fused.history().k_t);
  EXPECT_EQ(plain.history().inv_k_t, fused.history().inv_k_t);
  EXPECT_EQ(plain_report.contacts, fused_report.contacts);
  constexpr double kRoundOff = 1e-13;  // relative: of the largest entry, or of the quantity
  EXPECT_LE(relative_difference(plain_rates.buffer(), fused_rates.buffer()), kRoundOff);
  EXPECT_LE(relative_difference(plain.state().buffer(), fused.state().buffer()), kRoundOff);
  EXPECT_NEAR(fused_report.max_overlap_fraction, plain_report.max_overlap_fraction, kRoundOff);
  const EnergyLedger &a = plain.ledger(), &b = fused.ledger();
  EXPECT_NEAR(b.damping_power_W, a.damping_power_W, kRoundOff * std::abs(a.damping_power_W));
  EXPECT_NEAR(b.wall_power_W, a.wall_power_W, kRoundOff * std::abs(a.wall_power_W));
  EXPECT_NEAR(b.friction_J, a.friction_J, kRoundOff * std::abs(a.friction_J));
  EXPECT_NEAR(b.damping_J, a.damping_J, kRoundOff * std::abs(a.damping_J));
  EXPECT_NEAR(b.wall_work_J, a.wall_work_J, kRoundOff * std::abs(a.wall_work_J));
}

INSTANTIATE_TEST_SUITE_P(DrumState, PairPasses,
                         ::testing::Values(Case{EndCriterion::overlap, 1, kDt}, Case{EndCriterion::force, 1, kDt},
                                           Case{EndCriterion::overlap, 1, 0.0}, Case{EndCriterion::overlap, 2, kDt},
                                           Case{EndCriterion::force, 2, kDt},
                                           Case{EndCriterion::overlap, 1, kDt, LeverArm::contact_point},
                                           Case{EndCriterion::force, 2, kDt, LeverArm::contact_point}),
                         name);

}  // namespace
}  // namespace drumdem
