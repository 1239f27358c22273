#include "fewgrasp/dataset/generator.h"

#include <chrono>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/progress.h"
#include "fewgrasp/core/staged_folder.h"
#include "format.h"

namespace fs = std::filesystem;

namespace fewgrasp::dataset {
namespace {

GraspLabel toLabel(const world::ImageGrasp& g) {
  GraspLabel l;
  l.grasp = g.grasp;
  l.part = g.part;
  l.point = g.point;
  l.second_point_px = g.second_point_px;
  return l;
}

void writePng(const fs::path& path, const cv::Mat& image, int compression) {
  writeFileAtomically(path, [&](const fs::path& tmp) {
    if (!cv::imwrite(tmp.string(), image, {cv::IMWRITE_PNG_COMPRESSION, compression}))
      throw Exception("cannot write PNG " + path.string());
  });
}

}  // namespace

ExampleData toExampleData(const world::RenderedExample& ex, execution::GoodGraspCache* good) {
  ExampleData d;
  d.id = ex.id;
  d.clutter = ex.clutter;
  d.noise = ex.noise;
  d.image = ex.render.image;
  if (ex.own_camera) d.robot_from_camera = ex.render.image.camera.robotFromCamera();
  for (const auto& o : ex.objects) {
    ObjectLabel l;
    l.object_id = o.object_id;
    l.family = o.family;
    l.branch = o.branch;
    l.instance = int(o.scene_index + 1);
    for (const auto& g : o.grasps) l.grasps.push_back(toLabel(g));
    for (const auto& g : o.target_grasps) l.target_grasps.push_back(toLabel(g));
    if (good)
      for (const auto& g : world::shownGrasps(ex.scene, o.scene_index, good->of(*ex.scene.objects[o.scene_index].model),
                                              ex.render.image.camera, ex.render.instances, ex.render.image.depth))
        l.good_grasps.push_back(toLabel(g));
    l.mask = ex.render.instances == l.instance;
    l.visible_fraction = o.visible_fraction;
    d.objects.push_back(std::move(l));
  }
  return d;
}

Example writeExample(const ExampleData& e, const fs::path& folder, const std::string& stem, int compression) {
  e.image.validate();
  Example files = detail::exampleFiles(folder, "", "", stem);
  files.id = stem;  // the writer knows no split or task
  cv::Mat bgr;
  cv::cvtColor(e.image.rgb, bgr, cv::COLOR_RGB2BGR);
  writePng(files.rgb, bgr, compression);
  cv::Mat mm;
  e.image.depth.convertTo(mm, CV_16UC1, 1.0 / detail::kDepthUnitM);
  writePng(files.depth, mm, compression);
  cv::Mat inst(e.image.rgb.size(), CV_8UC1, cv::Scalar(0));
  for (const auto& o : e.objects) {
    if (o.instance < 1 || o.instance > 255)
      throw UsageError("writeExample: object '" + o.object_id + "' has instance " + std::to_string(o.instance) + "; expected 1..255");
    if (!o.mask.empty()) inst.setTo(o.instance, o.mask);
  }
  writePng(files.instances, inst, compression);
  writeTextAtomically(files.label, detail::labelYaml(e));
  if (const std::string good = detail::goodGraspsCsv(e); !good.empty()) writeTextAtomically(files.good_grasps, good);
  return files;
}

GenerationSummary generate(const world::WorldConfig& config, const fs::path& final_out, bool progress) {
  const auto start = std::chrono::steady_clock::now();
  StagedFolder::requireReplaceable(final_out, StagedFolder::Replace::OnlyEmpty);
  const world::WorldPlan plan = world::WorldPlan::make(config);
  const world::Renderer renderer(config.camera);
  // Written under a temporary name and renamed when complete: a killed generation leaves no
  // folder at `final_out` that check could call clean or that a regeneration would refuse.
  StagedFolder staged(final_out, StagedFolder::Replace::OnlyEmpty);
  const fs::path& out = staged.path();
  writeTextAtomically(out / detail::kObjectsFile, detail::objectsYaml(*plan.catalogue));
  writeTextAtomically(out / detail::kGenerationFile, config.toYaml());

  std::size_t total = 0;
  for (const auto& t : plan.tasks) total += t.examples.size();
  Progress prog("dataset generate", total);
  execution::GoodGraspCache good;  // each catalogue object's good grasps, sampled once
  GenerationSummary sum;
  std::vector<detail::SplitCount> counts;
  for (const auto& s : config.splits) counts.push_back({s.name, 0, 0});
  std::size_t done = 0;
  for (const auto& tp : plan.tasks) {
    const world::RenderedTask rt = world::renderTask(plan, tp, renderer);
    Task t;
    t.id = tp.id;
    t.split = tp.split;
    for (int b = 0; b < 2; ++b) {
      t.targets[b] = plan.catalogue->at(tp.targets[b]).model->id;
      t.target_points[b] = tp.points[b];
    }
    t.clutter = tp.clutter;
    t.noise = tp.noise;
    t.support_distractors = rt.support_distractors;
    const fs::path folder = out / tp.split / tp.id;
    std::vector<std::string> support, query, training, held;
    const world::SplitConfig* split = config.split(tp.split);
    for (const auto& ex : rt.examples) {
      writeExample(toExampleData(ex, &good), folder, ex.id, config.png_compression);
      switch (ex.role) {
        case world::ExampleRole::Support: support.push_back(ex.id); break;
        case world::ExampleRole::Query: query.push_back(ex.id); break;
        case world::ExampleRole::Training:
          training.push_back(ex.id);
          if (int(support.size()) < split->support) support.push_back(ex.id);
          break;
        case world::ExampleRole::HeldOut: held.push_back(ex.id); break;
      }
    }
    if (!training.empty()) query = held;
    writeTextAtomically(folder / detail::kTaskFile, detail::taskYaml(t, support, query, training, held));
    if (rt.status != world::TaskRenderStatus::Complete) {
      ++sum.incomplete_tasks;
      spdlog::warn("{}/{}: {} of {} examples could be arranged with visible targets", tp.split, tp.id,
                   rt.examples.size(), tp.examples.size());
    }
    for (auto& c : counts)
      if (c.name == tp.split) { c.tasks++; c.examples += rt.examples.size(); }
    sum.tasks++;
    sum.examples += rt.examples.size();
    done += tp.examples.size();
    if (progress) prog.update(done, tp.split + "/" + tp.id);
  }
  if (progress) prog.finish();
  DatasetInfo info;
  info.name = config.name;
  info.seed = config.seed;
  info.generator = "fewgrasp dataset generate (synthetic world, format " + std::to_string(kFormatVersion) + ")";
  info.camera = config.camera;
  // Written last: a folder without dataset.yaml is an unfinished generation.
  writeTextAtomically(out / detail::kDatasetFile, detail::datasetYaml(info, counts));
  staged.commit();
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sum;
}

}  // namespace fewgrasp::dataset
