// Novel must mean novel shapes: the held-out families, their pools and splits, and the
// procedural assemblies whose designated part only the demonstration tells.
#include <gtest/gtest.h>

#include <algorithm>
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

}  // namespace

TEST(HeldOutFamilies, TwelveTestAndFourValidationFamiliesNoneOfThemSeen) {
  const auto test = familyNames(FamilyGroup::HeldOutTest), val = familyNames(FamilyGroup::HeldOutValidation);
  EXPECT_GE(test.size(), 12u);
  EXPECT_GE(val.size(), 4u);
  std::set<std::string> seen;
  for (const auto& n : familyNames()) seen.insert(n);
  EXPECT_EQ(seen.size(), 14u) << "familyNames() is the seen families";
  for (const auto& n : test) EXPECT_EQ(seen.count(n), 0u) << n;
  for (const auto& n : val) {
    EXPECT_EQ(seen.count(n), 0u) << n;
    EXPECT_EQ(std::count(test.begin(), test.end(), n), 0) << n << " is both a validation and a test family";
  }
}

TEST(HeldOutFamilies, MostHaveSeveralPointsOnDifferentParts) {
  // Several demonstrable parts, so that the point is the demonstration's choice; the
  // symmetric ones (one point turned n times) are the exception.
  int several = 0;
  for (const auto& group : {FamilyGroup::HeldOutTest, FamilyGroup::HeldOutValidation})
    for (const auto& name : familyNames(group)) {
      Rng rng(11);
      const ObjectModel m = family(name).build(name + "_x", rng);
      std::set<std::string> parts;
      for (const auto& p : m.points) parts.insert(p.part);
      several += parts.size() >= 2;
      // The others offer several places (the remote's two ends of one body) or turns.
      if (m.points.size() < 2) EXPECT_GT(m.points.at(0).symmetry_order, 1) << name << ": one point and no symmetry";
    }
  EXPECT_GE(several, 10);
}

TEST(AssemblyFamily, PointsLieOnDifferentPartsAndNoOtherPartCoversThem) {
  int multi = 0;
  std::set<std::size_t> partCounts;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    Rng rng(seed);
    const ObjectModel m = family("assembly").build("a", rng);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_FALSE(m.points.empty());
    partCounts.insert(m.parts.size());
    std::set<std::string> parts;
    for (const auto& p : m.points) {
      parts.insert(p.part);
      for (const auto& other : m.parts)
        if (other.name != p.part) EXPECT_FALSE(other.topAt(p.position).has_value()) << other.name << " covers " << p.part;
      EXPECT_LE(p.width_m, 0.082);
    }
    multi += parts.size() >= 2;
  }
  EXPECT_GE(multi, 50) << "most assemblies offer two or more parts to demonstrate";
  EXPECT_GE(partCounts.size(), 3u) << "assemblies vary in their number of parts";
}

TEST(HeldOutPools, SeenObjectsDoNotDependOnTheOtherGroups) {
  CatalogueOptions a, b;
  b.assembly_objects = 0;
  b.unseen_validation_objects = 0;
  b.unseen_test_objects = 0;
  const Catalogue ca = Catalogue::generate(a, Rng(3)), cb = Catalogue::generate(b, Rng(3));
  ASSERT_EQ(cb.size(), std::size_t(b.train_objects + b.test_objects));
  ASSERT_EQ(ca.size(), cb.size() + 60 + 16 + 48);
  for (std::size_t i = 0; i < cb.size(); ++i) {
    EXPECT_EQ(ca.at(i).model->id, cb.at(i).model->id);
    EXPECT_EQ(ca.at(i).model->parts[0].outline, cb.at(i).model->parts[0].outline);
  }
}

TEST(HeldOutPools, EachPoolHoldsOnlyItsGroupsFamilies) {
  const auto& cat = *paperPlan().catalogue;
  for (const auto& e : cat.entries()) {
    const FamilyGroup g = family(e.model->family).group;
    switch (e.pool) {
      case Pool::Train: EXPECT_TRUE(g == FamilyGroup::Seen || g == FamilyGroup::Assembly) << e.model->id; break;
      case Pool::Test: EXPECT_EQ(g, FamilyGroup::Seen) << e.model->id; break;
      case Pool::UnseenValidation: EXPECT_EQ(g, FamilyGroup::HeldOutValidation) << e.model->id; break;
      case Pool::UnseenTest: EXPECT_EQ(g, FamilyGroup::HeldOutTest) << e.model->id; break;
    }
  }
  EXPECT_EQ(cat.pool(Pool::UnseenValidation).size(), 16u);
  EXPECT_EQ(cat.pool(Pool::UnseenTest).size(), 48u);
}

TEST(HeldOutSplits, UnseenSplitsUseOnlyTheirPoolInTargetsAndDistractors) {
  const auto& p = paperPlan();
  std::map<std::string, std::set<std::string>> targetFamilies;
  for (const char* split : {"val_unseen", "test1_unseen", "test2_unseen"}) {
    const auto tasks = p.tasksOf(split);
    EXPECT_EQ(tasks.size(), std::string(split) == "val_unseen" ? 24u : 30u) << split;
    for (const auto* t : tasks) {
      for (auto i : t->targets) {
        EXPECT_EQ(p.catalogue->at(i).pool, splitPool(split)) << split << "/" << t->id;
        targetFamilies[split].insert(p.catalogue->at(i).model->family);
      }
      for (auto i : t->distractor_pool) EXPECT_EQ(p.catalogue->at(i).pool, splitPool(split)) << split << "/" << t->id;
    }
  }
  EXPECT_EQ(targetFamilies["test1_unseen"].size(), 12u) << "every held-out test family is a target";
  EXPECT_EQ(targetFamilies["val_unseen"].size(), 4u);
}

TEST(HeldOutSplits, AddingThemLeavesTheSeenTestSetsAsTheyWere) {
  WorldConfig with = WorldConfig::paperDefaults(), without = with;
  without.splits.resize(4);  // train, test1, test2, noise
  const WorldPlan a = WorldPlan::make(with), b = WorldPlan::make(without);
  for (const char* split : {"test1", "test2", "noise"}) {
    const auto ta = a.tasksOf(split), tb = b.tasksOf(split);
    ASSERT_EQ(ta.size(), tb.size());
    for (std::size_t i = 0; i < ta.size(); ++i) {
      EXPECT_EQ(ta[i]->targets, tb[i]->targets) << split;
      EXPECT_EQ(ta[i]->examples[0].seed, tb[i]->examples[0].seed) << split;
    }
  }
}

TEST(HeldOutSplits, ASplitWithAnotherSplitsPoolIsRefusedNamingTheExpectedPool) {
  const std::string text = "splits:\n  test1_unseen: {pool: test, tasks: 2}\n  val_unseen: {pool: unseen_test, tasks: 1}\n";
  YamlConfig cfg = YamlConfig::parse(text, "pools.yaml");
  try {
    WorldConfig::read(cfg);
    FAIL() << "expected a ValidationError";
  } catch (const ValidationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("pools.yaml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("expected 'unseen_test'"), std::string::npos) << m;
    EXPECT_NE(m.find("pools.yaml:3"), std::string::npos) << m;
    EXPECT_NE(m.find("expected 'unseen_validation'"), std::string::npos) << m;
  }
}

TEST(HeldOutSplits, AHeldOutFamilyCannotBeChosenForTheSeenPools) {
  CatalogueOptions o;
  o.families = {"hammer", "dumbbell"};
  EXPECT_THROW(o.validate(), InputError);
  o.families = {"hammer", "assembly"};
  EXPECT_THROW(o.validate(), InputError);
}

TEST(LookVariation, ShareOfTrainingExamplesRenderedWithNoiseIsAsConfigured) {
  const WorldPlan& p = paperPlan();
  int noisy = 0, total = 0;
  const Renderer r(p.config.camera);
  for (std::size_t t = 0; t < 3; ++t) {
    const RenderedTask rt = renderTask(p, *p.tasksOf("train")[t], r, 10);
    for (const auto& ex : rt.examples) {
      noisy += ex.noise;
      ++total;
    }
  }
  EXPECT_EQ(total, 30);
  EXPECT_GT(noisy, 5);
  EXPECT_LT(noisy, 25);
  for (const auto* t : p.tasksOf("test1")) EXPECT_EQ(t->look_variation, 0.0);
}
