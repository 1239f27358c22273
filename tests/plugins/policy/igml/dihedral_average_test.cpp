// dihedralAverage: each of the eight turned and mirrored views is mapped back onto the
// original image, orientation bins included.
#include "dihedral_average.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fewgrasp/core/error.h"

namespace fewgrasp::igml {
namespace {

constexpr int kSize = 56, kCell = 8, kCells = kSize / kCell;  // 7 x 7 cells
const PrimitiveChannels kLayout{1, 6, 3};

// A "network" that reads its input's geometry: channel 0 holds a 1 (the grasp point) and a 2
// (a point along the closing direction, as seen). It puts 1 in the orientation bin of that
// direction and in width map `width` at the point's cell, so it is exactly as turned and
// mirrored as its input; averaging its eight views must give back the untransformed answer.
torch::Tensor readGeometry(const torch::Tensor& x, int width) {
  const torch::Tensor c0 = x[0][0];
  const auto find = [&](float v) {
    const auto idx = (c0 == v).nonzero();
    return std::pair<int, int>{int(idx[0][0].item<int64_t>()), int(idx[0][1].item<int64_t>())};
  };
  const auto [r1, c1] = find(1.0f);
  const auto [r2, c2] = find(2.0f);
  double deg = std::atan2(-(r2 - r1), c2 - c1) * 180.0 / M_PI;  // counter-clockwise as seen
  deg = std::fmod(deg + 360.0, 180.0);
  const int bin = int(std::lround(deg / 30.0)) % 6;
  torch::Tensor out = torch::zeros({1, 9, kCells, kCells});
  out[0][bin][r1 / kCell][c1 / kCell] = 1.0;
  out[0][6 + width][r1 / kCell][c1 / kCell] = 1.0;
  return out;
}

torch::Tensor imageWith(int r1, int c1, int r2, int c2) {
  torch::Tensor x = torch::zeros({1, 4, kSize, kSize});
  x[0][0][r1][c1] = 1.0;
  x[0][0][r2][c2] = 2.0;
  return x;
}

TEST(DihedralAverage, EveryViewMapsBackToTheSameCellBinAndWidth) {
  // Point in cell (1, 4); direction 30 degrees as seen (right and up), and 120 degrees.
  const struct { int r2, c2, bin; } cases[] = {{12 - 10, 36 + 17, 1}, {12 - 17, 36 - 10, 4}};
  for (const auto& k : cases) {
    const torch::Tensor x = imageWith(12, 36, k.r2 < 0 ? 0 : k.r2, k.c2);
    const torch::Tensor direct = readGeometry(x, 2);
    ASSERT_EQ(direct[0][k.bin][1][4].item<float>(), 1.0f) << "the test's own reading";
    const torch::Tensor avg = dihedralAverage(x, kLayout, [](const torch::Tensor& t) { return readGeometry(t, 2); });
    EXPECT_TRUE(torch::allclose(avg, direct)) << "bin " << k.bin << ": " << avg.sum(2).sum(2);
  }
}

TEST(DihedralAverage, OneBatchOfTheEightViewsGivesTheSameAverage) {
  const torch::Tensor x = imageWith(12, 36, 2, 53);
  const auto batched = [](const torch::Tensor& views) {
    EXPECT_EQ(views.size(0), 8);
    std::vector<torch::Tensor> out;
    for (int v = 0; v < views.size(0); ++v) out.push_back(readGeometry(views.slice(0, v, v + 1), 1));
    return torch::cat(out, 0);
  };
  const torch::Tensor one = dihedralAverage(x, kLayout, batched, /*one_batch=*/true);
  EXPECT_TRUE(torch::allclose(one, readGeometry(x, 1)));
}

TEST(DihedralAverage, AveragesViewsThatDisagree) {
  // A network that sees only the unturned, unmirrored view: 1/8 of its answer survives.
  const torch::Tensor x = imageWith(12, 36, 2, 53);
  int calls = 0;
  const torch::Tensor avg = dihedralAverage(x, kLayout, [&](const torch::Tensor& t) {
    return calls++ == 0 ? readGeometry(t, 0) : torch::zeros({1, 9, kCells, kCells});
  });
  EXPECT_EQ(calls, 8);
  EXPECT_FLOAT_EQ(avg[0][6][1][4].item<float>(), 1.0f / 8);
}

TEST(DihedralAverage, RefusesAnOddNumberOfBinsAndANonSquareImage) {
  const auto id = [](const torch::Tensor& t) { return t; };
  EXPECT_THROW(dihedralAverage(torch::zeros({1, 4, 56, 56}), PrimitiveChannels{1, 5, 3}, id), UsageError);
  EXPECT_THROW(dihedralAverage(torch::zeros({1, 4, 56, 48}), kLayout, id), UsageError);
}

}  // namespace
TEST(DihedralViews, EachTurnedLabelMapIsWhatTheTurnedImageShows) {
  // Support labels turned and mirrored with their image: in every view the lit cell, bin and
  // width are those the geometry of the turned image gives (readGeometry on that view).
  const torch::Tensor x = imageWith(12, 36, 2, 53);  // 30 degrees as seen, in cell (1, 4)
  const torch::Tensor y = readGeometry(x, 1);
  const auto [xs, ys] = dihedralViews(x, y, kLayout);
  ASSERT_EQ(xs.size(0), 8);
  ASSERT_EQ(ys.size(0), 8);
  EXPECT_TRUE(torch::equal(xs[0], x[0])) << "the untouched batch first";
  EXPECT_TRUE(torch::equal(ys[0], y[0]));
  int moved = 0;
  for (int v = 0; v < 8; ++v) {
    const torch::Tensor expected = readGeometry(xs.narrow(0, v, 1), 1)[0];
    EXPECT_TRUE(torch::equal(ys[v], expected)) << "view " << v;
    moved += torch::equal(ys[v], y[0]) ? 0 : 1;
  }
  EXPECT_EQ(moved, 7) << "every other view moves the label";
  // Averaging the eight views' labels mapped back gives the original labels.
  const torch::Tensor back = dihedralAverage(x, kLayout, [&](const torch::Tensor&) { return ys; }, true);
  EXPECT_TRUE(torch::allclose(back, y));
  EXPECT_THROW(dihedralViews(x, torch::zeros({2, 9, kCells, kCells}), kLayout), UsageError);
}

}  // namespace fewgrasp::igml
