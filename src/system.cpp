#include "src/system.hpp"

#include <algorithm>
#include <map>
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

void System::replace_pairs(PairList pairs) {
  // Carry zeta and the history of every pair that is in both lists (pair identity = (i, j)).
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> old;
  for (std::size_t p = 0; p < pairs_.size(); ++p) old[{pairs_.i[p], pairs_.j[p]}] = p;
  const std::vector<double> old_zeta(state_.view().zeta().begin(), state_.view().zeta().end());
  ContactHistory h;
  h.resize(pairs.size());
  state_.resize_pairs(pairs.size());
  auto zeta = state_.view().zeta();
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    zeta[q] = 0;
    auto it = old.find({pairs.i[q], pairs.j[q]});
    if (it == old.end()) continue;
    zeta[q] = old_zeta[it->second];
    h.k_t[q] = history_.k_t[it->second];
    h.impact_speed_m_s[q] = history_.impact_speed_m_s[it->second];
    h.touching[q] = history_.touching[it->second];
  }
  pairs_ = std::move(pairs);
  history_ = std::move(h);
  ++epoch_;
}

}  // namespace drumdem
