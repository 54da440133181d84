// The inputs the fuzzers found trouble with (fuzz/regressions/<target>/, docs/reliability.md), fed to
// the normal readers: each must now be refused with a clean InputError (or read, where the input is
// valid), never crash or throw anything else. The seed corpora (fuzz/corpus/) are read too, so that
// the harnesses' input formats stay in step with the readers.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "fuzz/checkpoint_input.hpp"
#include "fuzz/checkpoint_resume.hpp"
#include "src/drum/checkpoint.hpp"
#include "src/drum/scene_io.hpp"
#include "src/drum/toml_guard.hpp"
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
    if (c == 0)
      parts.emplace_back();
    else
      parts.back() += c;
  }
  const std::string path = testing::fresh_dir("drumdem_test_fuzz", "scene") + "/scene.toml";
  testing::spit(path, parts.front());
  const drum::Scene s = drum::load_scene(path, std::vector<std::string>(parts.begin() + 1, parts.end()));
  EXPECT_EQ(drum::to_toml(drum::parse_scene(drum::to_toml(s), "round trip")), drum::to_toml(s));
}
void read_cases_input(const std::string& bytes) { verification::parse_cases(bytes, "fuzz input"); }
void read_checkpoint_input(const std::string& bytes) {
  fuzz::resume_from(drum::decode_checkpoint(
      fuzz::checkpoint_bytes(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), "fuzz input"));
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

// Found by fuzz_scene (fuzz/regressions/fuzz_scene/toml_non_ascii_whitespace_check, "name = \u00a71)"):
// toml++ 3.3 tests a non-ASCII character met where whitespace may stand with a switch that reaches
// TOML_UNREACHABLE (undefined behaviour) for most code points. Such a character outside strings and
// comments (where TOML allows ASCII only) is now refused before toml++ sees it, naming where.
TEST(FuzzRegressions, ANonAsciiCharacterOutsideStringsIsRefusedBeforeTomlSeesIt) {
  std::string msg = testing::input_error([] { drum::parse_scene("name = \u00a71)\n", "s.toml"); });
  EXPECT_NE(msg.find("s.toml line 1, column 8: not valid TOML: U+00A7 outside a string or a comment"),
            std::string::npos)
      << msg;
  msg = testing::input_error([] { drum::parse_scene("[drum]\ndiameter_m = 0.2\u00d7\n", "s.toml"); });
  EXPECT_NE(msg.find("line 2, column 17: not valid TOML: U+00D7"), std::string::npos) << msg;
  // In strings and comments anything goes; a --set bare word with one is a string, as before.
  EXPECT_EQ(drum::parse_scene("name = \"\u00b5-drum\" # \u00a7 11\n", "s.toml").name, "\u00b5-drum");
  const std::string path = testing::fresh_dir("drumdem_test_fuzz", "non_ascii") + "/s.toml";
  testing::spit(path, "name = 'x'\n");
  EXPECT_EQ(drum::load_scene(path, {"name=\u00b5-drum"}).name, "\u00b5-drum");
}

TEST(FuzzRegressions, TheNonAsciiScanSkipsEveryKindOfStringAndComment) {
  using drum::non_ascii_outside_strings;
  for (const char* ok : {"a = \"\u00e9\\\"\u00e9\"", "a = '\u00e9'", "a = \"\"\"\n\u00e9\"\n\"\"\"",
                         "a = \'\'\'\u00e9\n\'\'\'", "# \u00e9", "\"\u00e9\" = 1"})
    EXPECT_FALSE(non_ascii_outside_strings(ok)) << ok;
  const auto bad = non_ascii_outside_strings("a = \"\"\"x\ny\"\"\"\nb = \u00e9");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->line, 3u);
  EXPECT_EQ(bad->column, 5u);
  EXPECT_EQ(bad->code_point, "U+00E9");
  EXPECT_EQ(non_ascii_outside_strings("a = \"x\ny = \u00e9")->line, 2u);  // an unclosed string ends with its line
}

// Found by fuzz_cases (fuzz/regressions/fuzz_cases/number_overflow_1e505): nlohmann::json throws
// out_of_range, not parse_error, for a number beyond a double; it ended drumdem with exit 1 and the
// library's message. Also a description that is not a string (a type_error from json::value).
TEST(FuzzRegressions, ACaseFileNumberBeyondADoubleIsAnInputError) {
  std::string msg = testing::input_error([] { verification::parse_cases("{\"cases\": [1e505]}", "c.json"); });
  EXPECT_NE(msg.find("c.json = (not JSON): the file must be JSON: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("number overflow"), std::string::npos) << msg;
  std::string text = testing::slurp(testing::data_path("public_cases.json"));
  const std::size_t at = text.find("\"description\": ");  // P1's, the first
  text.replace(at, text.find('\n', at) - at, "\"description\": 5,");
  msg = testing::input_error([&] { verification::parse_cases(text, "c.json"); });
  EXPECT_NE(msg.find("cases[0] (P1).description = 5: must be a string"), std::string::npos) << msg;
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

// The scene corpus starts the mutator from every shipped scene as it is now: a scene added or
// changed (a new key, a new step) without its corpus copy fails here.
TEST(FuzzRegressions, TheSceneCorpusHoldsEveryShippedSceneAsShipped) {
  std::size_t scenes = 0;
  for (const auto& e : fs::directory_iterator(DRUMDEM_SCENES)) {
    if (e.path().extension() != ".toml") continue;
    ++scenes;
    const fs::path copy = fuzz_dir / "corpus" / "fuzz_scene" / e.path().filename();
    ASSERT_TRUE(fs::is_regular_file(copy)) << copy << " missing: cp " << e.path() << " " << copy;
    EXPECT_EQ(testing::slurp(copy.string()), testing::slurp(e.path().string()))
        << copy << " differs from " << e.path() << ": copy it again";
  }
  EXPECT_GE(scenes, 6u);  // the five study scenes, the literal reading and small_test
}

}  // namespace
}  // namespace drumdem
