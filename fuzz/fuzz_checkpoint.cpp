// libFuzzer target: the checkpoint reader (src/drum/checkpoint.hpp), and what `drumdem run
// --resume` does with a checkpoint it has read (fuzz/checkpoint_resume.hpp). The input is turned
// into checkpoint bytes by checkpoint_input.hpp (with or without a matching checksum). An
// InputError, or a checkpoint refused as run_drum refuses one, is the only allowed failure; a
// crash, a sanitizer report, a hang or any other exception is a finding. docs/reliability.md: how
// to run it.
#include <cstdint>

#include "fuzz/checkpoint_input.hpp"
#include "fuzz/checkpoint_resume.hpp"
#include "src/drum/checkpoint.hpp"
#include "src/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    drumdem::fuzz::resume_from(
        drumdem::drum::decode_checkpoint(drumdem::fuzz::checkpoint_bytes(data, size), "fuzz input"));
  } catch (const drumdem::InputError&) {
  }
  return 0;
}
