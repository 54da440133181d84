#pragma once
// The whole text of a file the user named (a scene, a plan, a case file, a checkpoint, a run's
// outputs), or an InputError in the one shape "KIND PATH: what is wrong; allowed: ALLOWED".
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "src/error.hpp"

namespace drumdem {

inline std::string read_input_file(const std::string& path, const std::string& kind, const std::string& allowed) {
  const std::string where = kind + " " + path + ": ";
  // An ifstream opens a folder on Linux and reads nothing: it would pass for an empty file.
  if (std::error_code ec; std::filesystem::is_directory(path, ec))
    throw InputError(where + "is a folder, not a " + kind + "; allowed: " + allowed);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where + "cannot be read (" + std::strerror(errno) + "); allowed: " + allowed);
  // istream::read reports a failed read (EIO) as badbit; `os << in.rdbuf()` would lose it
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (!in) break;
  }
  if (in.bad()) throw InputError(where + "could not be read to its end; allowed: " + allowed);
  return text;
}

}  // namespace drumdem
