// drumdem run: the drum itself.
#include <memory>

#include "src/cli/commands.hpp"
#include "src/drum/drum_run.hpp"
#include "src/drum/scene_io.hpp"

namespace drumdem::cli {

namespace {
struct RunArgs {
  std::string scene_path;
  std::vector<std::string> overrides;
  drum::RunOptions options;
  bool quiet = false;
};
}  // namespace

void add_run(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "run a drum scene (no scene: the built-in S-type scene)");
  sub->add_option("scene", args->scene_path, "scene file (TOML); see docs/scenes.md");
  sub->add_option("--set", args->overrides, "override a scene key, e.g. --set output.rotations=10 (repeatable)");
  sub->add_option("--out", args->options.out_dir, "output folder (default drumdem-out)");
  sub->add_flag("--quiet", args->quiet, "no progress bar");
  sub->callback([args] {
    const drum::Scene scene = drum::load_scene(args->scene_path, args->overrides);
    args->options.progress = !args->quiet;
    drum::run_drum(scene, args->options);
  });
}

}  // namespace drumdem::cli
