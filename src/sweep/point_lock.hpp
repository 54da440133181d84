#pragma once
// The lock that makes one process at a time run a sweep point: an flock(2) on OUT/locks/<point>.lock
// (beside the points, since a fresh start empties the point's folder), held by the sweep process
// that started the point for as long as its run lives. Two sweeps started together on one --out
// (a pool and a --point K of a queue, two pools) would otherwise both find the point unstarted and
// both run it: the second start would clear the first one's outputs, or two resumes append to one
// timeseries.csv. The kernel drops the lock when its holder dies, so no lock outlives a crash; a
// run whose sweep was killed with -9 is still found by its running record (point_record.hpp).
#include <optional>
#include <string>

namespace drumdem::sweep {

class PointLock {
 public:
  // The lock of the point whose folder is `folder` (OUT/points/NAME), if no other process holds
  // it. Where the file system cannot lock (some network file systems), a lock that always succeeds,
  // said once on stderr. OutputError if the lock file cannot be made.
  static std::optional<PointLock> try_take(const std::string& folder);
  PointLock(PointLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  PointLock& operator=(PointLock&& other) noexcept;
  PointLock(const PointLock&) = delete;
  PointLock& operator=(const PointLock&) = delete;
  ~PointLock();

 private:
  explicit PointLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace drumdem::sweep
