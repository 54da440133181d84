#pragma once
// Shared by the kernel's tests: a stirred drum of 3,400 discs (more than the 4,096 pairs from which
// a pass over the pairs is shared among threads), and OpenMP at a given thread count.
#include <omp.h>

#include <cstdint>
#include <random>
#include <vector>

#include "src/force_kernel.hpp"
#include "src/packing.hpp"

namespace drumdem::testing {

// The study's discs and material in a 200 mm drum turning at 150 rpm (wall pairs do work), gravity.
inline KernelSetup stirred_drum_setup() {
  KernelSetup k;
  k.materials = {{"disc", 1e7, 0.3, 2e-6}};
  k.species = {{"small", 1e-3, 1000, 0}, {"big", 1.5e-3, 1000, 0}};
  k.contact.friction_mu = 0.5;
  DrumWall wall;
  wall.radius_m = 0.1;
  wall.omega_rad_s = -15.7;
  k.drums.push_back(wall);
  k.gravity_y_m_s2 = -9.8;
  return k;
}

// 2,400 small and 1,000 big discs packed in the drum above y_min_m (area fraction 0.46 for the
// whole drum), with random velocities of 0.3 m/s rms per component, and spins of spin_rms_rad_s.
struct StirredDrum {
  KernelSetup setup;
  std::vector<Disc> discs;
  std::vector<std::uint32_t> species;
  explicit StirredDrum(KernelSetup s = stirred_drum_setup(), double y_min_m = -0.1, double spin_rms_rad_s = 0)
      : setup(std::move(s)) {
    discs = random_discs_in_circle(setup.species, {2400, 1000}, 0, 0, 0.1, y_min_m, 11, 2e-5);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> v(0.0, 0.3);
    for (Disc& d : discs) {
      d.vx_m_s = v(rng);
      d.vy_m_s = v(rng);
      if (spin_rms_rad_s > 0) d.spin_rad_s = spin_rms_rad_s / 0.3 * v(rng);
      species.push_back(static_cast<std::uint32_t>(d.species));
    }
  }
};

// OpenMP at `threads` threads for the life of the object.
struct Threads {
  int before = omp_get_max_threads();
  explicit Threads(int threads) { omp_set_num_threads(threads); }
  ~Threads() { omp_set_num_threads(before); }
};

}  // namespace drumdem::testing
