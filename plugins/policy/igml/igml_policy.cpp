#include "igml_policy.h"

#include <spdlog/spdlog.h>
#include <opencv2/imgproc.hpp>
#include <torch/autograd.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/learning/device.h"
#include "fewgrasp/learning/seed.h"
#include "fewgrasp/learning/tensor.h"

namespace fewgrasp::igml {

plugin::ParamSchema IgmlPolicy::schema(Variant variant) {
  plugin::ParamSchema s;
  s.path("checkpoint", std::string(""), "trained weights (fewgrasp train's final.pt); empty = untrained weights from init_seed");
  s.text("backbone", std::string("compact"), "network backbone").oneOf({"compact", "resnet50_40"});
  s.text("input", std::string("rgbd"), "input channels").oneOf({"rgb", "rgbd"});
  s.integer("branches", 2, "object branches: 2 (o1, o2) or 1 (single-object tasks)").range(1, 2);
  s.text("norm", std::string("none"), "normalisation, identical in training and at test: batch statistics of each call, per-image statistics, or none").oneOf({"batch", "image", "none"});
  s.integers("compact_channels", std::vector<std::int64_t>{16, 32, 64, 64}, "compact backbone: channels of its four conv groups").range(1, 1024);
  s.integer("head_channels", 64, "hidden channels of the head (the authors use 256 with resnet50_40)").range(1, 1024);
  s.integer("inner_steps", 1, "gradient steps of fast adaptation").range(0, 1000);
  s.number("inner_lr", 0.06, "inner learning rate η (ignored when the checkpoint holds learned rates)").range(0, 100);
  s.text("adapt", std::string("head"), "parameters adapted by the inner loop: the head (as the authors) or all").oneOf({"head", "all"});
  s.number("adaptive_kappa", variant == Variant::P ? 0.0 : 0.09, "adaptive loss weight of label 0 (κ; 0 = learn from positives only)").atLeast(0);
  s.number("adaptive_alpha", 9.0, "adaptive loss weight of label 1 (α)").atLeast(0);
  s.number("adaptive_nu", 0.0, "adaptive loss weight of label -1 (ν; 0 in the paper)").atLeast(0);
  // Why on by default: the same shipped models gain 11 examples of 180 on the held-out
  // examples of the training tasks, and Test Set 1 N / D by 7 to 12 points (docs/RESULTS.md).
  s.text("test_time_augmentation", std::string("dihedral"),
         "dihedral: predict each query also turned and mirrored (the 8 symmetries of the square, 8x the cost) and "
         "average the maps mapped back; none: one pass, as the paper")
      .oneOf({"none", "dihedral"});
  s.text("support_augmentation", std::string("none"),
         "dihedral: adapt on each support image also turned and mirrored, with its labels (8x the support "
         "batch); none: the support set as given, as the paper")
      .oneOf({"none", "dihedral"});
  // Why on by default (not in the paper): nearly every wrong grasp was on the wrong object; with
  // gamma 32 the shipped IGML-P gains 13 examples of 180 (5-shot; 1-shot loses 8) on the
  // held-out examples of the training tasks (docs/RESULTS.md, "Appearance matching").
  s.number("appearance_gamma", 32.0,
           "weight each branch's confidence by ((1 + c) / (1 + c_top))^gamma, c the best cosine between a cell's "
           "backbone features and those of the support's target cells (all eight turned and mirrored views), c_top the "
           "best c in the view (the views' mean is then divided by its largest mean weight); 0: off, as the paper")
      .range(0, 1000);
  s.number("part_contrast", 0.0,
           "point-level matching: also weight each cell by sigmoid(part_contrast * (c - c_other)), c_other the best "
           "cosine to the support target's other parts (its mask two or more cells from the demonstrated point), so "
           "the demonstrated part wins over the rest of the object; 0: off (needs appearance_gamma > 0 and masks in "
           "the support set)")
      .range(0, 1000);
  s.integer("threads", 1, "torch threads").range(1, 64);
  learning::declareDevice(s);
  s.integer("init_seed", 0, "seed of the initial weights when no checkpoint is given").atLeast(0);
  return s;
}

IgmlPolicy::IgmlPolicy(const plugin::Params& p, Variant variant)
    : variant_(variant), device_(learning::parseDevice(p.get<std::string>("device"))) {
  NetworkConfig c;
  c.backbone = p.get<std::string>("backbone");
  c.input = learning::parseInputChannels(p.get<std::string>("input"));
  c.branches = p.get<int>("branches");
  c.norm = parseNorm(p.get<std::string>("norm"));
  c.compact_channels = p.get<std::vector<std::int64_t>>("compact_channels");
  c.head_channels = p.get<std::int64_t>("head_channels");
  input_ = c.input;
  net_ = std::make_unique<Network>(c);
  inner_.steps = p.get<int>("inner_steps");
  inner_.lr = p.get<double>("inner_lr");
  inner_.scope = p.get<std::string>("adapt") == "all" ? AdaptScope::All : AdaptScope::Head;
  inner_.loss = {p.get<double>("adaptive_kappa"), p.get<double>("adaptive_alpha"), p.get<double>("adaptive_nu")};
  dihedral_ = p.get<std::string>("test_time_augmentation") == "dihedral";
  dihedral_support_ = p.get<std::string>("support_augmentation") == "dihedral";
  appearance_gamma_ = p.get<double>("appearance_gamma");
  part_contrast_ = p.get<double>("part_contrast");
  learning::setTorchThreads(p.get<int>("threads"));
  learning::seedTorch(std::uint64_t(p.get<std::int64_t>("init_seed")));
  // Drawn on the CPU whatever the device, so a seed gives the same initial weights everywhere.
  theta_ = net_->initialWeights();
  for (auto& t : theta_) t = t.to(device_);
  const auto ckpt = p.path("checkpoint");
  if (!ckpt.empty()) loadWeights(ckpt);
}

std::map<std::string, std::string> IgmlPolicy::checkpointSignature() const { return net_->config().signature(); }

void IgmlPolicy::loadWeights(const std::filesystem::path& file) {
  const learning::Checkpoint c = learning::loadCheckpoint(file);
  learning::requireMetadata(c, file, checkpointSignature());
  // IGML-P and IGML-PN share the architecture, so the signature alone accepts either's
  // weights; the variant says which one was meta-trained (every trainer-written file has it).
  const std::string own = variant_ == Variant::P ? "igml_p" : "igml_pn";
  if (c.metadata.count("variant") && c.meta("variant") != own)
    throw InputError(file.string() + ": checkpoint was meta-trained for " + c.meta("variant") + " but is loaded by " + own +
                     "; use the " + c.meta("variant") + " plugin or a " + own + " checkpoint");
  learning::NamedTensors named = net_->named(theta_);
  learning::copyTensorsInto(c, file, named, {"adam.", "inner_rate.", "average."});
  rates_.clear();
  const auto idx = adaptedIndices(*net_, inner_.scope);
  if (c.has("inner_rate.0")) {
    if (c.meta("adapt") != (inner_.scope == AdaptScope::All ? "all" : "head"))
      throw InputError(file.string() + ": checkpoint learned inner rates for adapt = '" + c.meta("adapt") +
                       "' but the configuration asks for adapt = '" +
                       (inner_.scope == AdaptScope::All ? "all" : "head") + "'");
    for (std::size_t k = 0; k < idx.size(); ++k)
      rates_.push_back(c.tensor("inner_rate." + std::to_string(k), file).to(device_, /*non_blocking=*/false, /*copy=*/true));
  }
  reset();
}

PolicyInfo IgmlPolicy::info() const {
  PolicyInfo i;
  i.encoding = MapEncoding::GraspPrimitives;
  i.branches = net_->config().branches;
  i.needs_support = true;
  return i;
}

std::pair<torch::Tensor, torch::Tensor> IgmlPolicy::supportTensors(const SupportSet& support) const {
  support.validate();
  std::vector<const RgbdImage*> images;
  std::vector<torch::Tensor> labels;
  const int nb = net_->config().branches;
  for (const SupportExample& ex : support.examples) {
    images.push_back(&ex.image);
    std::vector<std::optional<BranchLabel>> branches(nb);
    for (int b = 0; b < nb && b < int(ex.targets.size()); ++b)
      if (ex.targets[b]) branches[b] = BranchLabel{{ex.targets[b]->grasp}, ex.targets[b]->pose_known};
    labels.push_back(makeLabels(branches, cv::Size(ex.image.width(), ex.image.height()), labels_));
  }
  return {learning::imagesToBatch(images, input_).to(device_), torch::stack(labels).to(device_)};
}

torch::Tensor IgmlPolicy::supportMasks(const SupportSet& support, std::int64_t h, std::int64_t w) const {
  const int nb = net_->config().branches;
  torch::Tensor masks = torch::zeros({std::int64_t(support.examples.size()), nb, h, w});
  for (std::size_t i = 0; i < support.examples.size(); ++i) {
    const SupportExample& ex = support.examples[i];
    for (int b = 0; b < nb && b < int(ex.targets.size()); ++b) {
      if (!ex.targets[b] || ex.targets[b]->mask.empty()) continue;
      cv::Mat on, cells;
      cv::compare(ex.targets[b]->mask, 0, on, cv::CMP_NE);  // 255 on the object
      cv::resize(on, cells, cv::Size(int(w), int(h)), 0, 0, cv::INTER_AREA);
      for (int v = 0; v < int(h); ++v)
        for (int u = 0; u < int(w); ++u)
          if (cells.at<std::uint8_t>(v, u) >= 128) masks[std::int64_t(i)][b][v][u] = 1.0f;
    }
  }
  return masks;
}

PrimitiveChannels IgmlPolicy::primitiveChannels() const {
  return {net_->config().branches, labels_.layout.orientations, labels_.layout.widths};
}

void IgmlPolicy::adapt(const SupportSet& support) {
  const auto [x, y] = supportTensors(support);
  torch::Tensor views_x, views_y;  // the eight turned and mirrored views, where needed
  torch::Tensor views_masks;       // the targets' masks in those views (part contrast only)
  const PrimitiveChannels layout = primitiveChannels();
  const bool parts = appearance_gamma_ > 0 && part_contrast_ > 0;
  if (parts) {
    // The masks travel through the views as one more width channel per branch, which the
    // views turn with the image and leave otherwise as they are.
    const std::int64_t per = layout.orientations + layout.widths, nb = layout.branches;
    const torch::Tensor masks = supportMasks(support, y.size(2), y.size(3)).to(device_);
    std::vector<torch::Tensor> packed;
    for (std::int64_t b = 0; b < nb; ++b) {
      packed.push_back(y.narrow(1, b * per, per));
      packed.push_back(masks.narrow(1, b, 1));
    }
    PrimitiveChannels with_mask = layout;
    with_mask.widths += 1;
    torch::Tensor views_packed;
    std::tie(views_x, views_packed) = dihedralViews(x, torch::cat(packed, 1), with_mask);
    std::vector<torch::Tensor> labels, mask_views;
    for (std::int64_t b = 0; b < nb; ++b) {
      labels.push_back(views_packed.narrow(1, b * (per + 1), per));
      mask_views.push_back(views_packed.narrow(1, b * (per + 1) + per, 1));
    }
    views_y = torch::cat(labels, 1);
    views_masks = torch::cat(mask_views, 1);
  } else if (dihedral_support_ || appearance_gamma_ > 0) {
    std::tie(views_x, views_y) = dihedralViews(x, y, layout);
  }
  phi_ = igml::adapt(*net_, theta_, dihedral_support_ ? views_x : x, dihedral_support_ ? views_y : y, inner_,
                     /*create_graph=*/false, rates_)
             .weights;
  adapted_ = true;
  exemplars_.clear();
  other_parts_.clear();
  if (appearance_gamma_ > 0) {
    // Every view, so that a turned or mirrored query object still finds its match.
    const torch::Tensor f = features(views_x);
    exemplars_ = targetExemplars(f, views_y, layout);
    if (parts) other_parts_ = otherPartExemplars(f, views_y, views_masks, layout);
  }
}

torch::Tensor IgmlPolicy::features(const torch::Tensor& x) const {
  torch::NoGradGuard guard;
  const auto& w = adapted_ ? phi_ : theta_;
  if (net_->config().norm != Norm::Batch) return net_->features(x, w);
  // With batch statistics each image alone, as predict() passes the views one at a time.
  std::vector<torch::Tensor> one_by_one;
  for (std::int64_t i = 0; i < x.size(0); ++i) one_by_one.push_back(net_->features(x.narrow(0, i, 1), w));
  return torch::cat(one_by_one);
}

void IgmlPolicy::reset() {
  phi_.clear();
  exemplars_.clear();
  other_parts_.clear();
  adapted_ = false;
}

torch::Tensor IgmlPolicy::logits(const torch::Tensor& x) const {
  torch::NoGradGuard guard;
  return net_->forward(x, adapted_ ? phi_ : theta_);
}

GraspMaps IgmlPolicy::predict(const RgbdImage& image) { return predictBatch({&image}).front(); }

std::vector<GraspMaps> IgmlPolicy::predictBatch(const std::vector<const RgbdImage*>& images) {
  if (images.empty()) return {};
  bool same_size = true;
  for (const RgbdImage* im : images)
    same_size = same_size && im->width() == images[0]->width() && im->height() == images[0]->height();
  // With batch statistics a prediction depends on its batch, so each image goes alone, as one
  // image always did; images of different sizes cannot share a batch either.
  if (images.size() > 1 && (net_->config().norm == Norm::Batch || !same_size)) {
    std::vector<GraspMaps> out;
    for (const RgbdImage* im : images) out.push_back(predictBatch({im}).front());
    return out;
  }
  const torch::Tensor x = learning::imagesToBatch(images, input_).to(device_);
  const std::int64_t nb = net_->config().branches, per = labels_.layout.channels();
  const bool matching = !exemplars_.empty();
  // With appearance matching each view gives its weighted maps and then its weights, repeated
  // over each branch's channels so that the views' orientation remapping leaves them as they
  // are. Their mean over the views says how far the views agree on the best-looking cell.
  const auto view = [&](const torch::Tensor& in) {
    if (!matching) return torch::sigmoid(logits(in));
    torch::NoGradGuard guard;
    const torch::Tensor f = features(in);
    const torch::Tensor prob = torch::sigmoid(net_->head(f, phi_));
    const auto v = prob.size(0), h = prob.size(2), w = prob.size(3);
    const torch::Tensor weights =
        appearanceWeights(f, exemplars_, {appearance_gamma_, part_contrast_}, other_parts_).unsqueeze(2);  // [V, nb, 1, h, w]
    const torch::Tensor weighted = (prob.view({v, nb, per, h, w}) * weights).view(prob.sizes());
    return torch::cat({weighted, weights.expand({v, nb, per, h, w}).reshape({v, nb * per, h, w})}, 1);
  };
  PrimitiveChannels layout = primitiveChannels();
  if (matching) layout.branches *= 2;  // the weights travel as a second set of branches
  const torch::Tensor all =
      (dihedral_ ? dihedralAverage(x, layout, view, /*one_batch=*/net_->config().norm != Norm::Batch) : view(x))
          .to(torch::kCPU);
  std::vector<GraspMaps> result;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const torch::Tensor out = all[std::int64_t(i)];
    torch::Tensor p = out;
    if (matching) {
      const auto h = out.size(1), w = out.size(2);
      // Divide by the largest mean weight: where the views agree on the best-looking cell this
      // is 1; where they do not, the best cell's confidence is restored to what one view gives.
      const torch::Tensor mean_weights = out.narrow(0, nb * per, nb * per).view({nb, per, h, w}).select(1, 0);
      const torch::Tensor top = mean_weights.amax({1, 2}).clamp_min(1e-12).view({nb, 1, 1, 1});
      p = (out.narrow(0, 0, nb * per).view({nb, per, h, w}) / top).view({nb * per, h, w});
    }
    GraspMaps maps;
    maps.encoding = MapEncoding::GraspPrimitives;
    maps.layout = labels_.layout;
    maps.image_size = cv::Size(images[i]->width(), images[i]->height());
    for (int b = 0; b < nb; ++b) {
      std::vector<cv::Mat> channels;
      for (int c = 0; c < per; ++c) channels.push_back(learning::tensorToMat(p[b * per + c]));
      maps.branches.push_back(std::move(channels));
    }
    result.push_back(std::move(maps));
  }
  return result;
}

}  // namespace fewgrasp::igml

FEWGRASP_PLUGIN_ENTRY(registerPlugins) {
  using namespace fewgrasp::igml;
  registerPlugins.add<IgmlP>("igml_p", "1.0.0",
                             "IGML-P: meta-learned instance grasping, adapts from positives only (kappa = 0)",
                             IgmlPolicy::schema(Variant::P));
  registerPlugins.add<IgmlPN>("igml_pn", "1.0.0",
                              "IGML-PN: meta-learned instance grasping, adapts from positives and negatives",
                              IgmlPolicy::schema(Variant::PN));
}
