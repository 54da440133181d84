#include "src/system.hpp"

#include <algorithm>
#include <utility>

namespace drumdem {

System::System(ForceKernel kernel, const std::vector<Disc>& discs, PairList pairs, double t0_s)
    : kernel_(std::move(kernel)),
      state_(Layout{discs.size(), pairs.size()}),
      pairs_(std::move(pairs)),
      t_s_(t0_s) {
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

CommitReport System::commit(double t_s) {
  t_s_ = t_s;
  ++steps_;
  last_commit_ = kernel_.commit(state_.view(), pairs_, history_, t_s_, ledger_);
  return last_commit_;
}

namespace {

std::uint64_t pair_key(const PairList& l, std::size_t p) {
  return (static_cast<std::uint64_t>(l.i[p]) << 32) | l.j[p];
}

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
    zeta[q] = old_zeta[p];
    h.k_t[q] = history_.k_t[p];
    h.impact_speed_m_s[q] = history_.impact_speed_m_s[p];
    h.touching[q] = history_.touching[p];
  }
  pairs_ = std::move(pairs);
  history_ = std::move(h);
  ++epoch_;
}

}  // namespace drumdem
