#include "src/system.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace drumdem {

System::System(ForceKernel kernel, const std::vector<Disc>& discs, PairList pairs, double t0_s)
    : kernel_(std::move(kernel)), state_(Layout{discs.size(), pairs.size()}), pairs_(std::move(pairs)), t_s_(t0_s) {
  auto v = state_.view();
  for (std::size_t i = 0; i < discs.size(); ++i) {
    v.x()[i] = discs[i].x_m;
    v.y()[i] = discs[i].y_m;
    v.vx()[i] = discs[i].vx_m_s;
    v.vy()[i] = discs[i].vy_m_s;
    v.spin()[i] = discs[i].spin_rad_s;
  }
  history_.resize(pairs_.size());
  last_commit_ = kernel_.commit(state_.view(), pairs_, history_, t_s_, ledger_);  // contacts present at t0
}

void System::evaluate(ConstStateView s, double t_s, RatesView out) const {
  ++evaluations_;
  const int threads = pair_pass_threads(pairs_.size());
  kernel_.evaluate(s, pairs_, history_, t_s, out, threads > 1 ? &shares(threads) : nullptr);
}

double System::evaluate_watching_overlap(ConstStateView s, double t_s, RatesView out) const {
  ++evaluations_;
  const int threads = pair_pass_threads(pairs_.size());
  return kernel_.evaluate_watching_overlap(s, pairs_, history_, t_s, out, threads > 1 ? &shares(threads) : nullptr);
}

PairShares& System::shares(int threads) const {
  if (shares_epoch_ != epoch_ || shares_.threads() != threads) {
    shares_.set(partition_pairs(pairs_, state_.layout().discs, threads), state_.layout().discs);
    shares_epoch_ = epoch_;
  }
  return shares_;
}

CommitReport System::commit(double t_s) {
  t_s_ = t_s;
  ++steps_;
  watch_.max_d2_m2.reset();
  last_commit_ = kernel_.commit(state_.view(), pairs_, history_, t_s_, ledger_);
  return last_commit_;
}

namespace {

std::uint64_t pair_key(const PairList& l, std::size_t p) { return (static_cast<std::uint64_t>(l.i[p]) << 32) | l.j[p]; }

// Indices of l in increasing (i, j), stable. Empty when l is already in order (the NeighbourList
// output), so the common case allocates nothing.
std::vector<std::size_t> order_by_identity(const PairList& l) {
  bool sorted = true;
  for (std::size_t p = 1; p < l.size() && sorted; ++p) sorted = pair_key(l, p - 1) <= pair_key(l, p);
  std::vector<std::size_t> order;
  if (sorted) return order;
  order.resize(l.size());
  for (std::size_t p = 0; p < l.size(); ++p) order[p] = p;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return pair_key(l, a) < pair_key(l, b); });
  return order;
}

}  // namespace

void System::replace_pairs(PairList pairs) {
  // Carry zeta and the history of every pair that is in both lists (pair identity = (i, j)), by a
  // linear merge of the two lists in (i, j) order. Should a list repeat a pair, the new copies all
  // take the history of the last old copy (what the former std::map lookup did).
  const std::vector<std::size_t> old_order = order_by_identity(pairs_), new_order = order_by_identity(pairs);
  auto old_at = [&](std::size_t a) { return old_order.empty() ? a : old_order[a]; };
  auto new_at = [&](std::size_t b) { return new_order.empty() ? b : new_order[b]; };
  const std::vector<double> old_zeta(state_.view().zeta().begin(), state_.view().zeta().end());
  ContactHistory h;
  h.resize(pairs.size());
  state_.resize_pairs(pairs.size());
  auto zeta = state_.view().zeta();
  const std::size_t n_old = pairs_.size();
  carry_.old_of_new.assign(pairs.size(), PairCarry::kNewPair);
  std::size_t a = 0;
  for (std::size_t b = 0; b < pairs.size(); ++b) {
    const std::size_t q = new_at(b);
    const std::uint64_t key = pair_key(pairs, q);
    zeta[q] = 0;
    while (a < n_old && pair_key(pairs_, old_at(a)) < key) ++a;
    if (a == n_old || pair_key(pairs_, old_at(a)) != key) continue;
    std::size_t last = a;
    while (last + 1 < n_old && pair_key(pairs_, old_at(last + 1)) == key) ++last;
    const std::size_t p = old_at(last);
    carry_.old_of_new[q] = p;
    zeta[q] = old_zeta[p];
    h.k_t[q] = history_.k_t[p];
    h.inv_k_t[q] = history_.inv_k_t[p];
    h.impact_speed_m_s[q] = history_.impact_speed_m_s[p];
    h.touching[q] = history_.touching[p];
  }
  pairs_ = std::move(pairs);
  history_ = std::move(h);
  watch_.max_d2_m2.reset();
  carry_.from_epoch = epoch_;
  ++epoch_;
  carry_.to_epoch = epoch_;
}

SystemSnapshot System::snapshot() const {
  SystemSnapshot s;
  s.state = state_;
  s.pairs = pairs_;
  s.history = history_;
  s.ledger = ledger_;
  s.last_commit = last_commit_;
  s.t_s = t_s_;
  s.steps = steps_;
  s.evaluations = evaluations_;
  s.epoch = epoch_;
  s.drums = kernel_.setup().drums;
  s.species = kernel_.discs().species;
  s.carry = carry_;
  return s;
}

void System::reorder_discs(const std::vector<std::uint32_t>& order) {
  const std::size_t n = state_.layout().discs;
  if (order.size() != n) throw std::invalid_argument("System::reorder_discs: the order must name every disc once");
  std::vector<std::uint32_t> new_index(n, static_cast<std::uint32_t>(n));
  for (std::size_t k = 0; k < n; ++k) {
    if (order[k] >= n || new_index[order[k]] != n)
      throw std::invalid_argument("System::reorder_discs: the order must name every disc once");
    new_index[order[k]] = static_cast<std::uint32_t>(k);
  }
  auto v = state_.view();
  std::vector<double> old;
  for (auto block : {v.x(), v.y(), v.vx(), v.vy(), v.spin()}) {
    old.assign(block.begin(), block.end());
    for (std::size_t k = 0; k < n; ++k) block[k] = old[order[k]];
  }
  kernel_.permute_discs(order);
  if (watch_.at_build)  // the positions at the last build follow their discs (the list's too: they are shared)
    for (std::vector<double>* at : {&watch_.at_build->x_m, &watch_.at_build->y_m})
      if (at->size() == n) {
        old = *at;
        for (std::size_t k = 0; k < n; ++k) (*at)[k] = old[order[k]];
      }
  watch_.max_d2_m2.reset();
  auto zeta = v.zeta();
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    std::uint32_t a = new_index[pairs_.i[p]], b = pairs_.j[p] < n ? new_index[pairs_.j[p]] : pairs_.j[p];
    if (pairs_.j[p] < n && a > b) {
      std::swap(a, b);
      zeta[p] = -zeta[p];
    }
    pairs_.i[p] = a;
    pairs_.j[p] = b;
  }
  ++epoch_;
}

void System::rebook_tangential() {
  State state = state_;
  ContactHistory history = history_;
  EnergyLedger fresh;
  kernel_.commit(state.view(), pairs_, history, t_s_, fresh);
  ledger_.tangential_power_W = fresh.tangential_power_W;
  ledger_.tangential_elastic_J = fresh.tangential_elastic_J;
}

void System::restore(const SystemSnapshot& s) {
  const Layout l = s.state.layout();
  auto mismatch = [](const std::string& what) { throw std::invalid_argument("System::restore: " + what); };
  if (l.discs != state_.layout().discs)
    mismatch(std::to_string(l.discs) + " discs in the snapshot, " + std::to_string(state_.layout().discs) +
             " in the System");
  if (s.state.buffer().size() != l.size()) mismatch("state buffer size does not match its layout");
  if (s.pairs.i.size() != l.pairs || s.pairs.j.size() != l.pairs) mismatch("pair list size does not match the layout");
  if (s.history.k_t.size() != l.pairs || s.history.impact_speed_m_s.size() != l.pairs ||
      s.history.touching.size() != l.pairs)
    mismatch("contact history size does not match the layout");
  if (s.drums.size() != kernel_.setup().drums.size()) mismatch("drum count differs");
  const std::size_t partners = l.discs + kernel_.setup().flat_walls.size() + kernel_.setup().drums.size();
  for (std::size_t p = 0; p < l.pairs; ++p)
    if (s.pairs.i[p] >= l.discs || s.pairs.j[p] >= partners || s.pairs.j[p] == s.pairs.i[p])
      mismatch("pair " + std::to_string(p) + " names a disc or wall that does not exist");
  if (!s.species.empty() && s.species != kernel_.discs().species) {
    // the snapshot was taken after a reordering: put the kernel's discs in the same order
    if (s.species.size() != l.discs) mismatch("species list size does not match the disc count");
    std::vector<std::uint32_t> order, next(kernel_.setup().species.size(), 0);
    std::vector<std::vector<std::uint32_t>> of_species(kernel_.setup().species.size());
    for (std::uint32_t i = 0; i < l.discs; ++i) of_species.at(kernel_.discs().species[i]).push_back(i);
    for (std::uint32_t sp : s.species) {
      if (sp >= of_species.size() || next[sp] >= of_species[sp].size()) mismatch("species counts differ");
      order.push_back(of_species[sp][next[sp]++]);
    }
    kernel_.permute_discs(order);  // discs of one species are interchangeable: only species matters
  }
  state_ = s.state;
  pairs_ = s.pairs;
  history_ = s.history;
  history_.derive();  // not part of a snapshot's contract: a checkpoint does not store it
  ledger_ = s.ledger;
  last_commit_ = s.last_commit;
  t_s_ = s.t_s;
  steps_ = s.steps;
  evaluations_ = s.evaluations;
  epoch_ = s.epoch;
  carry_ = s.carry;
  if (carry_.old_of_new.size() != l.pairs) carry_ = PairCarry{};  // not of this pair list: unusable
  shares_epoch_ = ~std::uint64_t{0};                              // the snapshot's epoch may number another pair list
  watch_ = NeighbourWatch{};                                      // the neighbour list's to set again
  for (std::size_t k = 0; k < s.drums.size(); ++k)
    kernel_.set_drum_motion(k, s.drums[k].omega_rad_s, s.drums[k].spin_up_start_s, s.drums[k].spin_up_duration_s);
}

}  // namespace drumdem
