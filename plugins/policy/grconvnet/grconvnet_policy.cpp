#include "grconvnet_policy.h"

#include <sstream>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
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
  s.integer("seed", 0, "seed of the initial weights when no checkpoint is given").atLeast(0);
  return s;
}

GrConvNetPolicy::GrConvNetPolicy(const plugin::Params& p)
    : input_size_(p.get<int>("input_size")), width_scale_px_(p.get<double>("width_scale_px")) {
  torch::set_num_threads(p.get<int>("threads"));
  torch::manual_seed(static_cast<std::uint64_t>(p.get<std::int64_t>("seed")));
  NetworkOptions o;
  o.channels = p.get<int>("channels");
  o.dropout = p.get<double>("dropout");
  net_ = Network(o);
  const std::filesystem::path ckpt = p.path("checkpoint");
  if (!ckpt.empty()) loadCheckpoint(ckpt);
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
  const torch::Tensor x = inputTensor(image, input_size_).unsqueeze(0);
  const NetworkOutput out = net_->forward(x);
  GraspMaps maps;
  maps.encoding = MapEncoding::QualityAngleWidth;
  maps.width_scale_px = width_scale_px_;
  maps.image_size = cv::Size(image.width(), image.height());
  maps.branches.resize(1);
  for (const torch::Tensor* t : {&out.quality, &out.cos2, &out.sin2, &out.width}) {
    torch::Tensor c = t->squeeze().contiguous();
    cv::Mat m(int(c.size(0)), int(c.size(1)), CV_32FC1, c.data_ptr<float>());
    maps.branches[0].push_back(m.clone());
  }
  return maps;
}

void GrConvNetPolicy::saveCheckpoint(const std::filesystem::path& file) {
  writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
    torch::serialize::OutputArchive archive;
    net_->save(archive);
    archive.write("fewgrasp_channels", torch::tensor(std::int64_t(net_->options().channels)));
    archive.save_to(tmp.string());
  });
}

void GrConvNetPolicy::loadCheckpoint(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw InputError("grconvnet checkpoint '" + file.string() + "': file not found");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(file.string());
  } catch (const c10::Error& e) {
    throw InputError("grconvnet checkpoint '" + file.string() + "': not a torch archive");
  }
  torch::Tensor channels;
  if (!archive.try_read("fewgrasp_channels", channels))
    throw InputError("grconvnet checkpoint '" + file.string() +
                     "': no 'fewgrasp_channels' entry; expected a file written by fewgrasp train");
  if (channels.item<std::int64_t>() != net_->options().channels) {
    std::ostringstream s;
    s << "grconvnet checkpoint '" << file.string() << "': written for channels="
      << channels.item<std::int64_t>() << " but the policy has channels=" << net_->options().channels;
    throw InputError(s.str());
  }
  try {
    net_->load(archive);
  } catch (const c10::Error& e) {
    throw InputError("grconvnet checkpoint '" + file.string() + "': weights do not fit GR-ConvNet3");
  }
}

}  // namespace fewgrasp::grconvnet
