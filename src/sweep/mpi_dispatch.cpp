// Rank 0 hands out point indices on request (tag kRequest -> reply kReply with the index or -1);
// a rank that stops early (a signal) says so with kQuit. Rank 0 answers from its polling loop,
// so a request waits at most one poll period (50 ms) however long rank 0's own points run.
#include "src/sweep/mpi_dispatch.hpp"

#include "src/error.hpp"
#include "src/sweep/child_process.hpp"

#ifdef DRUMDEM_HAVE_MPI
#include <mpi.h>

#include <array>
#include <string>
#include <vector>
#endif

namespace drumdem::sweep {

#ifndef DRUMDEM_HAVE_MPI

bool mpi_available() { return false; }

MpiOutcome run_mpi(const SweepContext&, int) {
  throw InputError(
      "--mpi: this drumdem was built without MPI; allowed: a build configured with MPI found "
      "(Debian: libopenmpi-dev, openmpi-bin), or the local pool (--workers N) or --point K");
}

#else

namespace {

constexpr int kRequest = 1, kReply = 2, kQuit = 3;

// Rank 0: its own points and everyone else's come from one counter.
class RootSource : public PointSource {
 public:
  RootSource(std::size_t n, int workers) : counter_(0, n), active_(workers) {}
  std::optional<std::size_t> next() override { return counter_.next(); }
  void stop() override { counter_.stop(); }
  void tick() override {
    int flag = 0;
    MPI_Status st;
    while (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st) == MPI_SUCCESS && flag) {
      int dummy = 0;
      MPI_Recv(&dummy, 1, MPI_INT, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (st.MPI_TAG == kQuit) {
        --active_;
        continue;
      }
      const std::optional<std::size_t> k = counter_.next();
      const long long reply = k ? static_cast<long long>(*k) : -1;
      MPI_Send(&reply, 1, MPI_LONG_LONG, st.MPI_SOURCE, kReply, MPI_COMM_WORLD);
      if (!k) --active_;
    }
  }
  // After rank 0's own pool: answer until every other rank has been told there is no more.
  void drain() {
    while (active_ > 0) {
      if (SignalLatch::pending()) counter_.stop();
      tick();
      if (active_ > 0) poll_pause();
    }
  }

 private:
  CountingSource counter_;
  int active_;
};

class WorkerSource : public PointSource {
 public:
  std::optional<std::size_t> next() override {
    if (ended_) return std::nullopt;
    const int ask = 0;
    long long reply = -1;
    MPI_Send(&ask, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
    MPI_Recv(&reply, 1, MPI_LONG_LONG, 0, kReply, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (reply < 0) ended_ = true;
    return reply < 0 ? std::nullopt : std::optional<std::size_t>(static_cast<std::size_t>(reply));
  }
  void stop() override {
    if (ended_) return;
    const int quit = 0;
    MPI_Send(&quit, 1, MPI_INT, 0, kQuit, MPI_COMM_WORLD);
    ended_ = true;
  }

 private:
  bool ended_ = false;
};

}  // namespace

bool mpi_available() { return true; }

namespace {

// Every rank's failures into rank 0's MpiOutcome::failures, so that its message names them all (one text a rank,
// lines joined by newlines; a failure's text holds no newline).
void gather_failures(MpiOutcome& out) {
  std::string mine;
  for (const std::string& f : out.local.failures) mine += f + "\n";
  int length = static_cast<int>(mine.size());
  std::vector<int> lengths(out.rank == 0 ? out.ranks : 0), offsets(lengths.size());
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (out.rank == 0) {
    for (std::size_t r = 1; r < lengths.size(); ++r) offsets[r] = offsets[r - 1] + lengths[r - 1];
    all.resize(lengths.empty() ? 0 : static_cast<std::size_t>(offsets.back() + lengths.back()));
  }
  MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  if (out.rank != 0) return;
  for (std::size_t at = 0; at < all.size();) {
    const std::size_t end = all.find('\n', at);
    out.failures.push_back(all.substr(at, end - at));
    at = end + 1;
  }
}

}  // namespace

MpiOutcome run_mpi(const SweepContext& ctx_in, int slots_per_rank) {
  MPI_Init(nullptr, nullptr);
  MpiOutcome out;
  MPI_Comm_rank(MPI_COMM_WORLD, &out.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &out.ranks);
  SweepContext ctx = ctx_in;
  ctx.log_prefix += " [rank " + std::to_string(out.rank) + "]";
  if (out.rank == 0) {
    RootSource source(point_count(*ctx.plan), out.ranks - 1);
    out.local = run_pool(ctx, source, slots_per_rank);
    source.drain();
  } else {
    WorkerSource source;
    out.local = run_pool(ctx, source, slots_per_rank);
    source.stop();  // a rank stopped by a signal before it was told "no more"
  }
  const std::array<unsigned long long, 3> mine{out.local.ran, out.local.skipped, out.local.failures.size()};
  std::array<unsigned long long, 3> sum{};
  MPI_Reduce(mine.data(), sum.data(), 3, MPI_UNSIGNED_LONG_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(&out.local.interrupted_by, &out.interrupted_by, 1, MPI_INT, MPI_MAX, 0, MPI_COMM_WORLD);
  out.ran = sum[0];
  out.skipped = sum[1];
  out.failed = sum[2];
  gather_failures(out);
  MPI_Finalize();
  return out;
}

#endif

}  // namespace drumdem::sweep
