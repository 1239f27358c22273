#pragma once
/// @file The policy kind: adapts to a support set and predicts grasp maps for a scene.
#include <string>

#include "fewgrasp/core/grasp_maps.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/core/support_set.h"
#include "fewgrasp/plugin/plugin_api.h"

namespace fewgrasp {

/// What a policy can do, for pipelines and decoders to check before running.
struct PolicyInfo {
  MapEncoding encoding = MapEncoding::GraspPrimitives;
  int branches = 2;               ///< object branches it predicts (o1, o2)
  bool needs_support = true;      ///< false for indiscriminate policies (e.g. GR-ConvNet)
};

/// A grasp policy. Instances are used from one thread at a time.
class Policy : public plugin::PluginBase {
 public:
  using Interface = Policy;
  ~Policy() override;
  virtual PolicyInfo info() const = 0;
  /// Fast adaptation on the demonstrations; replaces any earlier adaptation.
  /// Policies without support (info().needs_support == false) ignore it.
  virtual void adapt(const SupportSet& support) = 0;
  /// Back to the meta-policy (indiscriminate grasping).
  virtual void reset() = 0;
  /// Grasp maps for one observation, from the current (adapted or not) weights.
  virtual GraspMaps predict(const RgbdImage& image) = 0;
};

}  // namespace fewgrasp

namespace fewgrasp::plugin {
template <> struct KindOf<Policy> { static constexpr PluginKind value = PluginKind::Policy; };
}  // namespace fewgrasp::plugin
