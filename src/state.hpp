#pragma once
// The integrated variables of a scene in one flat buffer, so that a general ODE integrator
// (ARKODE, Boost.Odeint) can wrap it without copies: the contact history zeta is state too.
// Layout: [x | y | vx | vy | spin | zeta], n discs and p candidate pairs; zeta is the tangential
// spring of each pair of the pair list (0 while the pair is apart). Only p changes, at rebuilds.
// The time derivative uses the same layout: [vx | vy | ax | ay | alpha | slip].
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

namespace drumdem {

struct Layout {
  std::size_t discs = 0, pairs = 0;
  std::size_t size() const { return 5 * discs + pairs; }
  bool operator==(const Layout&) const = default;
};

// A view over a flat buffer with the state layout; const-ness follows T.
template <class T>
struct StateView {
  Layout layout;
  T* data = nullptr;
  std::span<T> x() const { return {data, layout.discs}; }
  std::span<T> y() const { return {data + layout.discs, layout.discs}; }
  std::span<T> vx() const { return {data + 2 * layout.discs, layout.discs}; }
  std::span<T> vy() const { return {data + 3 * layout.discs, layout.discs}; }
  std::span<T> spin() const { return {data + 4 * layout.discs, layout.discs}; }
  std::span<T> zeta() const { return {data + 5 * layout.discs, layout.pairs}; }
  std::span<T> all() const { return {data, layout.size()}; }
  operator StateView<const T>() const  // NOLINT(google-explicit-constructor): views convert to const
      requires(!std::is_const_v<T>) {
    return {layout, data};
  }
};
using ConstStateView = StateView<const double>;
using MutableStateView = StateView<double>;

// The force kernel's output, a view over [ax | ay | alpha | slip] (the tail of a derivative buffer).
struct RatesView {
  Layout layout;
  double* data = nullptr;
  std::span<double> ax() const { return {data, layout.discs}; }
  std::span<double> ay() const { return {data + layout.discs, layout.discs}; }
  std::span<double> alpha() const { return {data + 2 * layout.discs, layout.discs}; }
  std::span<double> slip() const { return {data + 3 * layout.discs, layout.pairs}; }
  static std::size_t size(const Layout& l) { return 3 * l.discs + l.pairs; }
};

// Owning flat buffer.
class State {
 public:
  State() = default;
  explicit State(Layout l) : layout_(l), data_(l.size(), 0.0) {}
  const Layout& layout() const { return layout_; }
  MutableStateView view() { return {layout_, data_.data()}; }
  ConstStateView view() const { return {layout_, data_.data()}; }
  // Pairs sit at the end of the buffer, so a new pair count keeps every disc variable in place.
  void resize_pairs(std::size_t pairs) {
    layout_.pairs = pairs;
    data_.resize(layout_.size(), 0.0);
  }
  std::vector<double>& buffer() { return data_; }
  const std::vector<double>& buffer() const { return data_; }

 private:
  Layout layout_;
  std::vector<double> data_;
};

// Owning rates buffer.
class Rates {
 public:
  explicit Rates(Layout l = {}) : layout_(l), data_(RatesView::size(l), 0.0) {}
  void resize(Layout l) {
    layout_ = l;
    data_.assign(RatesView::size(l), 0.0);
  }
  RatesView view() { return {layout_, data_.data()}; }
  const Layout& layout() const { return layout_; }
  // The raw buffer, for an integrator saving its cached rates to a checkpoint.
  std::vector<double>& buffer() { return data_; }
  const std::vector<double>& buffer() const { return data_; }

 private:
  Layout layout_;
  std::vector<double> data_;
};

}  // namespace drumdem
