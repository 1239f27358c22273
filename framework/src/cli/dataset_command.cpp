// `fewgrasp dataset generate|import|check|show`: synthetic or imported datasets in the fewgrasp format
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
#include "fewgrasp/dataset/import.h"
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

struct ImportCliOptions {
  std::string format, source, out, name;
  double test_fraction = 0.2, validation_fraction = 0.1, depth_unit_m = 1.0;
  std::uint64_t seed = 0;
  std::optional<double> fx, fy, cx, cy;
  std::string depth = "perfect";
};

void runImport(const ImportCliOptions& c) {
  dataset::ImportOptions o;
  if (!dataset::parseImportFormat(c.format, o.format))
    throw UsageError("--format " + c.format + "; expected cornell or jacquard");
  o.name = c.name;
  o.test_fraction = c.test_fraction;
  o.validation_fraction = c.validation_fraction;
  o.seed = c.seed;
  o.fx = c.fx;
  o.fy = c.fy;
  o.cx = c.cx;
  o.cy = c.cy;
  o.jacquard_stereo_depth = c.depth == "stereo";
  o.depth_unit_m = c.depth_unit_m;
  const auto s = dataset::importDataset(c.source, c.out, o);
  std::cout << c.source << " (" << c.format << "): " << s.describe() << " -> " << c.out << "\n";
}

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
  auto* cmd = app.add_subcommand("dataset", "Generate, import, check and view instance-grasping datasets");
  cmd->require_subcommand(1);

  auto g = std::make_shared<GenerateOptions>();
  auto* gen = cmd->add_subcommand("generate",
                                  "Render a synthetic dataset from a world config (same seed, byte-identical files)");
  gen->add_option("CONFIG", g->config, "World config YAML, e.g. examples/datasets/default.yaml")->required();
  gen->add_option("--seed", g->seed, "Master seed (overrides the config's seed)");
  gen->add_option("--out", g->out, "Output folder (new or empty; default out/datasets/<name>)");
  gen->callback([g] { runGenerate(*g); });

  auto im = std::make_shared<ImportCliOptions>();
  auto* imp = cmd->add_subcommand("import",
                                  "Convert the Cornell or Jacquard grasp data set into the fewgrasp format "
                                  "(docs/dataset-format.md, \"Importing Cornell and Jacquard\")");
  imp->add_option("--format", im->format, "Layout of SRC: cornell or jacquard")->required()->check(CLI::IsMember({"cornell", "jacquard"}));
  imp->add_option("SRC", im->source, "The data set's root folder (Cornell's 01..10 folders, Jacquard's object folders)")->required();
  imp->add_option("--out", im->out, "Output folder (new or empty; written beside it and renamed when checked)")->required();
  imp->add_option("--name", im->name, "Dataset name (default: SRC's folder name)");
  imp->add_option("--test-fraction", im->test_fraction, "Share of objects whose scenes form test1 (pool test)")->check(CLI::Range(0.0, 0.99));
  imp->add_option("--validation-fraction", im->validation_fraction,
                  "Share of the other objects held out in train (GR-ConvNet's validation)")->check(CLI::Range(0.0, 0.99));
  imp->add_option("--seed", im->seed, "Seed of the object split");
  imp->add_option("--fx", im->fx, "Focal length in px (default: Cornell 525, the Kinect v1's nominal; Jacquard the image width)")->check(CLI::PositiveNumber);
  imp->add_option("--fy", im->fy, "Focal length in px along v (default: fx)")->check(CLI::PositiveNumber);
  imp->add_option("--cx", im->cx, "Principal point u in px (default: the image centre)");
  imp->add_option("--cy", im->cy, "Principal point v in px (default: the image centre)");
  imp->add_option("--depth", im->depth, "Jacquard: which depth TIFF, perfect or stereo")->check(CLI::IsMember({"perfect", "stereo"}));
  imp->add_option("--depth-unit", im->depth_unit_m, "Metres per unit of a depth TIFF's values")->check(CLI::PositiveNumber);
  imp->callback([im] { runImport(*im); });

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
