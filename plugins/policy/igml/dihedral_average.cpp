#include "dihedral_average.h"

#include <string>

#include "fewgrasp/core/error.h"

namespace fewgrasp::igml {

torch::Tensor dihedralAverage(const torch::Tensor& x, const PrimitiveChannels& layout,
                              const std::function<torch::Tensor(const torch::Tensor&)>& predict, bool one_batch) {
  if (x.dim() != 4 || x.size(0) != 1 || x.size(2) != x.size(3))
    throw UsageError("dihedral test-time augmentation: expected one square image [1, C, S, S], got sizes " +
                     c10::str(x.sizes()));
  const int n = layout.orientations, per = layout.orientations + layout.widths;
  if (n % 2 != 0)
    throw UsageError("dihedral test-time augmentation: " + std::to_string(n) +
                     " orientation bins; a quarter turn needs an even number");
  // The eight views T(x): mirror left-right (u -> S-1-u) or not, then k quarter turns
  // counter-clockwise as seen. Contiguous: a convolution over a turned view's strides is slow.
  std::vector<torch::Tensor> views;
  for (int mirror = 0; mirror < 2; ++mirror)
    for (int k = 0; k < 4; ++k) views.push_back(torch::rot90(mirror ? x.flip({3}) : x, k, {2, 3}).contiguous());
  std::vector<torch::Tensor> predicted;
  if (one_batch) {
    predicted = predict(torch::cat(views, 0)).split(1, 0);
  } else {
    for (const torch::Tensor& v : views) predicted.push_back(predict(v));
  }
  torch::Tensor sum;
  for (int mirror = 0; mirror < 2; ++mirror)
    for (int k = 0; k < 4; ++k) {
      torch::Tensor y = torch::rot90(predicted[std::size_t(mirror * 4 + k)], -k, {2, 3});
      if (mirror) y = y.flip({3});
      // Bin i of the turned view is the angle 180/n * i; in the original that is
      // i - k n/2 (a quarter turn adds 90 degrees, n/2 bins), mirrored its negative.
      std::vector<torch::Tensor> channels(std::size_t(y.size(1)));
      for (int b = 0; b < layout.branches; ++b)
        for (int c = 0; c < per; ++c) {
          int to = c;
          if (c < n) {
            const int shifted = c - k * n / 2;
            to = (((mirror ? -shifted : shifted) % n) + n) % n;
          }
          channels[std::size_t(b * per + to)] = y.select(1, b * per + c);
        }
      const torch::Tensor back = torch::stack(channels, 1);
      sum = sum.defined() ? sum + back : back;
    }
  return sum / 8.0;
}

}  // namespace fewgrasp::igml
