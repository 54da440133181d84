// The inputs the fuzzers found trouble with (fuzz/regressions/<target>/, docs/reliability.md), fed to
// the normal readers: each must now be refused with a clean InputError (or read, where the input is
// valid), never crash or throw anything else. The seed corpora (fuzz/corpus/) are read too, so that
// the harnesses' input formats stay in step with the readers.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "fuzz/checkpoint_input.hpp"
#include "src/drum/checkpoint.hpp"
#include "src/drum/scene_io.hpp"
#include "src/error.hpp"
#include "tests/process_helpers.hpp"
#include "tests/test_helpers.hpp"
#include "verification/collision_case.hpp"

namespace drumdem {
namespace {

namespace fs = std::filesystem;
const fs::path fuzz_dir = fs::path(DRUMDEM_TEST_DATA).parent_path().parent_path() / "fuzz";

std::vector<fs::path> inputs(const std::string& kind, const std::string& target) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fuzz_dir / kind / target, ec))
    if (e.is_regular_file()) out.push_back(e.path());
  return out;
}

// What the harness does with an input (fuzz/fuzz_*.cpp), minus its sanitizers: the only outcomes
// allowed are a result and an InputError.
void read_scene_input(const std::string& bytes) {
  std::vector<std::string> parts(1);
  for (const char c : bytes) {
    if (c == 0) parts.emplace_back();
    else parts.back() += c;
  }
  const std::string path = testing::fresh_dir("drumdem_test_fuzz", "scene") + "/scene.toml";
  testing::spit(path, parts.front());
  const drum::Scene s = drum::load_scene(path, std::vector<std::string>(parts.begin() + 1, parts.end()));
  EXPECT_EQ(drum::to_toml(drum::parse_scene(drum::to_toml(s), "round trip")), drum::to_toml(s));
}
void read_cases_input(const std::string& bytes) { verification::parse_cases(bytes, "fuzz input"); }
void read_checkpoint_input(const std::string& bytes) {
  drum::decode_checkpoint(fuzz::checkpoint_bytes(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                          "fuzz input");
}

template <class Read>
void expect_clean(const std::string& kind, const std::string& target, Read read, bool must_exist) {
  const std::vector<fs::path> files = inputs(kind, target);
  if (must_exist) {
    EXPECT_FALSE(files.empty()) << fuzz_dir / kind / target;
  }
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    try {
      read(testing::slurp(f.string()));
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()), "");
    }
  }
}

// Found by fuzz_scene (fuzz/regressions/fuzz_scene/toml_array_printer_small_float): the message
// of a value of the wrong type, or of an unknown key, printed an array with toml++, whose printer
// (3.3) converts log10(|x|) < -1 to an unsigned integer (undefined behaviour) for floats below 0.1.
// Arrays are now described element by element.
TEST(FuzzRegressions, AnArrayOfSmallFloatsInAMessageIsDescribedElementByElement) {
  std::string msg = testing::input_error([] { drum::parse_scene("[drum]\ndiameter_m = [0.05, 0.001]\n", "s.toml"); });
  EXPECT_NE(msg.find("drum.diameter_m = [0.05, 0.001]: "), std::string::npos) << msg;
  msg = testing::input_error([] { drum::parse_scene("[[time_stspecies]]\nx = 0.001\n", "s.toml"); });
  EXPECT_NE(msg.find("time_stspecies = [(a table)]: unknown key"), std::string::npos) << msg;
}

TEST(FuzzRegressions, SceneInputsAreReadOrRefusedCleanly) {
  expect_clean("regressions", "fuzz_scene", read_scene_input, false);
}
TEST(FuzzRegressions, CaseInputsAreReadOrRefusedCleanly) {
  expect_clean("regressions", "fuzz_cases", read_cases_input, false);
}
TEST(FuzzRegressions, CheckpointInputsAreReadOrRefusedCleanly) {
  expect_clean("regressions", "fuzz_checkpoint", read_checkpoint_input, false);
}
TEST(FuzzRegressions, TheSeedCorporaAreReadOrRefusedCleanly) {
  expect_clean("corpus", "fuzz_scene", read_scene_input, true);
  expect_clean("corpus", "fuzz_cases", read_cases_input, true);
  expect_clean("corpus", "fuzz_checkpoint", read_checkpoint_input, true);
}

}  // namespace
}  // namespace drumdem
