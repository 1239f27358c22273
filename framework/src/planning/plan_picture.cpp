#include "fewgrasp/planning/plan_picture.h"

#include <opencv2/imgproc.hpp>

namespace fewgrasp::planning {

namespace {

/// Maps metres in a view to pixels of a panel.
struct View {
  cv::Rect panel;
  double u0, v0, scale;  // pixel of world (a, b) = (u0 + scale * a, v0 - scale * b)
  cv::Point px(double a, double b) const {
    return {int(std::lround(panel.x + u0 + scale * a)), int(std::lround(panel.y + v0 - scale * b))};
  }
};

const cv::Scalar kLegColours[] = {{230, 80, 60}, {240, 170, 30}, {120, 120, 120}, {60, 170, 80},
                                  {50, 120, 230}, {150, 80, 200}, {120, 120, 120}};

}  // namespace

cv::Mat drawPlan(const collision::CollisionWorld& world, const PickPlacePlan& plan, const Eigen::Vector2d& wx,
                 const Eigen::Vector2d& wy) {
  const int w = 700, h = 700;
  cv::Mat img(h, 2 * w, CV_8UC3, cv::Scalar(250, 250, 250));
  // Top view: robot x up the image, y to the left (as seen from above, from behind the robot).
  // Shown: x in [-0.35, 0.85], y in [-0.7, 0.5]. Side view: x to the right, z up.
  const double scale = w / 1.2;
  View top{cv::Rect(0, 0, w, h), 0.5 * w, 0, scale};
  View side{cv::Rect(w, 0, w, h), 0.3 * scale, 0.85 * h, scale};
  auto topPx = [&](const Eigen::Vector3d& p) { return cv::Point(int(std::lround(w * 0.5 - scale * (p.y() + 0.1))),
                                                                  int(std::lround(h - scale * (p.x() + 0.35)))); };
  auto sidePx = [&](const Eigen::Vector3d& p) { return side.px(p.x(), p.z()); };
  (void)top;
  const cv::Scalar obstacle(180, 180, 190), outline(90, 90, 100), text(20, 20, 20);
  // Obstacles: top view as footprints (table skipped: it is the background), side as outlines.
  for (const auto& b : world.obstacles()) {
    const bool table = b.name == "table";
    std::vector<cv::Point> top_poly;
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d corner(((c == 1 || c == 2) ? 0.5 : -0.5) * b.size.x(), (c >= 2 ? 0.5 : -0.5) * b.size.y(), 0.5 * b.size.z());
      top_poly.push_back(topPx(b.pose * corner));
    }
    if (!table) {
      cv::fillConvexPoly(img, top_poly, obstacle, cv::LINE_AA);
      cv::polylines(img, top_poly, true, outline, 1, cv::LINE_AA);
    }
    const Eigen::AlignedBox3d bb = b.bounds();
    cv::rectangle(img, sidePx({bb.min().x(), 0, bb.max().z()}), sidePx({bb.max().x(), 0, bb.min().z()}),
                  table ? cv::Scalar(215, 200, 170) : obstacle, cv::FILLED);
    cv::rectangle(img, sidePx({bb.min().x(), 0, bb.max().z()}), sidePx({bb.max().x(), 0, bb.min().z()}), outline, 1);
  }
  // Workspace seen by the camera.
  cv::rectangle(img, topPx({wx[1], wy[0], 0}), topPx({wx[0], wy[1], 0}), cv::Scalar(60, 140, 60), 1, cv::LINE_AA);
  cv::line(img, sidePx({wx[0], 0, 0}), sidePx({wx[1], 0, 0}), cv::Scalar(60, 140, 60), 2);
  // The arm: joint origins of the chain and the TCP, at the start, the grasp and the end.
  const robot::RobotModel& model = world.model();
  auto drawArm = [&](const ArmJoints& q, double opening, const cv::Scalar& colour) {
    robot::RobotData data(model);
    robot::forwardKinematics(model, data, q, opening);
    std::vector<Eigen::Vector3d> chain;
    for (int i = model.tcpIndex(); i >= 0; i = model.links()[i].parent) chain.push_back(data.link_poses[i].translation());
    for (std::size_t k = 1; k < chain.size(); ++k) {
      cv::line(img, topPx(chain[k - 1]), topPx(chain[k]), colour, 3, cv::LINE_AA);
      cv::line(img, sidePx(chain[k - 1]), sidePx(chain[k]), colour, 3, cv::LINE_AA);
    }
    for (const auto& p : chain) {
      cv::circle(img, topPx(p), 4, colour, cv::FILLED, cv::LINE_AA);
      cv::circle(img, sidePx(p), 4, colour, cv::FILLED, cv::LINE_AA);
    }
  };
  if (!plan.legs.empty()) {
    drawArm(plan.legs.front().points.front().q, plan.legs.front().points.front().opening, cv::Scalar(120, 120, 120));
    for (const auto& leg : plan.legs)
      if (leg.name == "close") drawArm(leg.points.front().q, leg.points.front().opening, cv::Scalar(40, 40, 40));
    drawArm(plan.legs.back().points.back().q, plan.legs.back().points.back().opening, cv::Scalar(170, 170, 170));
  }
  // TCP path, one colour per leg, with a legend.
  int legend_y = 24;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const auto& leg = plan.legs[i];
    const cv::Scalar colour = kLegColours[i % 7];
    for (std::size_t k = 1; k < leg.points.size(); ++k) {
      const Eigen::Vector3d a = robot::tcpPose(model, leg.points[k - 1].q).translation();
      const Eigen::Vector3d b = robot::tcpPose(model, leg.points[k].q).translation();
      cv::line(img, topPx(a), topPx(b), colour, 2, cv::LINE_AA);
      cv::line(img, sidePx(a), sidePx(b), colour, 2, cv::LINE_AA);
    }
    cv::line(img, {w + 12, legend_y - 5}, {w + 40, legend_y - 5}, colour, 3);
    cv::putText(img, leg.name, {w + 48, legend_y}, cv::FONT_HERSHEY_SIMPLEX, 0.5, text, 1, cv::LINE_AA);
    legend_y += 20;
  }
  cv::putText(img, "top view (x up, y left)", {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, text, 1, cv::LINE_AA);
  cv::putText(img, "side view (x right, z up)", {w + 10, h - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.55, text, 1, cv::LINE_AA);
  cv::putText(img, plan.ok() ? "plan: success" : "plan failed: " + toString(plan.status), {10, h - 12},
              cv::FONT_HERSHEY_SIMPLEX, 0.55, plan.ok() ? cv::Scalar(30, 120, 30) : cv::Scalar(200, 30, 30), 1, cv::LINE_AA);
  cv::line(img, {w, 0}, {w, h}, cv::Scalar(200, 200, 200), 1);
  return img;
}

}  // namespace fewgrasp::planning
