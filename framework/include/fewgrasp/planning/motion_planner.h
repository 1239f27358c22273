#pragma once
/// @file The planner kind: collision-free arm motions for executors.
///
/// The request and result types are defined by the planning module (issue: UR5 planning);
/// this header fixes only the plugin interface so the core can build and pass one to an
/// executor without knowing which planner it is.
#include "fewgrasp/plugin/plugin_api.h"

namespace fewgrasp {

/// A motion planner. Executors downcast to the planning module's concrete interface.
class MotionPlanner : public plugin::PluginBase {
 public:
  using Interface = MotionPlanner;
  ~MotionPlanner() override;
  /// Planner name and settings, one line, for reports.
  virtual std::string describe() const = 0;
};

}  // namespace fewgrasp

namespace fewgrasp::plugin {
template <> struct KindOf<MotionPlanner> { static constexpr PluginKind value = PluginKind::Planner; };
}  // namespace fewgrasp::plugin
