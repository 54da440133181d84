// libFuzzer target: the scene reader with `--set` overrides (src/drum/scene_io.hpp), the way
// `drumdem run SCENE --set k=v ...` uses it (load_scene). The input is the scene file's text, then,
// after each NUL byte, one override "key=value". A Scene or an InputError is the only allowed
// outcome; a crash, a sanitizer report, a hang or any other exception is a finding. A scene that
// is read is also written out (to_toml) and read back: it must give the same text again, since a
// resumed run compares the two (docs/checkpoint.md). docs/reliability.md: how to run it.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "src/drum/scene_io.hpp"
#include "src/error.hpp"

namespace {

// The scene "file": an in-memory file, named by its /proc/self/fd path (no disk traffic).
const std::string& scratch_path() {
  static const std::string path = [] {
    const int fd = ::memfd_create("drumdem_fuzz_scene", 0);
    if (fd < 0) std::abort();
    return "/proc/self/fd/" + std::to_string(fd);
  }();
  return path;
}

void write_scratch(const std::string& text) {
  std::FILE* f = std::fopen(scratch_path().c_str(), "wb");
  if (!f) std::abort();
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> parts(1);
  for (std::size_t k = 0; k < size; ++k) {
    if (data[k] == 0)
      parts.emplace_back();
    else
      parts.back() += static_cast<char>(data[k]);
  }
  write_scratch(parts.front());
  const std::vector<std::string> overrides(parts.begin() + 1, parts.end());
  drumdem::drum::Scene scene;
  try {
    scene = drumdem::drum::load_scene(scratch_path(), overrides);
  } catch (const drumdem::InputError&) {
    return 0;  // refused with a message: what bad input should get
  }
  const std::string once = drumdem::drum::to_toml(scene);
  const std::string twice = drumdem::drum::to_toml(drumdem::drum::parse_scene(once, "the resolved scene"));
  if (once != twice) {
    std::fprintf(stderr, "resolved scene does not read back to itself:\n%s\n----\n%s\n", once.c_str(), twice.c_str());
    std::abort();
  }
  return 0;
}
