// `fewgrasp calibrate`: fits a policy checkpoint's confidence calibration on the held-out
// examples of a dataset's TRAINING split (never a test split) and writes it beside the
// checkpoint, with a reliability diagram and the expected calibration error before and after.
#include <algorithm>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "command.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/progress.h"
#include "fewgrasp/core/score_calibration.h"
#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/evaluation/calibration_fit.h"
#include "fewgrasp/evaluation/task_evaluation.h"

namespace fewgrasp::cli {
namespace {

struct CalibrateOptions {
  std::string dataset, policy, checkpoint, decoder, method = "platt", output = "out/calibration", sidecar;
  int shots = 5, max_tasks = 0, threads = 2, branch = 0;
};

void runCalibrate(const CalibrateOptions& o) {
  const dataset::Dataset ds = dataset::Dataset::open(o.dataset);
  // Held-out training examples only: the test splits must stay unseen by anything fitted.
  if (!ds.hasSplit("train")) throw InputError(o.dataset + ": dataset has no split 'train'");
  const auto& entry = registry().find(plugin::PluginKind::Policy, o.policy);
  plugin::Params pp = plugin::Params::defaults(entry.registration.params);
  pp.set("checkpoint", o.checkpoint);
  pp.set("threads", std::int64_t(o.threads));
  auto policy = registry().create<Policy>(o.policy, pp);
  std::shared_ptr<Decoder> decoder;
  if (!o.decoder.empty()) {
    const auto& de = registry().find(plugin::PluginKind::Decoder, o.decoder);
    decoder = registry().create<Decoder>(o.decoder, plugin::Params::defaults(de.registration.params));
  }
  const auto& tasks = ds.tasks("train");
  const std::size_t n = o.max_tasks > 0 ? std::min<std::size_t>(tasks.size(), std::size_t(o.max_tasks)) : tasks.size();
  std::vector<double> scores;
  std::vector<bool> correct;
  std::ostringstream csv;
  csv << "task,example,score,correct\n";
  Progress progress("calibration", n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = tasks[i];
    const int usable = std::min<int>(o.shots, int(t.support.size()));
    const auto r = evaluation::evaluateTask(*policy, t, usable, ds.camera(), decoder.get());
    for (const auto& e : r.examples) {
      if (std::size_t(o.branch) >= e.predictions.size() || !e.predictions[std::size_t(o.branch)]) continue;
      const double s = std::clamp(e.predictions[std::size_t(o.branch)]->score, 0.0, 1.0);
      const bool ok = std::size_t(o.branch) < e.judgement.branches.size() && e.judgement.branches[std::size_t(o.branch)].correct();
      scores.push_back(s);
      correct.push_back(ok);
      csv << t.id << "," << e.example_id << "," << s << "," << (ok ? 1 : 0) << "\n";
    }
    progress.update(i + 1, t.id);
  }
  progress.finish();
  if (scores.empty()) throw InputError(o.dataset + ": no held-out training example gave a prediction to calibrate on");
  ScoreCalibration c = o.method == "isotonic" ? evaluation::fitIsotonic(scores, correct) : evaluation::fitPlatt(scores, correct);
  std::vector<double> after(scores.size());
  for (std::size_t i = 0; i < scores.size(); ++i) after[i] = c.apply(scores[i]);
  c.ece_before = evaluation::expectedCalibrationError(scores, correct);
  c.ece_after = evaluation::expectedCalibrationError(after, correct);
  c.command = fmt::format("fewgrasp calibrate --dataset {} --policy {} --checkpoint {}{} --method {} --shots {} --branch {}{}",
                          o.dataset, o.policy, o.checkpoint, o.decoder.empty() ? "" : " --decoder " + o.decoder, o.method,
                          o.shots, o.branch, o.max_tasks > 0 ? fmt::format(" --max-tasks {}", o.max_tasks) : "");
  const std::filesystem::path sidecar = o.sidecar.empty() ? calibrationSidecarOf(o.checkpoint) : std::filesystem::path(o.sidecar);
  writeCalibration(sidecar, c);
  const std::filesystem::path out = o.output;
  writePngAtomically(out / "reliability.png", evaluation::reliabilityDiagram(scores, after, correct));
  writeTextAtomically(out / "calibration_scores.csv", csv.str());
  std::size_t right = 0;
  for (bool b : correct) right += b;
  std::cout << fmt::format("{} held-out training examples ({} right): ECE {:.4f} raw, {:.4f} calibrated ({})\n",
                           scores.size(), right, c.ece_before, c.ece_after, o.method)
            << "calibration: " << sidecar.string() << "\n";
  std::cout << "reliability: " << (out / "reliability.png").string() << ", scores: " << (out / "calibration_scores.csv").string()
              << "\n";
}

void addCalibrateCommand(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Fit a policy checkpoint's confidence calibration (Platt scaling or isotonic regression) on the held-out "
      "examples of a dataset's training split, judged with the paper's metric; write it as a YAML file beside the "
      "checkpoint (igml_p.pt -> igml_p.calibration.yaml) with the command that made it, and print the expected "
      "calibration error before and after. Decoders apply it with their `calibration` parameter.");
  cmd->add_option("--dataset", o->dataset, "Dataset folder (its 'train' split is used, never a test split)")
      ->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--policy", o->policy, "Policy plugin (igml_p, igml_pn, grconvnet, ...)")->required();
  cmd->add_option("--checkpoint", o->checkpoint, "The policy's checkpoint")->required()->check(CLI::ExistingFile);
  cmd->add_option("--decoder", o->decoder, "Decoder plugin reading the maps (default: argmax of grasp primitives)");
  cmd->add_option("--method", o->method, "platt or isotonic")->check(CLI::IsMember({"platt", "isotonic"}));
  cmd->add_option("--shots", o->shots, "Support examples adapted on per task")->check(CLI::Range(1, 20));
  cmd->add_option("--branch", o->branch, "Branch whose confidence is calibrated (0 = o1, the one a pick threshold reads)")
      ->check(CLI::Range(0, 15));
  cmd->add_option("--max-tasks", o->max_tasks, "At most this many training tasks (0 = all)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", o->threads, "Torch threads")->check(CLI::Range(1, 64));
  cmd->add_option("--sidecar", o->sidecar, "Where to write the calibration (default: beside the checkpoint)");
  cmd->add_option("--output", o->output, "Folder for reliability.png and calibration_scores.csv");
  cmd->callback([o] { runCalibrate(*o); });
}

}  // namespace

FEWGRASP_COMMAND(45, addCalibrateCommand);

}  // namespace fewgrasp::cli
