#include "fewgrasp/serve/demonstration.h"

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"

namespace fewgrasp::serve {
namespace {

constexpr float kDepthStepM = 0.004f;  // largest depth change between neighbours on one object

bool inside(const cv::Mat& m, int x, int y) { return x >= 0 && y >= 0 && x < m.cols && y < m.rows; }

std::string at(const ClickedGrasp& g) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.1f, %.1f)", g.x, g.y);
  return buf;
}

}  // namespace

cv::Mat objectMaskAt(const RgbdImage& image, const cv::Mat& instances, cv::Point2d p, double radius_px) {
  const int x = int(std::lround(p.x)), y = int(std::lround(p.y));
  if (!inside(image.depth, x, y)) return {};
  if (!instances.empty()) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (inside(instances, x + dx, y + dy))
          if (const int k = instances.at<std::uint8_t>(y + dy, x + dx); k > 0) return instances == k;
    return {};
  }
  if (image.depth.at<float>(y, x) <= 0.f) return {};
  cv::Mat flood(image.depth.rows + 2, image.depth.cols + 2, CV_8UC1, cv::Scalar(0));
  cv::Mat depth = image.depth.clone();
  cv::floodFill(depth, flood, cv::Point(x, y), cv::Scalar(0), nullptr, cv::Scalar(kDepthStepM), cv::Scalar(kDepthStepM),
                8 | cv::FLOODFILL_MASK_ONLY | (255 << 8));
  cv::Mat mask = flood(cv::Rect(1, 1, image.depth.cols, image.depth.rows)).clone();
  cv::Mat disk(mask.size(), CV_8UC1, cv::Scalar(0));
  cv::circle(disk, cv::Point(x, y), std::max(1, int(std::lround(radius_px))), cv::Scalar(255), cv::FILLED);
  mask &= disk;
  mask.setTo(0, image.depth <= 0.f);
  return mask;
}

dataset::SupportDatasetSpec supportSpecOf(const Demonstration& demo, const Recording& recording) {
  if (demo.shots.empty()) throw InputError("demonstration '" + demo.name + "': no frame demonstrated; expected at least one");
  dataset::SupportDatasetSpec spec;
  spec.name = demo.name;
  spec.split = demo.split;
  spec.camera = recording.camera();
  spec.clutter = demo.clutter;
  for (int b = 0; b < 2; ++b) {
    spec.objects.push_back({demo.targets[b].object_id, demo.targets[b].family, ""});
    spec.target_points[b] = demo.targets[b].point;
  }
  for (const auto& shot : demo.shots) {
    dataset::ExampleData e;
    e.id = shot.stem;
    e.clutter = demo.clutter;
    e.image = recording.image(shot.stem);
    const cv::Mat instances = recording.instances(shot.stem);
    std::array<cv::Mat, 2> masks;
    for (int b = 0; b < 2; ++b) {
      const ClickedGrasp& g = shot.targets[b];
      const std::string who = "frame '" + shot.stem + "', o" + std::to_string(b + 1);
      if (!(g.x >= 0 && g.y >= 0 && g.x <= e.image.width() - 1 && g.y <= e.image.height() - 1))
        throw InputError(who + ": grasp " + at(g) + " is outside the image");
      masks[b] = objectMaskAt(e.image, instances, {g.x, g.y}, 2.0 * std::max(g.width_px, 20.0));
      if (masks[b].empty() || cv::countNonZero(masks[b]) == 0)
        throw InputError(who + ": grasp " + at(g) + " is on no object (" +
                         (instances.empty() ? "no depth reading there" : "background of the instance map") + ")");
    }
    const auto onMask = [](const cv::Mat& m, const ClickedGrasp& g) {
      return m.at<std::uint8_t>(int(std::lround(g.y)), int(std::lround(g.x))) != 0;
    };
    if (onMask(masks[0], shot.targets[1]) || onMask(masks[1], shot.targets[0]))
      throw InputError("frame '" + shot.stem + "': o1 " + at(shot.targets[0]) + " and o2 " + at(shot.targets[1]) +
                       " lie on one object; expected a grasp on each of two objects");
    masks[1] &= ~masks[0];  // each pixel belongs to one object
    for (int b = 0; b < 2; ++b) {
      const ClickedGrasp& g = shot.targets[b];
      dataset::ObjectLabel o;
      o.object_id = demo.targets[b].object_id;
      o.family = demo.targets[b].family;
      o.branch = b;
      o.instance = b + 1;
      o.mask = masks[b];
      dataset::GraspLabel l;
      l.grasp.x = g.x;
      l.grasp.y = g.y;
      l.grasp.angle_deg = g.angle_deg;
      l.grasp.width_px = g.width_px;
      l.part = demo.targets[b].part;
      l.point = demo.targets[b].point;
      l.second_point_px = g.p2;
      o.grasps = {l};
      o.target_grasps = {l};
      e.objects.push_back(std::move(o));
    }
    spec.support.push_back(std::move(e));
  }
  return spec;
}

}  // namespace fewgrasp::serve
