// Atomic output files, their failures and their temporaries (see atomic_output.hpp).
#include "src/output/atomic_output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>

#include "src/error.hpp"

namespace drumdem::output {
namespace {

namespace fs = std::filesystem;

// The temporaries alive in this process, readable from a signal handler: fixed slots, each claimed
// with a compare-and-swap, its path written, then marked live (the handler reads live slots only).
constexpr int kSlots = 32;
constexpr std::size_t kPathBytes = 4096;
enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };
struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathBytes];
};
Slot g_slots[kSlots];

int register_temporary(const std::string& path) {
  if (path.size() >= kPathBytes) return -1;
  for (int k = 0; k < kSlots; ++k) {
    int expected = kFree;
    if (!g_slots[k].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_slots[k].path, path.c_str(), path.size() + 1);
    g_slots[k].state.store(kLive, std::memory_order_release);
    return k;
  }
  return -1;  // more than kSlots at once: only remove_stale_temporaries will clean this one up
}

void unregister_temporary(int slot) {
  if (slot >= 0) g_slots[slot].state.store(kFree, std::memory_order_release);
}

bool is_live_temporary(const std::string& path) {
  for (const Slot& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == kLive && path == s.path) return true;
  return false;
}

// Async-signal-safe: unlink and raise only. SA_RESETHAND has put the default action back, and the
// signal raised here is delivered as the handler returns: the process ends by it.
extern "C" void remove_temporaries_and_reraise(int sig) {
  const int saved_errno = errno;
  for (const Slot& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == kLive) ::unlink(s.path);
  errno = saved_errno;
  ::raise(sig);
}

std::string system_reason(int err) { return std::strerror(err); }

// The pid in "NAME.tmp.<pid>", or 0 if the name is not of that shape.
pid_t temporary_owner(const std::string& name) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0) return 0;
  const char* first = name.data() + at + 5;
  const char* last = name.data() + name.size();
  long pid = 0;
  const auto [end, ec] = std::from_chars(first, last, pid);
  if (first == last || ec != std::errc{} || end != last || pid <= 0 || pid > INT_MAX) return 0;
  return static_cast<pid_t>(pid);
}

bool process_is_running(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

}  // namespace

AtomicTarget::AtomicTarget(std::string final_path)
    : final_(std::move(final_path)),
      tmp_(final_ + ".tmp." + std::to_string(::getpid())),
      slot_(register_temporary(tmp_)) {}

AtomicTarget::~AtomicTarget() {
  if (!committed_) std::remove(tmp_.c_str());
  unregister_temporary(slot_);
}

void AtomicTarget::commit() {
  // fsync before the rename, so that after a crash the new name never points at lost data
  const int fd = ::open(tmp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail_output(final_, "opening " + tmp_ + " to sync it: " + system_reason(errno));
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail_output(final_, "syncing " + tmp_ + ": " + system_reason(err));
  }
  ::close(fd);
  if (std::rename(tmp_.c_str(), final_.c_str()) != 0)
    fail_output(final_, "moving " + tmp_ + " into place: " + system_reason(errno));
  committed_ = true;  // the destructor removes the temporary on every path that did not get here
}

void fail_output(const std::string& path, const std::string& reason) {
  throw OutputError("cannot write " + path + " (" + reason + "); the " + fs::path(path).filename().string() +
                    " there before, if any, is left as it was");
}

void write_bytes_atomically(const std::string& path, std::string_view bytes, bool sync_folder) {
  AtomicTarget target(path);
  const std::string& tmp = target.temporary_path();
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_output(path, "creating " + tmp + ": " + system_reason(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? system_reason(errno) : "no bytes written";
      ::close(fd);
      fail_output(path, "writing " + tmp + ": " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail_output(path, "closing " + tmp + ": " + system_reason(errno));
  target.commit();
  if (!sync_folder) return;
  // The rename itself is durable once the folder is synced (best effort: not every file system allows it).
  const std::string dir = fs::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void write_text_atomically(const std::string& path, const std::string& text) { write_bytes_atomically(path, text); }

void remove_temporaries_on_fatal_signals() {
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current {};
    if (::sigaction(sig, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
    struct sigaction sa {};
    sa.sa_handler = remove_temporaries_and_reraise;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    ::sigaction(sig, &sa, nullptr);
  }
}

std::vector<std::string> remove_stale_temporaries(const std::vector<std::string>& folders) {
  std::vector<std::string> removed;
  for (const std::string& folder : folders) {
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const pid_t owner = temporary_owner(it->path().filename().string());
      if (owner == 0 || !it->is_regular_file(ec)) continue;
      const std::string path = it->path().string();
      const bool stale = owner == ::getpid() ? !is_live_temporary(path) : !process_is_running(owner);
      std::error_code rm;
      if (stale && fs::remove(it->path(), rm)) removed.push_back(path);
    }
  }
  return removed;
}

}  // namespace drumdem::output
