#pragma once
#include <string>

namespace drumdem {
// Writes text to path atomically: a temporary file beside it, fsync, rename. A reader sees the
// old file or the new one, never a part; on failure the old file is untouched.
void write_file_atomically(const std::string& path, const std::string& text);
}  // namespace drumdem
