// Task planning: the paper's counts, disjoint object pools, d_sup rules, determinism.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "fewgrasp/core/error.h"
#include "fewgrasp/pipeline/diagnostics.h"
#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/world/families.h"
#include "fewgrasp/world/task_plan.h"

using namespace fewgrasp;
using namespace fewgrasp::world;

namespace {

const WorldPlan& paperPlan() {
  static const WorldPlan p = WorldPlan::make(WorldConfig::paperDefaults());
  return p;
}

WorldConfig tinyConfig() { return WorldConfig::load(std::string(FEWGRASP_SOURCE_DIR) + "/examples/datasets/tiny.yaml"); }

}  // namespace

TEST(WorldPlan, PaperCountsTrainingSet) {
  const auto& p = paperPlan();
  const auto train = p.tasksOf("train");
  ASSERT_EQ(train.size(), 150u);
  std::set<std::string> objects;
  for (const auto* t : train) {
    EXPECT_EQ(t->examples.size(), 41u);
    int held = 0;
    for (const auto& e : t->examples) held += e.role == ExampleRole::HeldOut;
    EXPECT_EQ(held, 2);
    for (auto i : t->targets) objects.insert(p.catalogue->at(i).model->id);
  }
  EXPECT_EQ(objects.size(), 182u) << "150 training tasks over 122 seen-family objects and 60 assemblies";
}

TEST(WorldPlan, PaperCountsTestSets) {
  const auto& p = paperPlan();
  std::set<std::string> testObjects;
  for (const char* s : {"test1", "test2"}) {
    const auto tasks = p.tasksOf(s);
    ASSERT_EQ(tasks.size(), 30u) << s;
    std::map<Clutter, int> byClutter;
    int queries = 0;
    for (const auto* t : tasks) {
      byClutter[t->clutter]++;
      for (const auto& e : t->examples) queries += e.role == ExampleRole::Query;
      for (auto i : t->targets) testObjects.insert(p.catalogue->at(i).model->id);
    }
    EXPECT_EQ(queries, 180) << s;
    EXPECT_EQ(byClutter[Clutter::NonCluttered], 10);
    EXPECT_EQ(byClutter[Clutter::Cluttered], 10);
    EXPECT_EQ(byClutter[Clutter::Dense], 10);
  }
  EXPECT_GE(testObjects.size(), 47u) << "at least 47 novel objects in the test sets";
  ASSERT_EQ(p.tasksOf("noise").size(), 3u);
  for (const auto* t : p.tasksOf("noise")) EXPECT_TRUE(t->noise);
}

TEST(WorldPlan, TestObjectsShareNoInstanceWithTrainingObjects) {
  const auto& p = paperPlan();
  std::set<std::string> trainUsed, testUsed;
  for (const auto& t : p.tasks) {
    auto& dst = t.split == "train" ? trainUsed : testUsed;
    for (auto i : t.targets) dst.insert(p.catalogue->at(i).model->id);
    for (auto i : t.distractor_pool) dst.insert(p.catalogue->at(i).model->id);
    const Pool want = splitPool(t.split);
    for (auto i : t.targets) EXPECT_EQ(p.catalogue->at(i).pool, want) << t.split << "/" << t.id;
    for (auto i : t.distractor_pool) EXPECT_EQ(p.catalogue->at(i).pool, want) << t.split << "/" << t.id;
  }
  for (const auto& id : testUsed) EXPECT_EQ(trainUsed.count(id), 0u) << id;
  // Distinct models too, not only distinct names.
  std::set<const ObjectModel*> trainModels;
  for (auto i : p.catalogue->pool(Pool::Train)) trainModels.insert(p.catalogue->at(i).model.get());
  for (auto i : p.catalogue->pool(Pool::Test)) EXPECT_EQ(trainModels.count(p.catalogue->at(i).model.get()), 0u);
}

TEST(WorldPlan, EverySeenFamilyIsInBothPoolsAndEveryOtherInItsOwnOnly) {
  const auto& p = paperPlan();
  std::map<std::string, std::set<Pool>> pools;
  for (const auto& e : p.catalogue->entries()) pools[e.model->family].insert(e.pool);
  for (const auto& f : families()) {
    SCOPED_TRACE(f.name);
    ASSERT_TRUE(pools.count(f.name)) << "no object of the family in the default world";
    switch (f.group) {
      case FamilyGroup::Seen: EXPECT_EQ(pools[f.name], (std::set<Pool>{Pool::Train, Pool::Test})); break;
      case FamilyGroup::Assembly: EXPECT_EQ(pools[f.name], std::set<Pool>{Pool::Train}); break;
      case FamilyGroup::HeldOutValidation: EXPECT_EQ(pools[f.name], std::set<Pool>{Pool::UnseenValidation}); break;
      case FamilyGroup::HeldOutTest: EXPECT_EQ(pools[f.name], std::set<Pool>{Pool::UnseenTest}); break;
    }
  }
}

TEST(WorldPlan, SameSeedSamePlanOtherSeedOtherPlan) {
  WorldConfig c = tinyConfig();
  const WorldPlan a = WorldPlan::make(c), b = WorldPlan::make(c);
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    EXPECT_EQ(a.tasks[i].targets, b.tasks[i].targets);
    EXPECT_EQ(a.tasks[i].examples[0].seed, b.tasks[i].examples[0].seed);
  }
  c.seed += 1;
  const WorldPlan d = WorldPlan::make(c);
  EXPECT_NE(a.tasks[0].examples[0].seed, d.tasks[0].examples[0].seed);
}

TEST(RenderTask, QueryDistractorsOfTestSet2ComeFromTheSupportScenes) {
  const WorldConfig c = tinyConfig();
  const WorldPlan p = WorldPlan::make(c);
  const Renderer r(c.camera);
  int outside = 0;
  for (const char* split : {"test1", "test2"}) {
    for (const auto* t : p.tasksOf(split)) {
      const RenderedTask rt = renderTask(p, *t, r);
      ASSERT_EQ(rt.status, TaskRenderStatus::Complete);
      const std::set<std::string> dsup(rt.support_distractors.begin(), rt.support_distractors.end());
      for (const auto& ex : rt.examples) {
        if (ex.role != ExampleRole::Query) continue;
        for (const auto& o : ex.objects) {
          if (o.branch >= 0) continue;
          if (std::string(split) == "test2") EXPECT_EQ(dsup.count(o.object_id), 1u) << o.object_id << " not in d_sup";
          else outside += dsup.count(o.object_id) == 0;
        }
      }
    }
  }
  EXPECT_GT(outside, 0) << "Test Set 1 queries should show distractors outside d_sup";
}

TEST(RenderTask, TargetsAreLabelledVisibleAndOnTheirMask) {
  const WorldConfig c = tinyConfig();
  const WorldPlan p = WorldPlan::make(c);
  const Renderer r(c.camera);
  const RenderedTask rt = renderTask(p, *p.tasksOf("train")[2], r, 3);  // a D task
  ASSERT_EQ(rt.examples.size(), 3u);
  for (const auto& ex : rt.examples) {
    int targets = 0;
    for (const auto& o : ex.objects) {
      EXPECT_FALSE(o.grasps.empty()) << o.object_id;
      EXPECT_GT(ex.render.visibility[o.scene_index].visible_px, 0) << "no fully hidden objects";
      if (o.branch < 0) continue;
      ++targets;
      EXPECT_GE(o.visible_fraction, c.min_target_visible);
      const auto& g = o.target_grasps.at(0).grasp;
      EXPECT_EQ(ex.render.instances.at<std::uint8_t>(int(std::lround(g.y)), int(std::lround(g.x))), o.scene_index + 1);
    }
    EXPECT_EQ(targets, 2);
  }
}

TEST(WorldConfig, ErrorsNameFileLineKeyValueAndExpectation) {
  const std::string text =
      "name: bad\nscenes:\n  gap_n_m: -1\n  bogus: 3\nsplits:\n  train: {pool: train, tasks: 0}\n  test9: {pool: test, tasks: 1}\n";
  YamlConfig cfg = YamlConfig::parse(text, "bad.yaml");
  try {
    WorldConfig::read(cfg);
    FAIL() << "expected a ValidationError";
  } catch (const ValidationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml:3"), std::string::npos) << m;
    EXPECT_NE(m.find("scenes.gap_n_m"), std::string::npos) << m;
    EXPECT_NE(m.find("bad.yaml:4"), std::string::npos) << m;
    EXPECT_NE(m.find("bogus"), std::string::npos) << m;
    EXPECT_NE(m.find("splits.train.tasks"), std::string::npos) << m;
    EXPECT_NE(m.find("test9"), std::string::npos) << m;
  }
}

TEST(WorldConfig, DefaultYamlEqualsPaperDefaultsAndRoundTrips) {
  const WorldConfig y = WorldConfig::load(std::string(FEWGRASP_SOURCE_DIR) + "/examples/datasets/default.yaml");
  const WorldConfig p = WorldConfig::paperDefaults();
  EXPECT_EQ(y.toYaml(), [&] { WorldConfig q = p; q.name = "default"; return q.toYaml(); }());
  YamlConfig again = YamlConfig::parse(y.toYaml(), "roundtrip.yaml");
  EXPECT_EQ(WorldConfig::read(again).toYaml(), y.toYaml());
}

