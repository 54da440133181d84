#pragma once
// A pseudo-terminal for the tests of what drumdem writes when stderr is a terminal (the live
// progress bar, --quiet): stderr goes to the terminal's slave side in raw mode (no "\n" -> "\r\n"),
// and everything written is read back from its master side.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <string>

namespace drumdem::testing {

// A pseudo-terminal pair: master (read here) and slave (the program's stderr), raw.
class PseudoTerminal {
 public:
  PseudoTerminal() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    EXPECT_GE(master_, 0);
    EXPECT_EQ(::grantpt(master_), 0);
    EXPECT_EQ(::unlockpt(master_), 0);
    slave_ = ::open(::ptsname(master_), O_RDWR | O_NOCTTY);
    EXPECT_GE(slave_, 0);
    termios t{};
    EXPECT_EQ(::tcgetattr(slave_, &t), 0);
    ::cfmakeraw(&t);
    EXPECT_EQ(::tcsetattr(slave_, TCSANOW, &t), 0);
  }
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
  ~PseudoTerminal() {
    close_slave();
    if (master_ >= 0) ::close(master_);
  }

  int slave() const { return slave_; }
  void close_slave() {
    if (slave_ >= 0) ::close(slave_);
    slave_ = -1;
  }

  // Everything written to the slave side, once every copy of it is closed (then read() ends with EIO).
  std::string read_all() {
    close_slave();
    std::string out;
    char buf[4096];
    for (;;) {
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n > 0) {
        out.append(buf, static_cast<std::size_t>(n));
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else {
        return out;
      }
    }
  }

 private:
  int master_ = -1, slave_ = -1;
};

// Whether this machine gives pseudo-terminals (a container without devpts does not): the tests
// that need one skip, saying so, rather than fail on the host.
inline bool pseudo_terminals_available() {
  const int fd = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}
#define DRUMDEM_REQUIRE_PSEUDO_TERMINAL() \
  if (!drumdem::testing::pseudo_terminals_available()) GTEST_SKIP() << "no pseudo-terminal (/dev/ptmx) here"

// Runs `command` (sh -c) with stderr on a pseudo-terminal (stdout to /dev/null); its exit status
// and its stderr. The master side is read while it runs, so the terminal's buffer never fills.
struct TerminalRun {
  int status = -1;
  std::string err;
};
inline TerminalRun run_on_terminal(const std::string& command) {
  PseudoTerminal pty;
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(pty.slave(), 2);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  TerminalRun r;
  r.err = pty.read_all();  // until the child (and its children) closed the terminal
  int st = 0;
  EXPECT_EQ(::waitpid(pid, &st, 0), pid);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// What `write` (a function writing to stderr in this process) writes while stderr is a terminal.
template <class Write>
std::string stderr_on_terminal(Write write) {
  PseudoTerminal pty;
  std::fflush(stderr);
  const int saved = ::dup(2);
  ::dup2(pty.slave(), 2);
  write();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  return pty.read_all();
}

}  // namespace drumdem::testing
