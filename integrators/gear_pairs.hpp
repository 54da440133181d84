#pragma once
// The pair part of Gear's method (integrators/gear.hpp): K Nordsieck values of the tangential
// spring zeta per pair, and which pairs move.
//
// A pair is at rest when its K values are all exactly 0: its predictor gives 0 (its zeta, already
// 0, is left as it is), and its corrector only watches for the slip switching on (the onset rule,
// gear.hpp); a commit leaves a zeta of 0 at 0, so nothing else can change it. Most candidate pairs
// of a drum are apart, so the predictor, corrector and history pass run over the list of moving
// pairs only, and a per-pair flag lets the onset scan find a pair at rest in one load. The list
// is rebuilt (ascending) by index() whenever the values are set as a whole; within an epoch an
// onset is appended and a pair that comes to rest is dropped in place, so no step allocates.
#include <cstddef>
#include <span>
#include <vector>

#include "src/system.hpp"

namespace drumdem {

class GearPairs {
 public:
  explicit GearPairs(int values) : values_(values) {}

  // All pairs at rest, values() zeroed for `pairs` pairs; then set values and call index().
  void assign(std::size_t pairs);
  std::size_t pairs() const { return p_; }
  // K blocks of pairs(): zeta's value k at [k * pairs() + q].
  std::vector<double>& values() { return z_; }
  const std::vector<double>& values() const { return z_; }
  // Which pairs move, from the values (after they were set as a whole).
  void index();
  // Follow a neighbour rebuild: new pair q takes the values of old pair old_of_new[q], a new pair
  // starts at rest. False (nothing changed) if the map does not fit these values.
  bool carry(const PairCarry& carry);
  // The Nordsieck step change, value k times ratio^k (Gear 1971).
  void rescale(double ratio);
  // Does the State's zeta still hold what the last step wrote (z0, bitwise)?
  bool in_sync(std::span<const double> zeta) const;

  // One step (K = values): predict the moving pairs into zeta; correct them from the slip at the
  // predicted state (and start the pairs at rest whose slip switched on); after the commit, take its
  // history rules (projection, clearing) into the values and drop the pairs that came to rest.
  template <int K>
  void predict(double* zeta);
  template <int K>
  void correct(const double* slip, double dt, double* zeta);
  template <int K>
  void reflect(const double* zeta);

 private:
  int values_;
  std::size_t p_ = 0;
  std::vector<double> z_;
  std::vector<double> scratch_;  // carry only: the values of the new list
  // Per pair: 1 if at rest (all values 0), else 0; a double, so that the onset scan vectorises with
  // the slips in every build.
  std::vector<double> resting_;
  std::vector<std::size_t> moving_;  // the pairs not at rest; capacity pairs()
};

}  // namespace drumdem
