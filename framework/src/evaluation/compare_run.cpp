#include "fewgrasp/evaluation/compare_run.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include <spdlog/spdlog.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/csv.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/progress.h"
#include "fewgrasp/dataset/check.h"
#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/evaluation/compare_figure.h"
#include "fewgrasp/evaluation/compare_single_object.h"
#include "fewgrasp/evaluation/task_evaluation.h"
#include "fewgrasp/policy/policy.h"

namespace fewgrasp::evaluation {
namespace {

std::string pct(const Count& c) { return c.toString(); }

std::string num(double v, int precision = 3) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

/// The truths of each branch present in the example (targets absent from a scene are skipped
/// by the metric, so they are left out here with their predictions).
std::vector<std::vector<PlanarGrasp>> branchTruths(const dataset::ExampleData& e, int branches) {
  std::vector<std::vector<PlanarGrasp>> out(branches);
  for (int b = 0; b < branches; ++b)
    if (const dataset::ObjectLabel* t = e.target(b))
      for (const dataset::GraspLabel& g : t->target_grasps) out[b].push_back(g.grasp);
  return out;
}

std::vector<PlanarGrasp> everyGrasp(const dataset::ExampleData& e) {
  std::vector<PlanarGrasp> out;
  for (const auto& o : e.objects) {
    for (const auto& g : o.grasps) out.push_back(g.grasp);
    for (const auto& g : o.good_grasps) out.push_back(g.grasp);
  }
  return out;
}

struct Method {
  const ComparedPolicy* spec;
  std::shared_ptr<Policy> policy;
  std::shared_ptr<Decoder> decoder;
  bool needs_support;
};

}  // namespace

std::vector<std::optional<PlanarGrasp>> assignBranches(const std::vector<DecodedGrasp>& grasps, int branches,
                                                       bool instance_aware) {
  std::vector<std::optional<PlanarGrasp>> out(branches);
  if (instance_aware) {
    for (const DecodedGrasp& g : grasps)
      if (g.branch >= 0 && g.branch < branches && !out[g.branch]) out[g.branch] = g.pixel;
  } else {
    for (int b = 0; b < branches && b < int(grasps.size()); ++b) out[b] = grasps[b].pixel;
  }
  return out;
}

std::string summaryMarkdown(const std::vector<ComparedExample>& examples) {
  struct Row {
    Count non_cluttered, all, any;
    double ms = 0;
    int n = 0;
  };
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, Row> rows;
  for (const ComparedExample& e : examples) {
    const auto key = std::make_pair(e.method, e.shots);
    if (!rows.count(key)) order.push_back(key);
    Row& r = rows[key];
    const bool success = e.judgement.success();
    if (e.clutter == dataset::Clutter::NonCluttered && (e.split == "test1" || e.split == "test2"))
      r.non_cluttered.add(success);
    r.all.add(success);
    r.any.add(e.any_object_correct);
    r.ms += e.predict_ms;
    r.n += 1;
  }
  std::ostringstream s;
  s << "| Method | Shots | Instance, non-cluttered (TS1+TS2 N) | Instance, all scenes | Best grasp on any object | ms / image |\n"
    << "|---|---|---|---|---|---|\n";
  for (const auto& key : order) {
    const Row& r = rows[key];
    s << "| " << key.first << " | " << key.second << " | " << pct(r.non_cluttered) << " | " << pct(r.all) << " | "
      << pct(r.any) << " | " << num(r.n ? r.ms / r.n : 0, 1) << " |\n";
  }
  return s.str();
}

std::string resultsCsv(const std::vector<ComparedExample>& examples) {
  std::ostringstream s;
  s << "method,shots,split,task,example,clutter,success,any_object_correct,predict_ms";
  for (int b = 0; b < 2; ++b)
    s << ",o" << b + 1 << "_status,o" << b + 1 << "_position_cells,o" << b + 1 << "_angle_deg,o" << b + 1
      << "_width_cells,o" << b + 1 << "_x,o" << b + 1 << "_y,o" << b + 1 << "_angle,o" << b + 1 << "_width";
  s << ",o1_on,o2_on\n";
  for (const ComparedExample& e : examples) {
    s << csvField(e.method) << "," << csvField(e.shots) << "," << e.split << "," << e.task_id << ","
      << csvField(e.example_id) << "," << dataset::toString(e.clutter) << "," << (e.judgement.success() ? 1 : 0)
      << "," << (e.any_object_correct ? 1 : 0) << "," << num(e.predict_ms, 2);
    for (std::size_t b = 0; b < 2; ++b) {
      if (b < e.judgement.branches.size()) {
        const BranchJudgement& j = e.judgement.branches[b];
        s << "," << csvField(toString(j.status)) << "," << num(j.position_error_cells) << ","
          << num(j.angle_error_deg, 1) << "," << num(j.width_error_cells);
      } else {
        s << ",,,,";
      }
      if (b < e.predictions.size() && e.predictions[b]) {
        const PlanarGrasp& p = *e.predictions[b];
        s << "," << num(p.x, 1) << "," << num(p.y, 1) << "," << num(p.angle_deg, 1) << "," << num(p.width_px, 1);
      } else {
        s << ",,,,";
      }
    }
    for (std::size_t b = 0; b < 2; ++b)
      s << "," << (b < e.landings.size() ? csvField(toString(e.landings[b])) : std::string());
    s << "\n";
  }
  return s.str();
}

std::string singleObjectMarkdown(const std::vector<SingleObjectRow>& rows) {
  std::set<std::string> families;
  for (const auto& r : rows)
    for (const auto& [f, c] : r.by_family) families.insert(f);
  std::ostringstream s;
  s << "| Method | Success | ms / image |";
  for (const auto& f : families) s << " " << f << " |";
  s << "\n|---|---|---|";
  for (std::size_t i = 0; i < families.size(); ++i) s << "---|";
  s << "\n";
  for (const auto& r : rows) {
    s << "| " << r.method << " | " << r.success.toString() << " | " << num(r.predict_ms, 1) << " |";
    for (const auto& f : families) {
      auto it = r.by_family.find(f);
      s << " " << (it == r.by_family.end() ? std::string("–") : std::to_string(it->second.successes) + "/" +
                                                                  std::to_string(it->second.trials))
        << " |";
    }
    s << "\n";
  }
  return s.str();
}

ComparisonResult runComparison(const CompareConfig& config, const plugin::Registry& registry, int max_tasks_override) {
  const dataset::Dataset data = dataset::Dataset::open(config.dataset);
  for (const std::string& split : config.splits)
    if (!data.hasSplit(split))
      throw InputError(config.file.string() + ": splits: dataset '" + config.dataset.string() + "' has no split '" +
                       split + "'");
  const int max_tasks = max_tasks_override > 0 ? max_tasks_override : config.max_tasks;
  // The labels are read through dataset check's validation: corrupt data scores plausibly.
  dataset::CheckOptions check;
  check.splits = config.splits;
  check.max_tasks_per_split = std::size_t(std::max(max_tasks, 0));
  dataset::requireValid(config.dataset, check, "compare");

  std::vector<Method> methods;
  for (const ComparedPolicy& cp : config.policies) {
    Method m{&cp, registry.create<Policy>(cp.policy.plugin, cp.policy.params),
             registry.create<Decoder>(cp.decoder.plugin, cp.decoder.params), false};
    m.needs_support = m.policy->info().needs_support;
    methods.push_back(std::move(m));
  }

  // Rows in a fixed order: each method, then each of its shot counts.
  struct RowSpec {
    Method* method;
    int shots;  // 0 = no support
    std::string shots_label;
  };
  std::vector<RowSpec> row_specs;
  for (Method& m : methods) {
    if (!m.needs_support) row_specs.push_back({&m, 0, "no support"});
    else
      for (int k : config.shots) row_specs.push_back({&m, k, std::to_string(k) + "-shot"});
  }

  ComparisonResult result;
  result.table = SuccessTable(tableColumns(config.splits));

  std::size_t total = 0;
  for (const std::string& split : config.splits) {
    const std::size_t n = data.tasks(split).size();
    total += (max_tasks > 0 ? std::min<std::size_t>(n, std::size_t(max_tasks)) : n) * row_specs.size();
  }
  result.figures_dir = config.output / "figures";
  Progress progress("compare", total);
  std::size_t done = 0;
  for (const std::string& split : config.splits) {
    const auto& tasks = data.tasks(split);
    const std::size_t n = max_tasks > 0 ? std::min<std::size_t>(tasks.size(), std::size_t(max_tasks)) : tasks.size();
    for (std::size_t ti = 0; ti < n; ++ti) {
      const dataset::Task& task = tasks[ti];
      std::vector<dataset::ExampleData> queries;
      for (const dataset::Example& q : task.query) queries.push_back(q.load(data.camera()));
      const int branches = 2;
      TaskFigure fig;
      fig.title = split + "/" + task.id + " (" + dataset::toString(task.clutter) + (task.noise ? ", noise" : "") +
                  ")  query " + (queries.empty() ? std::string("-") : queries.front().id);
      std::map<Method*, FigureRow> fig_rows;  // the largest shot count of each method is shown
      for (const RowSpec& r : row_specs) {
        Policy& policy = *r.method->policy;
        const int shots = std::min<int>(r.shots, int(task.support.size()));
        if (r.shots > 0) {
          const SupportSet support = task.supportSet(shots, data.camera());
          policy.adapt(support);
          if (fig.support.rgb.empty()) {
            fig.support = support.examples.front().image;
            for (const auto& t : support.examples.front().targets)
              fig.demonstrations.push_back(t ? std::optional<PlanarGrasp>(t->grasp) : std::nullopt);
          }
        } else {
          policy.reset();
        }
        for (std::size_t qi = 0; qi < queries.size(); ++qi) {
          const dataset::ExampleData& q = queries[qi];
          const auto t0 = std::chrono::steady_clock::now();
          const GraspMaps maps = policy.predict(q.image);
          const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
          const std::vector<DecodedGrasp> grasps = r.method->decoder->decode(maps, q.image);

          ComparedExample ce;
          ce.method = r.method->spec->label;
          ce.shots = r.shots_label;
          ce.split = split;
          ce.task_id = task.id;
          ce.example_id = q.id;
          ce.clutter = task.clutter;
          ce.predict_ms = ms;
          ce.truths = branchTruths(q, branches);
          const auto predictions = assignBranches(grasps, branches, r.method->needs_support);
          // Judge the branches whose target is in the scene.
          std::vector<std::optional<PlanarGrasp>> judged_p;
          std::vector<std::vector<PlanarGrasp>> judged_t;
          for (int b = 0; b < branches; ++b)
            if (!ce.truths[b].empty()) {
              judged_p.push_back(predictions[b]);
              judged_t.push_back(ce.truths[b]);
            }
          ce.predictions = predictions;
          const double cell = double(q.image.width()) / kMetricGridCells;
          ce.judgement = judgeExample(judged_p, judged_t, cell);
          for (int b = 0; b < branches; ++b) ce.landings.push_back(landingOf(predictions[b], b, q, cell));
          // The single best grasp, whichever branch, against every object's labelled grasps.
          const DecodedGrasp* best = nullptr;
          for (const DecodedGrasp& g : grasps)
            if (!best || g.pixel.score > best->pixel.score) best = &g;
          const std::vector<PlanarGrasp> all = everyGrasp(q);
          if (best && !all.empty())
            ce.any_object_correct = judgeBranch(best->pixel, all, {}, cell).correct();
          result.table.at(ce.method, ce.shots, tableColumn(split, dataset::toString(task.clutter))).add(ce.judgement.success());
          if (qi == 0) {
            FigureRow row;
            row.label = ce.method + (r.shots > 0 ? " " + ce.shots : "");
            row.maps = maps;
            row.predictions = predictions;
            for (int b = 0; b < branches; ++b)
              row.correct.push_back(b < int(judged_p.size()) && ce.judgement.branches.size() > std::size_t(b) &&
                                    ce.judgement.branches[b].correct());
            row.success = ce.judgement.success();
            fig_rows[r.method] = row;  // later (larger) shot counts replace earlier ones
            fig.query = q.image;
            fig.truths = ce.truths;
          }
          result.examples.push_back(std::move(ce));
        }
        progress.update(++done, split + "/" + task.id);
      }
      if (config.figures && !queries.empty()) {
        for (Method& m : methods)
          if (fig_rows.count(&m)) fig.rows.push_back(fig_rows[&m]);
        const auto file = result.figures_dir / (split + "_" + task.id + ".png");
        writePngAtomically(file, renderTaskFigure(fig));
        result.figures.push_back(file);
      }
    }
  }
  progress.finish();

  // Indiscriminate grasping of lone objects, every method unadapted, the same scenes.
  std::ostringstream single_csv;
  if (config.single_object_scenes > 0) {
    const auto scenes = makeSingleObjectScenes(config.dataset, config.single_object_scenes, config.seed,
                                               config.single_object_pool);
    single_csv << "method,scene,object,family,success,x,y,angle,width\n";
    std::size_t n_methods = 0;
    for (const Method& m : methods) n_methods += m.spec->indiscriminate ? 1 : 0;
    Progress sp("compare single-object", scenes.size() * n_methods);
    std::size_t sdone = 0;
    for (Method& m : methods) {
      if (!m.spec->indiscriminate) continue;
      SingleObjectRow row;
      row.method = m.spec->label;
      m.policy->reset();
      double ms = 0;
      for (std::size_t i = 0; i < scenes.size(); ++i) {
        const SingleObjectScene& sc = scenes[i];
        const auto t0 = std::chrono::steady_clock::now();
        const GraspMaps maps = m.policy->predict(sc.image);
        ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const auto grasps = m.decoder->decode(maps, sc.image);
        const DecodedGrasp* best = nullptr;
        for (const DecodedGrasp& g : grasps)
          if (!best || g.pixel.score > best->pixel.score) best = &g;
        const double cell = double(sc.image.width()) / kMetricGridCells;
        const bool ok = best && judgeBranch(best->pixel, sc.grasps, {}, cell).correct();
        row.success.add(ok);
        row.by_family[sc.family].add(ok);
        single_csv << csvField(row.method) << "," << i << "," << sc.object_id << "," << sc.family << "," << (ok ? 1 : 0);
        if (best)
          single_csv << "," << num(best->pixel.x, 1) << "," << num(best->pixel.y, 1) << ","
                     << num(best->pixel.angle_deg, 1) << "," << num(best->pixel.width_px, 1) << "\n";
        else
          single_csv << ",,,,\n";
        sp.update(++sdone, row.method);
      }
      row.predict_ms = scenes.empty() ? 0 : ms / double(scenes.size());
      result.single_object.push_back(row);
    }
    sp.finish();
  }

  std::ostringstream md;
  md << "# " << config.name << "\n\n"
     << "Dataset `" << config.dataset.string() << "` (seed " << data.info().seed << "), compare seed " << config.seed
     << ". Success: both targets within 2 cells (" << num(100.0 * 2 / kMetricGridCells, 1)
     << " % of the image) in position and width and 24 deg in rotation, without confusion.\n\n"
     << "## Instance grasping (layout of Table I)\n\n"
     << result.table.toMarkdown() << "\n"
     << "## Summary (in the spirit of Table II)\n\n"
     << summaryMarkdown(result.examples);
  if (!result.single_object.empty())
    md << "\n## Indiscriminate grasping, single-object scenes (" << config.single_object_pool << " pool, "
       << config.single_object_scenes << " scenes, unadapted policies)\n\n"
       << singleObjectMarkdown(result.single_object);
  result.markdown = md.str();
  result.table_markdown = config.output / "table.md";
  result.table_csv = config.output / "table.csv";
  result.results_csv = config.output / "results.csv";
  writeTextAtomically(result.table_markdown, result.markdown);
  writeTextAtomically(result.table_csv, result.table.toCsv());
  writeTextAtomically(result.results_csv, resultsCsv(result.examples));
  if (!result.single_object.empty()) writeTextAtomically(config.output / "single_object.csv", single_csv.str());
  return result;
}

}  // namespace fewgrasp::evaluation
