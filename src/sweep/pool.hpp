#pragma once
// The pool: runs points as child processes, `slots` at a time, taking point indices from a
// PointSource (a counter for the local pool, rank 0 of an MPI job for the other ranks). A point
// whose folder holds summary.json of its scene is skipped, one with a checkpoint is resumed
// (`run --resume`, with the point's scene: a larger output.rotations extends the run), any other
// starts. On SIGINT, SIGTERM or SIGHUP the pool passes the signal to its children, takes no new
// point, and waits for the children to write their checkpoints and stop.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "src/sweep/plan.hpp"

namespace drumdem::sweep {

struct SweepContext {
  const Plan* plan = nullptr;
  std::string out_dir;                       // OUT: the points go in OUT/points
  std::string executable;                    // the drumdem that runs each point
  int threads_per_point = 1;                 // `run --threads`
  std::string log_prefix = "drumdem sweep";  // start of the progress lines on stderr
  std::vector<std::string> scenes;           // each point's resolved scene (check_points)
};

// Where a pool gets its next point.
class PointSource {
 public:
  virtual ~PointSource() = default;
  // The next point index, or nothing when there is none left for this pool.
  virtual std::optional<std::size_t> next() = 0;
  // Called once when the pool stops early (a signal), before it waits for its children.
  virtual void stop() {}
  // Called on every turn of the polling loop (an MPI rank 0 serves the other ranks here).
  virtual void tick() {}
};

// Points 0, 1, ..., n-1 in order, or one point alone (--point K).
class CountingSource : public PointSource {
 public:
  CountingSource(std::size_t first, std::size_t end) : next_(first), end_(end) {}
  std::optional<std::size_t> next() override {
    if (next_ >= end_) return std::nullopt;
    return next_++;
  }
  void stop() override { next_ = end_; }

 private:
  std::size_t next_, end_;
};

struct PoolResult {
  std::size_t ran = 0, skipped = 0;   // points run to their end in this call; found finished before
  std::vector<std::string> failures;  // "point K (folder): status, exit code N"
  int interrupted_by = 0;             // the signal that stopped the pool early, or 0
};

// Runs the points the source hands out until it has none left (or a signal stops the pool).
// Needs a SignalLatch alive (child_process.hpp).
PoolResult run_pool(const SweepContext& ctx, PointSource& source, int slots);

}  // namespace drumdem::sweep
