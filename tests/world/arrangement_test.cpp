// Arrangements: targets visible and apart, clutter levels, determinism.
#include <gtest/gtest.h>

#include "fewgrasp/world/arrangement.h"
#include "fewgrasp/world/catalogue.h"
#include "fewgrasp/world/renderer.h"

using namespace fewgrasp;
using namespace fewgrasp::world;

namespace {

const Catalogue& catalogue() {
  static const Catalogue c = [] {
    CatalogueOptions o;
    o.train_objects = 40;
    o.test_objects = 14;
    return Catalogue::generate(o, Rng(11));
  }();
  return c;
}

ArrangementRequest request(Clutter c, std::size_t a, std::size_t b) {
  ArrangementRequest r;
  r.targets = {catalogue().at(a).model, catalogue().at(b).model};
  r.target_points = {0, 0};
  for (std::size_t i = 0; i < 40; ++i)
    if (i != a && i != b) r.distractor_pool.push_back(catalogue().at(i).model);
  r.clutter = c;
  return r;
}

}  // namespace

TEST(Arrangement, CountsFollowTheClutterLevel) {
  const ArrangementOptions opt;
  const CameraModel cam = defaultCamera();
  for (auto c : {Clutter::NonCluttered, Clutter::Cluttered, Clutter::Dense}) {
    Rng rng(std::uint64_t(c) + 1);
    const auto range = opt.distractors(c);
    for (int i = 0; i < 4; ++i) {
      const Arrangement a = arrange(request(c, std::size_t(i), std::size_t(i + 5)), opt, cam, rng);
      ASSERT_EQ(a.status, ArrangementStatus::Placed);
      EXPECT_EQ(a.scene.objects[0].model->id, catalogue().at(std::size_t(i)).model->id);
      EXPECT_LE(int(a.distractors.size()), range[1]);
      // Sparse levels always fit their minimum; dense may fall short by a few.
      if (c != Clutter::Dense) EXPECT_GE(int(a.distractors.size()), range[0]);
      else EXPECT_GE(int(a.distractors.size()), range[0] - 3);
    }
  }
}

TEST(Arrangement, TargetsAreNeverCoveredAndStayInView) {
  const ArrangementOptions opt;
  const Renderer r(defaultCamera());
  Rng rng(21);
  for (int i = 0; i < 6; ++i) {
    const Arrangement a = arrange(request(Clutter::Dense, std::size_t(i), std::size_t(i + 10)), opt, r.camera(), rng);
    ASSERT_EQ(a.status, ArrangementStatus::Placed);
    const RenderResult out = r.render(a.scene);
    for (int t = 0; t < 2; ++t) {
      EXPECT_DOUBLE_EQ(a.scene.objects[std::size_t(t)].pose.base_z, 0.0) << "targets lie on the table";
      EXPECT_GT(out.visibility[std::size_t(t)].fraction(), 0.8) << "target " << t << " scene " << i;
    }
    for (std::size_t o = 2; o < a.scene.objects.size(); ++o)
      EXPECT_LE(a.scene.objects[o].pose.base_z, opt.max_stack_m + 1e-9);
  }
}

TEST(Arrangement, NonClutteredObjectsDoNotTouch) {
  const ArrangementOptions opt;
  const Renderer r(defaultCamera());
  Rng rng(5);
  for (int i = 0; i < 5; ++i) {
    const Arrangement a = arrange(request(Clutter::NonCluttered, std::size_t(i), std::size_t(i + 7)), opt, r.camera(), rng);
    const RenderResult out = r.render(a.scene);
    for (std::size_t o = 0; o < a.scene.objects.size(); ++o) EXPECT_NEAR(out.visibility[o].fraction(), 1.0, 0.03);
  }
}

TEST(Arrangement, SameRngSamePoses) {
  const ArrangementOptions opt;
  Rng a(77), b(77);
  const auto x = arrange(request(Clutter::Cluttered, 1, 2), opt, defaultCamera(), a);
  const auto y = arrange(request(Clutter::Cluttered, 1, 2), opt, defaultCamera(), b);
  ASSERT_EQ(x.scene.objects.size(), y.scene.objects.size());
  for (std::size_t i = 0; i < x.scene.objects.size(); ++i) {
    EXPECT_EQ(x.scene.objects[i].pose.x, y.scene.objects[i].pose.x);
    EXPECT_EQ(x.scene.objects[i].pose.yaw_rad, y.scene.objects[i].pose.yaw_rad);
  }
}
