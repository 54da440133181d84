// The lock of one entry of the bench cache (entry_lock.hpp).
#include "src/bench/entry_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "src/error.hpp"

namespace drumdem::bench {

EntryLock::EntryLock(const std::string& entry_dir, bool quiet) {
  const std::string path = entry_dir + ".lock";
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(entry_dir).parent_path(), ec);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw OutputError("drumdem bench: cannot create the cache lock " + path + " (" + std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  if (!quiet) std::cerr << "drumdem bench: waiting for another drumdem bench preparing " << entry_dir << "\n";
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    throw OutputError("drumdem bench: cannot lock " + path + " (" + reason + ")");
  }
}

EntryLock::~EntryLock() { ::close(fd_); }  // releases the lock

}  // namespace drumdem::bench
