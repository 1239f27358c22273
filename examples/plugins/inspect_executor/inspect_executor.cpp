// `inspect`: a manipulation-free task that shows what the robot would grasp.
//
// It adapts the policy on the demonstrations, predicts and decodes grasps in the current
// view, draws them onto the picture (a circle at the grasp point, a line along the closing
// direction, as in the paper's Fig. 3) and, when the scene knows the truth, checks each
// branch's best grasp against the true grasp points. Useful before letting an arm move.
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include <fewgrasp/executor/executor.h>
#include <fewgrasp/plugin/plugin_api.h>

using namespace fewgrasp;

namespace {

/// Draws a 4-DoF grasp: circle at the centre, a line of the opening width across it.
void drawGrasp(cv::Mat& rgb, const PlanarGrasp& g, const cv::Scalar& colour) {
  const double a = g.angle_deg * M_PI / 180.0;
  const cv::Point2d d(std::cos(a) * g.width_px / 2, -std::sin(a) * g.width_px / 2);
  const cv::Point2d c(g.x, g.y);
  cv::line(rgb, c - d, c + d, colour, 2, cv::LINE_AA);
  cv::circle(rgb, c, 5, colour, 2, cv::LINE_AA);
}

/// Adapts, predicts, decodes and draws; succeeds when every branch's best grasp is confident
/// and (where truth is known) close to a true grasp.
class InspectExecutor : public Executor {
 public:
  explicit InspectExecutor(const plugin::Params& p)
      : shots_(p.get<int>("shots")), threshold_(p.get<double>("threshold")),
        tolerance_px_(p.get<double>("tolerance_px")), draw_(p.get<bool>("draw")) {}

  static plugin::ParamSchema schema() {
    plugin::ParamSchema s;
    s.integer("shots", 5, "support images used for adaptation").range(1, 5);
    s.number("threshold", 0.5, "confidence a grasp needs to count as found").range(0.0, 1.0);
    s.number("tolerance_px", 32.0, "largest distance in pixels to a true grasp point").atLeast(0.0);
    s.flag("draw", true, "write a PNG per episode with the decoded grasps");
    return s;
  }

  EpisodeResult run(ExecutionContext& ctx) override {
    EpisodeResult r;
    if (ctx.policy.info().needs_support) ctx.policy.adapt(ctx.environment.support(shots_));
    const RgbdImage view = ctx.environment.observe();
    const std::vector<DecodedGrasp> grasps = ctx.decoder.decode(ctx.policy.predict(view), view);
    const std::vector<TargetTruth> truth = ctx.environment.truth();

    int found = 0, correct = 0, branches = 0;
    double worst_error = 0;
    cv::Mat picture = view.rgb.clone();
    for (int b = 0; b < ctx.policy.info().branches; ++b) {
      ++branches;
      const DecodedGrasp* best = nullptr;
      for (const auto& g : grasps)
        if (g.branch == b && (!best || g.pixel.score > best->pixel.score)) best = &g;
      if (!best || best->pixel.score < threshold_) continue;
      ++found;
      double error = std::numeric_limits<double>::infinity();
      for (const auto& t : truth)
        if (t.branch == b)
          for (const auto& tg : t.grasps) error = std::min(error, std::hypot(tg.x - best->pixel.x, tg.y - best->pixel.y));
      const bool ok = truth.empty() || error <= tolerance_px_;
      correct += ok ? 1 : 0;
      if (std::isfinite(error)) worst_error = std::max(worst_error, error);
      drawGrasp(picture, best->pixel, ok ? cv::Scalar(40, 220, 40) : cv::Scalar(230, 40, 40));
    }
    r.success = found == branches && correct == branches;
    r.metrics = {{"found", double(found)}, {"correct", double(correct)}, {"worst_error_px", worst_error}};
    r.message = std::to_string(found) + "/" + std::to_string(branches) + " targets found, " +
                std::to_string(correct) + " at the right place";
    if (draw_) ctx.report.addFigure("inspect_" + std::to_string(ctx.episode_index), picture);
    return r;
  }

 private:
  int shots_;
  double threshold_, tolerance_px_;
  bool draw_;
};

}  // namespace

FEWGRASP_PLUGIN_ENTRY(reg) {
  reg.add<InspectExecutor>("inspect", "1.0.0",
                           "Adapt, predict and decode without moving; draw the grasps and check them against truth",
                           InspectExecutor::schema());
}
