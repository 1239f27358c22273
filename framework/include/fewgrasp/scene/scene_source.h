#pragma once
/// @file The scene kind: where episodes come from (a synthetic world, a recorded dataset).
#include <cstddef>
#include <cstdint>
#include <memory>

#include "fewgrasp/plugin/plugin_api.h"
#include "fewgrasp/scene/environment.h"

namespace fewgrasp {

/// A source of episodes. Episode i with seed s is the same every time it is opened.
class SceneSource : public plugin::PluginBase {
 public:
  using Interface = SceneSource;
  ~SceneSource() override;
  virtual std::size_t episodeCount() const = 0;
  /// Opens episode `index` (0-based); throws UsageError if out of range.
  virtual std::unique_ptr<Environment> open(std::size_t index, std::uint64_t seed) = 0;
};

}  // namespace fewgrasp

namespace fewgrasp::plugin {
template <> struct KindOf<SceneSource> { static constexpr PluginKind value = PluginKind::SceneSource; };
}  // namespace fewgrasp::plugin
