// The build's identity (src/build_info.hpp): `drumdem --version` prints it, every summary.json
// records it, and cmake/build_info.cmake names the commit a build is made from, with its local
// changes, or "unknown" outside a git checkout.
#include "src/build_info.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "src/drum/drum_run.hpp"
#include "src/drum/scene_io.hpp"

namespace {

namespace fs = std::filesystem;

// The standard output of a shell command, and its exit status.
std::pair<std::string, int> shell(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  char buf[512];
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  const int st = p ? pclose(p) : -1;
  return {out, WIFEXITED(st) ? WEXITSTATUS(st) : -1};
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(BuildInfo, VersionFlagPrintsTheBuild) {
  const auto [out, status] = shell(std::string(DRUMDEM_EXE) + " --version");
  EXPECT_EQ(status, 0);
  EXPECT_EQ(out, drumdem::build_description() + "\n");
  const drumdem::BuildInfo& b = drumdem::build_info();
  EXPECT_NE(out.find("drumdem " + b.version + " (commit " + b.commit), std::string::npos) << out;
  EXPECT_FALSE(b.commit.empty());
  EXPECT_FALSE(b.compiler.empty());
}

TEST(BuildInfo, EverySummaryNamesTheBuildThatWroteIt) {
  const drumdem::drum::Scene scene = drumdem::drum::load_scene(
      std::string(DRUMDEM_SCENES) + "/small_test.toml",
      {"drum.diameter_m=0.03", "output.rotations=0.05", "fill.settle_max_s=0.02", "drum.spin_up_s=0.02",
       "output.summary_last_rotations=0.05", "output.sample_every_rotations=0.05"});
  drumdem::drum::RunOptions opt;
  opt.out_dir = ::testing::TempDir() + "build_info_run";
  opt.progress = false;
  fs::remove_all(opt.out_dir);
  drumdem::drum::run_drum(scene, opt);
  const nlohmann::json summary = nlohmann::json::parse(read(fs::path(opt.out_dir) / "summary.json"));
  EXPECT_EQ(summary["drumdem"], drumdem::build_json()) << summary["drumdem"].dump();
  EXPECT_EQ(summary["drumdem"]["commit"], drumdem::build_info().commit);
}

// The script on a throw-away repository: a clean checkout names HEAD, a changed tracked file marks
// it, an untracked file does not (not part of the build's sources), and a tree inside another
// repository, or in none, is "unknown".
TEST(BuildInfo, TheScriptNamesTheCommitAndLocalChanges) {
  if (shell("git --version >/dev/null 2>&1").second != 0) GTEST_SKIP() << "git is not installed";
  const fs::path dir = fs::path(::testing::TempDir()) / "build_info_repo", header = dir.parent_path() / "commit.hpp";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string git = "git -C " + dir.string() + " -c user.name=t -c user.email=t@t ";
  std::ofstream(dir / "a.txt") << "one\n";
  ASSERT_EQ(shell(git + "init -q && " + git + "add a.txt && " + git + "commit -qm one").second, 0);
  const std::string head = shell(git + "rev-parse --short=12 HEAD").first.substr(0, 12);
  const std::string script = std::string(CMAKE_COMMAND) + " -DSRC=" + dir.string() + " -DOUT=" + header.string() +
                             " -P " + DRUMDEM_SOURCE_DIR + "/cmake/build_info.cmake";
  auto made = [&] {
    EXPECT_EQ(shell(script).second, 0);
    return read(header);
  };
  std::ofstream(dir / "untracked.txt") << "x\n";
  std::string h = made();
  EXPECT_NE(h.find("#define DRUMDEM_GIT_COMMIT \"" + head + "\""), std::string::npos) << h;
  EXPECT_NE(h.find("#define DRUMDEM_GIT_DIRTY false"), std::string::npos) << h;
  std::ofstream(dir / "a.txt") << "two\n";
  h = made();
  EXPECT_NE(h.find("#define DRUMDEM_GIT_DIRTY true"), std::string::npos) << h;
  // a tree inside another repository (a tarball unpacked in a checkout) is not that repository's commit
  fs::create_directories(dir / "unpacked");
  const std::string inner = std::string(CMAKE_COMMAND) + " -DSRC=" + (dir / "unpacked").string() +
                            " -DOUT=" + header.string() + " -P " + DRUMDEM_SOURCE_DIR + "/cmake/build_info.cmake";
  EXPECT_EQ(shell(inner).second, 0);
  h = read(header);
  EXPECT_NE(h.find("#define DRUMDEM_GIT_COMMIT \"unknown\""), std::string::npos) << h;
  fs::remove_all(dir / ".git");
  h = made();
  EXPECT_NE(h.find("#define DRUMDEM_GIT_COMMIT \"unknown\""), std::string::npos) << h;
}

}  // namespace
