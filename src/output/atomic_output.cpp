#include "src/output/atomic_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace drumdem::output {

AtomicTarget::AtomicTarget(std::string final_path)
    : final_(std::move(final_path)), tmp_(final_ + ".tmp." + std::to_string(::getpid())) {}

AtomicTarget::~AtomicTarget() {
  if (!committed_) std::remove(tmp_.c_str());
}

void AtomicTarget::commit() {
  // fsync before the rename, so that after a crash the new name never points at lost data
  const int fd = ::open(tmp_.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    std::remove(tmp_.c_str());
    throw std::runtime_error("cannot sync " + tmp_ + ": " + why);
  }
  ::close(fd);
  if (std::rename(tmp_.c_str(), final_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp_.c_str());
    throw std::runtime_error("cannot move " + tmp_ + " to " + final_ + ": " + why);
  }
  committed_ = true;
}

void write_text_atomically(const std::string& path, const std::string& text) {
  AtomicTarget target(path);
  {
    std::ofstream out(target.temporary_path(), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + target.temporary_path() + ": " + std::strerror(errno));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) throw std::runtime_error("error while writing " + target.temporary_path());
  }
  target.commit();
}

}  // namespace drumdem::output
