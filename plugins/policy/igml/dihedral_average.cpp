#include "dihedral_average.h"

#include <string>

#include "fewgrasp/core/error.h"

namespace fewgrasp::igml {
namespace {

// The orientation bin of the original image that bin c of view (mirror, k) shows: bin i of the
// turned view is the angle 180/n * i; in the original that is i - k n/2 (a quarter turn adds
// 90 degrees, n/2 bins), mirrored its negative. Width channels (c >= n) stay where they are.
int originalChannel(int c, int k, bool mirror, int n) {
  if (c >= n) return c;
  const int shifted = c - k * n / 2;
  return (((mirror ? -shifted : shifted) % n) + n) % n;
}

// View (mirror, k) of a batch: mirrored left-right (u -> S-1-u) or not, then k quarter turns
// counter-clockwise as seen. Contiguous: a convolution over a turned view's strides is slow.
torch::Tensor turnedView(const torch::Tensor& t, bool mirror, int k) {
  return torch::rot90(mirror ? t.flip({3}) : t, k, {2, 3}).contiguous();
}

void checkBins(int n) {
  if (n % 2 != 0)
    throw UsageError("dihedral test-time augmentation: " + std::to_string(n) +
                     " orientation bins; a quarter turn needs an even number");
}

}  // namespace

std::pair<torch::Tensor, torch::Tensor> dihedralViews(const torch::Tensor& x, const torch::Tensor& y,
                                                      const PrimitiveChannels& layout) {
  if (x.dim() != 4 || x.size(2) != x.size(3) || y.dim() != 4 || y.size(0) != x.size(0) || y.size(2) != y.size(3))
    throw UsageError("dihedral support views: expected square images [N, C, S, S] and label maps [N, K, s, s], got " +
                     c10::str(x.sizes()) + " and " + c10::str(y.sizes()));
  const int n = layout.orientations, per = layout.orientations + layout.widths;
  checkBins(n);
  std::vector<torch::Tensor> xs, ys;
  for (int mirror = 0; mirror < 2; ++mirror)
    for (int k = 0; k < 4; ++k) {
      xs.push_back(turnedView(x, mirror, k));
      const torch::Tensor turned = turnedView(y, mirror, k);
      std::vector<torch::Tensor> channels;
      for (int b = 0; b < layout.branches; ++b)
        for (int c = 0; c < per; ++c) channels.push_back(turned.select(1, b * per + originalChannel(c, k, mirror, n)));
      ys.push_back(torch::stack(channels, 1).contiguous());
    }
  return {torch::cat(xs, 0), torch::cat(ys, 0)};
}

torch::Tensor dihedralAverage(const torch::Tensor& x, const PrimitiveChannels& layout,
                              const std::function<torch::Tensor(const torch::Tensor&)>& predict, bool one_batch) {
  if (x.dim() != 4 || x.size(0) < 1 || x.size(2) != x.size(3))
    throw UsageError("dihedral test-time augmentation: expected square images [N, C, S, S], got sizes " +
                     c10::str(x.sizes()));
  const int n = layout.orientations, per = layout.orientations + layout.widths;
  checkBins(n);
  // The eight views T(x), in the order dihedralViews gives them.
  std::vector<torch::Tensor> views;
  for (int mirror = 0; mirror < 2; ++mirror)
    for (int k = 0; k < 4; ++k) views.push_back(turnedView(x, mirror, k));
  std::vector<torch::Tensor> predicted;
  if (one_batch) {
    predicted = predict(torch::cat(views, 0)).split(x.size(0), 0);  // view-major: N images per view
  } else {
    for (const torch::Tensor& v : views) predicted.push_back(predict(v));
  }
  torch::Tensor sum;
  for (int mirror = 0; mirror < 2; ++mirror)
    for (int k = 0; k < 4; ++k) {
      torch::Tensor y = torch::rot90(predicted[std::size_t(mirror * 4 + k)], -k, {2, 3});
      if (mirror) y = y.flip({3});
      std::vector<torch::Tensor> channels(std::size_t(y.size(1)));
      for (int b = 0; b < layout.branches; ++b)
        for (int c = 0; c < per; ++c)
          channels[std::size_t(b * per + originalChannel(c, k, mirror, n))] = y.select(1, b * per + c);
      const torch::Tensor back = torch::stack(channels, 1);
      sum = sum.defined() ? sum + back : back;
    }
  return sum / 8.0;
}

}  // namespace fewgrasp::igml
