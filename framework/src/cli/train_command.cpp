// `fewgrasp train CONFIG`: meta-train a policy that implements TrainablePolicy.
//
//     seed: 1
//     output: ../../build/train/igml_p      # relative to this file; --output overrides
//     policy:   { plugin: igml_p, params: { backbone: compact } }
//     training: { dataset: ../../build/datasets/default, steps: 3000 }
//
// The CLI never links torch: the policy plugin does the training behind the interface.
#include <cstdlib>
#include <iostream>

#include <spdlog/spdlog.h>

#include "command.h"
#include "local_workers.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/progress.h"
#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/policy/policy.h"
#include "fewgrasp/policy/trainable.h"

namespace fewgrasp::cli {
namespace {

struct TrainOptions {
  std::string config;
  std::string output;
  bool resume = false;
  bool allow_changes = false;
  int threads = 1;
  std::size_t max_steps = 0;
  bool check_only = false;
  int nproc = 1;
  double dist_timeout_s = 300;
  std::string dist_backend = "auto";
};

/// RANK of this process when it is a worker of a multi-process run, else 0.
int workerRank() {
  const char* rank = std::getenv("RANK");
  return rank && *rank ? std::atoi(rank) : 0;
}

void runTrain(const TrainOptions& o) {
  if (o.nproc > 1 && std::getenv("WORLD_SIZE"))
    throw InputError("--nproc " + std::to_string(o.nproc) + " with WORLD_SIZE = " + std::getenv("WORLD_SIZE") +
                     " already set: this process is a worker of a launched run; start it without --nproc");
  // Workers other than rank 0 say only what goes wrong: rank 0 reports for the run.
  if (workerRank() > 0 && spdlog::get_level() < spdlog::level::warn) spdlog::set_level(spdlog::level::warn);
  YamlConfig cfg = YamlConfig::load(o.config);
  const YAML::Node& root = cfg.root();
  if (!root.IsMap()) {
    cfg.problem(root, "", "a training file must be a YAML map with keys seed, output, policy, training");
    cfg.throwIfProblems();
  }
  cfg.checkKeys(root, "", {"seed", "output", "policy", "training"});
  plugin::ParamSchema top;
  top.integer("seed", 1, "seed of initialisation and task sampling").atLeast(0);
  top.path("output", std::string(""), "folder for checkpoints and loss curves");
  YAML::Node top_node(YAML::NodeType::Map);
  if (root["seed"]) top_node["seed"] = root["seed"];
  if (root["output"]) top_node["output"] = root["output"];
  const plugin::Params top_params = cfg.readParams(top, top_node, "");

  const YAML::Node policy = root["policy"];
  if (!policy || !policy.IsMap()) {
    cfg.problem(policy ? policy : root, "policy", "expected a map { plugin: NAME, params: {...} }");
    cfg.throwIfProblems();
  }
  cfg.checkKeys(policy, "policy", {"plugin", "params"});
  if (!policy["plugin"]) {
    cfg.problem(policy, "policy.plugin", "missing; expected the name of a policy plugin");
    cfg.throwIfProblems();
  }
  const std::string name = policy["plugin"].as<std::string>();
  const plugin::PluginEntry* entry = nullptr;
  try {
    entry = &registry().find(plugin::PluginKind::Policy, name);
  } catch (const plugin::PluginError& e) {
    cfg.problem(policy["plugin"], "policy.plugin", e.what());
    cfg.throwIfProblems();
  }
  const plugin::Params params = cfg.readParams(entry->registration.params, policy["params"], "policy.params");
  cfg.throwIfProblems();
  auto instance = registry().create<Policy>(name, params);
  auto* trainable = dynamic_cast<TrainablePolicy*>(instance.get());
  if (!trainable)
    throw InputError(o.config + ": policy '" + name + "' cannot be trained by fewgrasp train (it is not a TrainablePolicy)");
  TrainingRequest request;
  request.params = cfg.readParams(trainable->trainingSchema(), root["training"], "training");
  cfg.throwIfProblems();
  request.config_file = std::filesystem::absolute(o.config);
  request.config_text = readTextFile(o.config);
  request.seed = std::uint64_t(top_params.get<std::int64_t>("seed"));
  request.output_dir = o.output.empty() ? top_params.path("output") : std::filesystem::path(o.output);
  if (request.output_dir.empty())
    throw InputError(o.config + ": no output folder: set 'output' in the file or pass --output");
  request.threads = o.threads;
  request.resume = o.resume;
  request.allow_changes = o.allow_changes;
  request.max_steps = o.max_steps;
  request.distributed_timeout_s = o.dist_timeout_s;
  request.distributed_backend = o.dist_backend;
  if (o.check_only) {
    std::cout << o.config << ": valid training configuration for '" << name << "'\n";
    return;
  }
  if (o.nproc > 1) {
    // Checked once here, then the same command line runs as each worker.
    instance.reset();
    if (const int rc = runLocalWorkers(o.nproc, withoutOption(ownCommandLine(), "--nproc")); rc != 0)
      throw std::runtime_error("training with " + std::to_string(o.nproc) + " workers failed (the first failure is above)");
    return;
  }
  const TrainingSummary s = trainable->train(request);
  if (workerRank() > 0) return;
  std::cout << "trained '" << name << "' in " << formatDuration(s.seconds) << ": " << s.message << "\n"
            << "checkpoint: " << s.final_checkpoint.string() << "\n"
            << "loss curve: " << s.loss_csv.string() << ", " << s.loss_png.string() << "\n";
}

void addTrainCommand(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<TrainOptions>();
  auto* cmd = app.add_subcommand(
      "train",
      "Meta-train a policy from a YAML file (keys: seed, output, policy {plugin, params}, training {...}); "
      "'fewgrasp plugins show NAME' lists the policy parameters, the training keys are validated against the "
      "policy's training schema. Shows progress with losses and ETA, writes last.pt (resumable), final.pt, "
      "loss.csv and loss.png into the output folder.");
  cmd->add_option("CONFIG", o->config, "Training file (.yaml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--output", o->output, "Output folder (overrides the file's 'output')");
  cmd->add_flag("--resume", o->resume, "Continue from OUTPUT/last.pt if it exists");
  cmd->add_flag("--allow-changes", o->allow_changes,
                "With --resume: continue even if a setting that decides the weights (learning rate, steps, "
                "seed, ...) differs from last.pt's; without it such a resume is refused, naming each change");
  cmd->add_option("--threads", o->threads, "Torch threads (1 while other heavy jobs run)")->check(CLI::Range(1, 64));
  cmd->add_option("--max-steps", o->max_steps, "Stop after this many steps in this run (smoke tests); 0 = as configured");
  cmd->add_flag("--check", o->check_only, "Validate the file and exit");
  cmd->add_option("--nproc", o->nproc,
                  "Start this many local worker processes (data-parallel: each takes a share of every meta-batch's "
                  "tasks, or of every GR-ConvNet batch's images; rank 0 writes). Other launchers (torchrun, Slurm, mpirun) set RANK, WORLD_SIZE, MASTER_ADDR, "
                  "MASTER_PORT (or FEWGRASP_STORE_FILE) instead")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--dist-timeout", o->dist_timeout_s,
                  "Seconds a worker waits for the others (rendezvous, each gradient sum) before it stops with an error")
      ->check(CLI::Range(1.0, 86400.0));
  cmd->add_option("--dist-backend", o->dist_backend,
                  "How the workers sum their gradients: gloo (CPU, any device through host memory), nccl (GPU to "
                  "GPU; only in a build against a CUDA libtorch with NCCL), or auto: nccl when the policy's device is "
                  "cuda and NCCL is built in, else gloo")
      ->check(CLI::IsMember({"auto", "gloo", "nccl"}));
  cmd->callback([o] { runTrain(*o); });
}

}  // namespace

FEWGRASP_COMMAND(30, addTrainCommand);
}  // namespace fewgrasp::cli
