// `fewgrasp dataset generate|check|show`: synthetic datasets in the fewgrasp format
// (docs/dataset-format.md), their validation and a contact sheet of labelled examples.
#include <filesystem>
#include <iostream>
#include <optional>

#include "command.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/dataset/check.h"
#include "fewgrasp/dataset/contact_sheet.h"
#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/dataset/generator.h"
#include "fewgrasp/world/world_config.h"

namespace fs = std::filesystem;

namespace fewgrasp::cli {
namespace {

struct GenerateOptions {
  std::string config;
  std::optional<std::uint64_t> seed;
  std::string out;
};

struct CheckOptions {
  std::string dir;
  int max_shown = 200;
};

struct ShowOptions {
  std::string dir;
  std::string split = "train";
  std::vector<std::string> tasks;
  int max_examples = 12;
  int columns = 6;
  int tile = 224;
  bool all_objects = false;
  bool good_grasps = false;
  std::string out = "contact_sheet.png";
};

void runGenerate(const GenerateOptions& o) {
  world::WorldConfig config = world::WorldConfig::load(o.config);
  if (o.seed) config.seed = *o.seed;
  const fs::path out = o.out.empty() ? fs::path("out") / "datasets" / config.name : fs::path(o.out);
  const auto s = dataset::generate(config, out, true);
  std::cout << "dataset '" << config.name << "' (seed " << config.seed << "): " << s.tasks << " tasks, " << s.examples
            << " examples in " << s.seconds << " s (" << (s.seconds > 0 ? s.examples / s.seconds : 0.0)
            << " examples/s) -> " << out.string() << "\n";
  if (s.incomplete_tasks)
    throw Exception(std::to_string(s.incomplete_tasks) + " task(s) are missing examples (see the warnings); "
                    "loosen scenes.* in " + o.config);
}

void runCheck(const CheckOptions& o) {
  const auto r = dataset::check(o.dir, true);
  int shown = 0;
  for (const auto& p : r.problems) {
    if (shown++ >= o.max_shown) break;
    std::cout << p.format() << "\n";
  }
  if (int(r.problems.size()) > o.max_shown)
    std::cout << "... and " << r.problems.size() - std::size_t(o.max_shown) << " more\n";
  if (!r.ok())
    throw InputError(o.dir + ": " + std::to_string(r.problems.size()) + " problem(s) in " + std::to_string(r.tasks) +
                     " tasks, " + std::to_string(r.examples) + " examples");
  std::cout << o.dir << ": ok (" << r.tasks << " tasks, " << r.examples << " examples)\n";
}

void runShow(const ShowOptions& o) {
  const auto d = dataset::Dataset::open(o.dir);
  std::vector<const dataset::Task*> tasks;
  if (o.tasks.empty()) {
    for (const auto& t : d.tasks(o.split)) tasks.push_back(&t);
  } else {
    for (const auto& id : o.tasks) tasks.push_back(&d.task(o.split, id));
  }
  std::vector<dataset::ExampleData> examples;
  for (const auto* t : tasks) {
    for (const auto* list : {&t->support, &t->query}) {
      for (const auto& e : *list) {
        if (int(examples.size()) >= o.max_examples) break;
        examples.push_back(e.load(d.camera()));
        examples.back().id = t->id + "/" + examples.back().id;
      }
    }
    if (int(examples.size()) >= o.max_examples) break;
  }
  dataset::ContactSheetOptions so;
  so.columns = o.columns;
  so.tile_px = o.tile;
  so.all_objects = o.all_objects;
  so.good_grasps = o.good_grasps;
  writePngAtomically(o.out, dataset::contactSheet(examples, so));
  std::cout << o.out << ": " << examples.size() << " examples from " << o.split << "\n";
}

void addDatasetCommand(CLI::App& app, const GlobalOptions&) {
  auto* cmd = app.add_subcommand("dataset", "Generate, check and view instance-grasping datasets");
  cmd->require_subcommand(1);

  auto g = std::make_shared<GenerateOptions>();
  auto* gen = cmd->add_subcommand("generate",
                                  "Render a synthetic dataset from a world config (same seed, byte-identical files)");
  gen->add_option("CONFIG", g->config, "World config YAML, e.g. examples/datasets/default.yaml")->required();
  gen->add_option("--seed", g->seed, "Master seed (overrides the config's seed)");
  gen->add_option("--out", g->out, "Output folder (new or empty; default out/datasets/<name>)");
  gen->callback([g] { runGenerate(*g); });

  auto c = std::make_shared<CheckOptions>();
  auto* chk = cmd->add_subcommand("check",
                                  "Report every problem of a dataset folder (files, sizes, labels, keys); non-zero exit if any");
  chk->add_option("DIR", c->dir, "Dataset folder")->required();
  chk->add_option("--max-shown", c->max_shown, "Print at most this many problems")->check(CLI::PositiveNumber);
  chk->callback([c] { runCheck(*c); });

  auto s = std::make_shared<ShowOptions>();
  auto* show = cmd->add_subcommand("show",
                                   "Write a PNG contact sheet: a circle at each demonstrated point, a line per 4-DoF grasp");
  show->add_option("DIR", s->dir, "Dataset folder")->required();
  show->add_option("--split", s->split, "Split to show (train, test1, test2, noise)");
  show->add_option("--task", s->tasks, "Task id(s) to show (default: tasks in order)");
  show->add_option("--max", s->max_examples, "At most this many examples (support first, then query)")->check(CLI::PositiveNumber);
  show->add_option("--columns", s->columns, "Tiles per row")->check(CLI::PositiveNumber);
  show->add_option("--tile", s->tile, "Tile size in pixels")->check(CLI::Range(32, 2048));
  show->add_flag("--all-objects", s->all_objects, "Also draw the distractors' designated grasps (grey)");
  show->add_flag("--good-grasps", s->good_grasps,
                 "Also draw every object's good grasps (green ticks along the closing direction)");
  show->add_option("--out", s->out, "Output PNG");
  show->callback([s] { runShow(*s); });
}

}  // namespace

FEWGRASP_COMMAND(40, addDatasetCommand);

}  // namespace fewgrasp::cli
