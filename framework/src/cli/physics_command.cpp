// `fewgrasp physics agree`: the hand-written grasp outcome model against MuJoCo on grasps drawn
// in arranged scenes, as a confusion matrix by failure cause (physics/agreement.h).
#include <chrono>
#include <iostream>

#include <fmt/format.h>

#include "command.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/physics/agreement.h"
#include "fewgrasp/physics/mujoco_grasp.h"

namespace fewgrasp::cli {
namespace {

struct AgreeOptions {
  physics::TrialDrawOptions draw;
  int condim = physics::ContactSettings{}.condim;
  double grip_force_n = execution::GripperModel{}.grip_force_n;
  std::string out;
  std::string grasps_csv;
};

void addPhysicsCommand(CLI::App& app, const GlobalOptions&) {
  auto* cmd = app.add_subcommand("physics", "Grasp physics backends (the hand-written outcome model, MuJoCo)");
  cmd->require_subcommand(1);
  auto opts = std::make_shared<AgreeOptions>();
  auto* agree = cmd->add_subcommand(
      "agree",
      "Draw grasps in arranged N / C / D scenes (around designated grasps with policy-like errors, and at random "
      "points), evaluate each with the hand-written model and with MuJoCo, print the confusion matrix by failure "
      "cause (docs/physics.md)");
  agree->add_option("--scenes", opts->draw.scenes, "Arranged scenes (N, C, D in turn)")->check(CLI::Range(1, 100000));
  agree->add_option("--grasps", opts->draw.grasps_per_scene, "Grasps per scene")->check(CLI::Range(1, 10000));
  agree->add_option("--seed", opts->draw.seed, "Seed of the scenes and grasps");
  agree->add_option("--condim", opts->condim, "MuJoCo contact dimensionality (3: sliding friction, 4: and torsional)")
      ->check(CLI::IsMember({1, 3, 4, 6}));
  agree->add_option("--grip-force", opts->grip_force_n, "Squeezing force of each pad (N)")->check(CLI::Range(1.0, 1000.0));
  agree->add_option("--out", opts->out, "Also write the matrix (Markdown) to this file");
  agree->add_option("--grasps-csv", opts->grasps_csv,
                    "Also write every grasp (scene, object, part, profile, tip height, both verdicts and reasons) "
                    "as CSV to this file");
  agree->callback([opts] {
    const auto t0 = std::chrono::steady_clock::now();
    const auto scenes = physics::drawTrialScenes(opts->draw);
    execution::RuleGraspEvaluator rules;
    physics::ContactSettings contact;
    contact.condim = opts->condim;
    physics::MujocoGraspEvaluator mujoco(contact);
    execution::GripperModel gripper;
    gripper.grip_force_n = opts->grip_force_n;
    std::string csv = physics::verdictsCsvHeader();
    const auto m = physics::compareEvaluators(
        scenes, gripper, rules, mujoco,
        [&](int done) {
          if (done % 10 == 0 || done == int(scenes.size()))
            std::cerr << fmt::format("\r{}/{} scenes", done, scenes.size()) << std::flush;
        },
        [&](const physics::GraspVerdicts& v) {
          if (!opts->grasps_csv.empty()) csv += physics::verdictsCsvRow(v);
        });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string text =
        fmt::format("Agreement (rows: rules, columns: MuJoCo condim {}, grip force {} N), {} scenes, seed {}\n\n{}",
                    opts->condim, opts->grip_force_n, scenes.size(), opts->draw.seed, m.markdown());
    std::cerr << "\n";
    std::cout << text << fmt::format("{:.0f} s\n", seconds);
    if (!opts->out.empty()) writeTextAtomically(opts->out, text);
    if (!opts->grasps_csv.empty()) writeTextAtomically(opts->grasps_csv, csv);
  });
}

}  // namespace

FEWGRASP_COMMAND(75, addPhysicsCommand);

}  // namespace fewgrasp::cli
