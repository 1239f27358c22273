#include "grconvnet_policy.h"

#include <sstream>

#include "fewgrasp/core/error.h"
#include "fewgrasp/learning/device.h"
#include "fewgrasp/learning/seed.h"
#include "fewgrasp/learning/tensor.h"
#include "grconvnet_input.h"

namespace fewgrasp::grconvnet {

plugin::ParamSchema GrConvNetPolicy::schema() {
  plugin::ParamSchema s;
  s.path("checkpoint", std::string(),
         "weights written by `fewgrasp train` (empty: freshly initialised from `seed`, for training)");
  s.integer("channels", 32, "base channel count ch (32: 1,900,900 parameters)").range(4, 256);
  s.integer("input_size", 224, "side of the square network input the image is resized to").range(32, 1024);
  s.number("width_scale_px", 150.0, "width channel = opening in image pixels / this").range(1.0, 10000.0);
  s.number("dropout", 0.1, "dropout before the heads (training only)").range(0.0, 0.9);
  s.integer("threads", 1, "torch intra-op threads").range(1, 64);
  learning::declareDevice(s);
  s.integer("seed", 0, "seed of the initial weights when no checkpoint is given").atLeast(0);
  return s;
}

GrConvNetPolicy::GrConvNetPolicy(const plugin::Params& p)
    : input_size_(p.get<int>("input_size")),
      width_scale_px_(p.get<double>("width_scale_px")),
      device_(learning::parseDevice(p.get<std::string>("device"))) {
  learning::setTorchThreads(p.get<int>("threads"));
  learning::seedTorch(static_cast<std::uint64_t>(p.get<std::int64_t>("seed")));
  NetworkOptions o;
  o.channels = p.get<int>("channels");
  o.dropout = p.get<double>("dropout");
  net_ = Network(o);
  const std::filesystem::path ckpt = p.path("checkpoint");
  if (!ckpt.empty()) loadCheckpoint(ckpt);
  net_->to(device_);
  net_->eval();
}

PolicyInfo GrConvNetPolicy::info() const {
  PolicyInfo i;
  i.encoding = MapEncoding::QualityAngleWidth;
  i.branches = 1;
  i.needs_support = false;
  return i;
}

void GrConvNetPolicy::adapt(const SupportSet&) {}
void GrConvNetPolicy::reset() {}

GraspMaps GrConvNetPolicy::predict(const RgbdImage& image) {
  torch::NoGradGuard no_grad;
  net_->eval();
  const torch::Tensor x = inputTensor(image, input_size_).unsqueeze(0).to(device_);
  const NetworkOutput out = net_->forward(x);
  GraspMaps maps;
  maps.encoding = MapEncoding::QualityAngleWidth;
  maps.width_scale_px = width_scale_px_;
  maps.image_size = cv::Size(image.width(), image.height());
  maps.branches.resize(1);
  for (const torch::Tensor* t : {&out.quality, &out.cos2, &out.sin2, &out.width}) {
    maps.branches[0].push_back(learning::tensorToMat((*t)[0][0]));
  }
  return maps;
}

learning::NamedTensors GrConvNetPolicy::stateTensors() {
  learning::NamedTensors out;
  for (const auto& p : net_->named_parameters()) out.emplace_back(p.key(), p.value());
  for (const auto& b : net_->named_buffers()) out.emplace_back(b.key(), b.value());
  return out;
}

void GrConvNetPolicy::saveCheckpoint(const std::filesystem::path& file,
                                     const std::map<std::string, std::string>& metadata,
                                     const learning::NamedTensors& extra) {
  learning::Checkpoint c;
  c.metadata = metadata;
  c.metadata["policy"] = "grconvnet";
  c.metadata["channels"] = std::to_string(net_->options().channels);
  c.metadata["input_size"] = std::to_string(input_size_);
  c.metadata["width_scale_px"] = std::to_string(width_scale_px_);
  for (auto& [name, t] : stateTensors()) c.tensors.emplace_back(name, t.detach().clone());
  for (const auto& [name, t] : extra) c.tensors.emplace_back(name, t.detach().clone());
  learning::saveCheckpoint(file, c);
}

learning::Checkpoint GrConvNetPolicy::loadCheckpoint(const std::filesystem::path& file) {
  learning::Checkpoint c = learning::loadCheckpoint(file);
  learning::requireMetadata(c, file, {{"policy", "grconvnet"},
                                      {"channels", std::to_string(net_->options().channels)},
                                      {"input_size", std::to_string(input_size_)},
                                      {"width_scale_px", std::to_string(width_scale_px_)}});
  learning::NamedTensors into = stateTensors();
  learning::copyTensorsInto(c, file, into, {"adam."});
  return c;
}

}  // namespace fewgrasp::grconvnet
