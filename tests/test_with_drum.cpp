// The count of discs moving with the drum (Observables::with_drum, docs/scenes.md "Discs moving
// with the drum") on constructed states: discs turning rigidly with the wall count, a disc at rest
// in a turning drum does not, a drum at rest counts none, the spin-up is judged against the wall's
// current rate, and the threshold sits where it is said to.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "src/drum/observables.hpp"
#include "tests/kernel_scenes.hpp"

namespace drumdem::drum {
namespace {

constexpr double kOmega = -15.7;  // rad/s, clockwise (stirred_drum_setup's wall)

// Discs on a ring of radius 0.09 m about the drum centre (cx, cy), far apart (no contacts), each
// moving with the rigid rotation at `omega` times (1 + slip) plus `extra` along x.
std::vector<Disc> ring(double cx, double cy, double omega, double slip = 0, double extra_m_s = 0) {
  std::vector<Disc> discs;
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * M_PI * k / 12, rx = 0.09 * std::cos(a), ry = 0.09 * std::sin(a);
    const double w = omega * (1 + slip);
    discs.push_back(Disc{cx + rx, cy + ry, -w * ry + extra_m_s, w * rx, 0, static_cast<std::size_t>(k % 2)});
  }
  return discs;
}

System drum_system(KernelSetup setup, const std::vector<Disc>& discs, double t_s = 0) {
  std::vector<std::uint32_t> species;
  for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  return System(ForceKernel(std::move(setup), species), discs, PairList{}, t_s);
}

// An off-centre drum, so that r - c (not r) is what the wall's rotation is taken about.
KernelSetup off_centre(double omega_rad_s, double spin_up_s = 0) {
  KernelSetup k = testing::stirred_drum_setup();
  k.drums[0].cx_m = 0.3;
  k.drums[0].cy_m = -0.2;
  k.drums[0].omega_rad_s = omega_rad_s;
  k.drums[0].spin_up_duration_s = spin_up_s;
  return k;
}

TEST(WithDrum, DiscsTurningRigidlyWithTheWallCount) {
  const System sys = drum_system(off_centre(kOmega), ring(0.3, -0.2, kOmega));
  const Observables o = observe(sys, 1.0);
  ASSERT_TRUE(o.with_drum.has_value());
  EXPECT_EQ(*o.with_drum, 12u);
}

TEST(WithDrum, DiscsAtRestInATurningDrumDoNot) {
  const System sys = drum_system(off_centre(kOmega), ring(0.3, -0.2, 0.0));
  EXPECT_EQ(observe(sys, 1.0).with_drum, 0u);
  // nor do discs turning the other way
  EXPECT_EQ(observe(drum_system(off_centre(kOmega), ring(0.3, -0.2, -kOmega)), 1.0).with_drum, 0u);
}

TEST(WithDrum, ADrumAtRestCountsNone) {
  // discs at rest in a drum at rest: their velocity is the wall's, but nothing moves
  EXPECT_EQ(observe(drum_system(off_centre(0.0), ring(0.3, -0.2, 0.0)), 0.0).with_drum, 0u);
  EXPECT_FALSE(moves_with_drum(off_centre(0.0).drums[0], 1.0, 0.39, -0.2, 0.0, 0.0));
}

// The wall ramps from rest over 0.5 s: at t = 0.25 s it turns at half its rate, and the discs that
// turn with it then count, those at the full rate do not.
TEST(WithDrum, TheSpinUpIsJudgedAgainstTheWallsCurrentRate) {
  const KernelSetup k = off_centre(kOmega, 0.5);
  EXPECT_EQ(observe(drum_system(k, ring(0.3, -0.2, 0.5 * kOmega), 0.25), 0.0).with_drum, 12u);
  EXPECT_EQ(observe(drum_system(k, ring(0.3, -0.2, kOmega), 0.25), 0.0).with_drum, 0u);
}

// At r = 0.09 m of R = 0.1 m an orbital slip s differs from the wall's motion by |s| 0.9 of the wall
// speed: a slip of 0.5 % (0.45 %) counts, the 1 % of a flowing ring at 150 rpm (0.9 %) does not; a
// difference of 0.4 % of the wall speed along x counts, 0.6 % does not.
TEST(WithDrum, TheThresholdIsTheStatedFractionOfTheWallSpeed) {
  ASSERT_EQ(with_drum_speed_fraction, 0.005);
  const KernelSetup k = off_centre(kOmega);
  const double wall_speed = std::abs(kOmega) * 0.1;
  EXPECT_EQ(observe(drum_system(k, ring(0.3, -0.2, kOmega, -0.005)), 1.0).with_drum, 12u);
  EXPECT_EQ(observe(drum_system(k, ring(0.3, -0.2, kOmega, -0.01)), 1.0).with_drum, 0u);
  EXPECT_EQ(observe(drum_system(k, ring(0.3, -0.2, kOmega, 0, 0.004 * wall_speed)), 1.0).with_drum, 12u);
  EXPECT_EQ(observe(drum_system(k, ring(0.3, -0.2, kOmega, 0, 0.006 * wall_speed)), 1.0).with_drum, 0u);
}

// The column sits beside free_flight; a sample without the count (from a checkpoint older than
// format 6) writes nan there.
TEST(WithDrum, TimeseriesColumnBesideFreeFlight) {
  std::ostringstream header;
  write_csv_header(header, {"big", "small"});
  EXPECT_NE(header.str().find(",free_flight,with_drum,contacts,"), std::string::npos) << header.str();
  Observables o;
  o.species.resize(2);
  o.free_flight = 7;
  o.contacts = 9;
  o.with_drum = 5;
  std::ostringstream row;
  write_csv_row(row, o);
  EXPECT_NE(row.str().find(",7,5,9,"), std::string::npos) << row.str();
  o.with_drum.reset();
  std::ostringstream old;
  write_csv_row(old, o);
  EXPECT_NE(old.str().find(",7,nan,9,"), std::string::npos) << old.str();
}

}  // namespace
}  // namespace drumdem::drum
