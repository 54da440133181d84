#pragma once
// Candidate pairs by a cell list with a Verlet skin (Allen & Tildesley 1987,
// Computer Simulation of Liquids, §5.3.1 Verlet list and §5.3.2 cell (link) list).
//
// A pair is a candidate when its surface gap is below the skin: discs i < j with centre distance
// < r_i + r_j + skin; a disc and a flat wall with distance to the plane < r_i + skin; a disc and a
// drum with R - |x - c| < r_i + skin. The list stays complete while no disc has moved more than
// skin/2 since the build: two discs closing by at most skin together cannot touch unless listed,
// and the walls do not move (a rotating drum turns in place). needs_rebuild() tests exactly that.
//
// The output is sorted by (i, j). A disc's wall pairs follow its disc pairs because wall partners
// are numbered from n (flat walls first, then drums, as in KernelSetup); System::replace_pairs
// relies on the order for its linear merge of old and new pairs.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "src/contacts.hpp"
#include "src/force_kernel.hpp"
#include "src/state.hpp"

namespace drumdem {

class System;

// The positions of the discs at the last neighbour build. Stored once: the neighbour list's,
// shared with its System (NeighbourWatch) by maintain_neighbours.
struct PositionsAtBuild {
  std::vector<double> x_m, y_m;
};

// What an integrator and the neighbour list share between builds (System::neighbour_watch): the
// positions at the last build, and the largest squared displacement from them, which an
// integrator may measure in its own last pass over the discs (Verlet's kick) and note after its
// step, so that maintain_neighbours decides without a pass of its own (docs/performance.md).
struct NeighbourWatch {
  std::shared_ptr<PositionsAtBuild> at_build;  // set by maintain_neighbours
  std::optional<double> max_d2_m2;             // the note [m^2]; the System clears it when it changes the state
  // The positions at the last build when they are of `discs` discs, else nullptr.
  const PositionsAtBuild* reference(std::size_t discs) const {
    return at_build && at_build->x_m.size() == discs && at_build->y_m.size() == discs ? at_build.get() : nullptr;
  }
};

class NeighbourList {
 public:
  // maintain_neighbours renumbers the discs along a space-filling curve every reorder_every_builds
  // builds (0: never), in scenes of at least reorder_min_discs discs (smaller ones fit in cache).
  struct ReorderPolicy {
    std::uint64_t every_builds = 16;
    std::size_t min_discs = 2048;
  };
  explicit NeighbourList(double skin_m) : NeighbourList(skin_m, ReorderPolicy{}) {}
  NeighbourList(double skin_m, ReorderPolicy reorder);
  const ReorderPolicy& reorder_policy() const { return reorder_; }

  // All candidate pairs of the configuration s. Cell arrays are kept between builds and only grow.
  PairList build(ConstStateView s, const DiscProperties& d, const KernelSetup& k);
  // The same, into a caller's list whose capacity is reused.
  void build_into(ConstStateView s, const DiscProperties& d, const KernelSetup& k, PairList& out);

  // True before the first build, when the disc count has changed, or when some disc has moved
  // more than skin/2 from where it was at the last build.
  bool needs_rebuild(ConstStateView s) const;
  // The same decision from the largest squared displacement since the last build, measured elsewhere.
  bool needs_rebuild_for(double max_d2_m2) const { return builds_ == 0 || !(max_d2_m2 <= 0.25 * skin_m_ * skin_m_); }

  std::uint64_t builds() const { return builds_; }
  double skin_m() const { return skin_m_; }
  // Grid of the last build, for reports and benchmarks.
  std::size_t cells_x() const { return cells_x_; }
  std::size_t cells_y() const { return cells_y_; }
  double cell_size_m() const { return cell_m_; }

  // Checkpoints: what decides the next rebuild (positions at the last build, the build count), so
  // that a restored list rebuilds at the same steps as one that never stopped. The cell arrays are
  // scratch, refilled by every build.
  struct Snapshot {
    std::uint64_t builds = 0;
    std::size_t last_pairs = 0;
    std::vector<double> x_at_build, y_at_build;
  };
  Snapshot snapshot() const { return {builds_, last_pairs_, at_build_->x_m, at_build_->y_m}; }
  void restore(const Snapshot& s) {
    builds_ = s.builds;
    last_pairs_ = s.last_pairs;
    at_build_->x_m = s.x_at_build;
    at_build_->y_m = s.y_at_build;
  }

 private:
  double skin_m_;
  ReorderPolicy reorder_;
  std::uint64_t builds_ = 0;
  std::size_t last_pairs_ = 0;  // size of the last list, to reserve the next
  // The positions at the last build (needs_rebuild()), shared with the System; a copy of the list
  // copies them.
  struct Shared {
    std::shared_ptr<PositionsAtBuild> p = std::make_shared<PositionsAtBuild>();
    Shared() = default;
    Shared(const Shared& o) : p(std::make_shared<PositionsAtBuild>(*o.p)) {}
    Shared& operator=(const Shared& o) {
      if (this != &o) p = std::make_shared<PositionsAtBuild>(*o.p);
      return *this;
    }
    Shared(Shared&&) noexcept = default;
    Shared& operator=(Shared&&) noexcept = default;
    PositionsAtBuild* operator->() const { return p.get(); }
  } at_build_;
  // Cell list as a counting sort: discs of cell c are sorted_[cell_start_[c] .. cell_start_[c+1]),
  // in increasing disc index.
  std::size_t cells_x_ = 0, cells_y_ = 0;
  double cell_m_ = 0;
  std::vector<std::uint32_t> cell_of_disc_, cell_start_, sorted_;
  std::vector<std::uint32_t> partners_;  // scratch: the partners j > i of one disc
  // Scenes of at least this many discs are listed by all OpenMP threads, a share of the discs each.
  static constexpr std::size_t kParallelBuildDiscs = 2048;
  std::vector<PairList> pieces_;                              // per-thread lists, concatenated in order
  std::vector<std::vector<std::uint32_t>> scratch_partners_;  // per-thread partners_
  friend void maintain_neighbours(System&, NeighbourList&);
};

// Rebuild the pair list of sys when nl says so (and on its first use); zeta and the contact history
// of the pairs that persist follow them (System::replace_pairs). Call once per accepted step.
void maintain_neighbours(System& sys, NeighbourList& nl);

}  // namespace drumdem
