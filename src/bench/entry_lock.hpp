#pragma once
// The lock of one entry of the bench cache (prepared_state.hpp): two drumdem bench of the same
// preparation scene at once (say one per integrator: every integrator is timed from the same
// Verlet-prepared flow) would otherwise run the same preparation in the same folder, and the one
// starting afresh would empty the folder the other writes into. An advisory flock(2) on
// ENTRY.lock beside the entry's folder (not inside it: the folder may be emptied); the second
// call waits, then finds the finished entry. The kernel releases the lock when its holder exits,
// however it ends (a kill included), so a lock is never left behind.
#include <string>

namespace drumdem::bench {

class EntryLock {
 public:
  // Blocks until the lock of entry_dir is held; says so on stderr (unless quiet) if another
  // process holds it. An OutputError if the lock file cannot be created.
  EntryLock(const std::string& entry_dir, bool quiet);
  EntryLock(const EntryLock&) = delete;
  EntryLock& operator=(const EntryLock&) = delete;
  ~EntryLock();

 private:
  int fd_ = -1;
};

}  // namespace drumdem::bench
