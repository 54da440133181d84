#include "src/sweep/point_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "src/error.hpp"

namespace drumdem::sweep {

namespace fs = std::filesystem;

std::optional<PointLock> PointLock::try_take(const std::string& folder) {
  const fs::path point(folder);
  const fs::path dir = point.parent_path().parent_path() / "locks";
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string path = (dir / (point.filename().string() + ".lock")).string();
  // O_CLOEXEC: the point's child must not hold its siblings' locks past their own runs
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(path + ": cannot make the point's lock file: " + std::strerror(errno));
  int rc;
  do rc = flock(fd, LOCK_EX | LOCK_NB);
  while (rc != 0 && errno == EINTR);
  if (rc == 0) return PointLock(fd);
  const int err = errno;
  if (err == EWOULDBLOCK) {
    close(fd);
    return std::nullopt;
  }
  static bool said = false;  // ENOLCK, EOPNOTSUPP, EINVAL: a file system without locks
  if (!said)
    std::cerr << "drumdem sweep: " << path << ": cannot be locked (" << std::strerror(err)
              << "): points are kept apart by their running records alone\n";
  said = true;
  return PointLock(fd);
}

PointLock& PointLock::operator=(PointLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

PointLock::~PointLock() {
  if (fd_ >= 0) close(fd_);  // closing the last descriptor of the open file drops the flock
}

}  // namespace drumdem::sweep
