#include "fewgrasp/learning/tensor.h"

#include "fewgrasp/core/error.h"

namespace fewgrasp::learning {

int channelCount(InputChannels channels) { return channels == InputChannels::Rgbd ? 4 : 3; }

InputChannels parseInputChannels(const std::string& text) {
  if (text == "rgb") return InputChannels::Rgb;
  if (text == "rgbd") return InputChannels::Rgbd;
  throw InputError("input channels '" + text + "': expected one of {rgb, rgbd}");
}

std::string toString(InputChannels channels) { return channels == InputChannels::Rgbd ? "rgbd" : "rgb"; }

torch::Tensor imageToTensor(const RgbdImage& image, InputChannels channels) {
  image.validate();
  const int h = image.height(), w = image.width();
  const int c = channelCount(channels);
  torch::Tensor out = torch::empty({c, h, w}, torch::kFloat32);
  float* data = out.data_ptr<float>();
  const std::size_t plane = std::size_t(h) * w;
  for (int v = 0; v < h; ++v) {
    const auto* rgb = image.rgb.ptr<cv::Vec3b>(v);
    for (int u = 0; u < w; ++u) {
      const std::size_t i = std::size_t(v) * w + u;
      data[i] = rgb[u][0] / 255.0f;
      data[plane + i] = rgb[u][1] / 255.0f;
      data[2 * plane + i] = rgb[u][2] / 255.0f;
    }
  }
  if (channels == InputChannels::Rgbd) {
    for (int v = 0; v < h; ++v) {
      const float* d = image.depth.ptr<float>(v);
      for (int u = 0; u < w; ++u)
        data[3 * plane + std::size_t(v) * w + u] = float(d[u] * 1000.0 / kDepthScaleMm);
    }
  }
  return out;
}

torch::Tensor imagesToBatch(const std::vector<const RgbdImage*>& images, InputChannels channels) {
  if (images.empty()) throw UsageError("imagesToBatch: no images");
  std::vector<torch::Tensor> list;
  list.reserve(images.size());
  for (const RgbdImage* im : images) {
    if (im->width() != images[0]->width() || im->height() != images[0]->height())
      throw UsageError("imagesToBatch: image sizes differ (" + std::to_string(im->width()) + "x" +
                       std::to_string(im->height()) + " vs " + std::to_string(images[0]->width()) + "x" +
                       std::to_string(images[0]->height()) + ")");
    list.push_back(imageToTensor(*im, channels));
  }
  return torch::stack(list);
}

cv::Mat tensorToMat(const torch::Tensor& map) {
  if (map.dim() != 2) throw UsageError("tensorToMat: expected a 2-D tensor, got " + std::to_string(map.dim()) + "-D");
  torch::Tensor t = map.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  cv::Mat m(int(t.size(0)), int(t.size(1)), CV_32FC1);
  std::memcpy(m.data, t.data_ptr<float>(), sizeof(float) * t.numel());
  return m;
}

}  // namespace fewgrasp::learning
