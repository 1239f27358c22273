#include "fewgrasp/world/renderer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"

namespace fewgrasp::world {

CameraModel topDownCamera(int width, int height, double fx, double fy, double cx, double cy,
                          const Eigen::Vector3d& position) {
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = fx;
  k.fy = fy;
  k.cx = cx;
  k.cy = cy;
  Eigen::Matrix3d r;
  // Columns: camera x = robot -y, camera y = robot -x, camera z = robot -z.
  r << 0, -1, 0,
      -1, 0, 0,
       0, 0, -1;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = position;
  return CameraModel(k, t);
}

CameraModel defaultCamera() { return topDownCamera(448, 448, 680, 680, 224, 224, {0.45, 0.0, 0.60}); }

bool NoiseOptions::enabled() const {
  return shadows || depth_noise_m > 0 || depth_hole_fraction > 0 || lighting > 0 || background_change;
}

void NoiseOptions::validate() const {
  std::ostringstream s;
  if (!(shadow_strength >= 0 && shadow_strength <= 1)) s << "noise.shadow_strength = " << shadow_strength << "; expected a value in [0, 1]; ";
  if (!(depth_noise_m >= 0 && depth_noise_m <= 0.05)) s << "noise.depth_noise_m = " << depth_noise_m << "; expected a value in [0, 0.05]; ";
  if (!(depth_hole_fraction >= 0 && depth_hole_fraction <= 0.5)) s << "noise.depth_hole_fraction = " << depth_hole_fraction << "; expected a value in [0, 0.5]; ";
  if (!(lighting >= 0 && lighting <= 1)) s << "noise.lighting = " << lighting << "; expected a value in [0, 1]; ";
  const auto m = s.str();
  if (!m.empty()) throw InputError(m.substr(0, m.size() - 2));
}

namespace {

// Deterministic lattice hash in [0, 1).
inline double hash01(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  std::uint64_t h = std::uint64_t(x) * 0x9E3779B97F4A7C15ULL ^ (std::uint64_t(y) + 0x632BE59BD9B4E019ULL) * 0xC2B2AE3D27D4EB4FULL;
  h ^= seed * 0x165667B19E3779F9ULL;
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 32;
  return double(h >> 11) * 0x1.0p-53;
}

// Smooth value noise in [0, 1) at coordinates given in feature units.
inline double valueNoise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int64_t(fx), iy = std::int64_t(fy);
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  const double a = hash01(ix, iy, seed), b = hash01(ix + 1, iy, seed);
  const double c = hash01(ix, iy + 1, seed), d = hash01(ix + 1, iy + 1, seed);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

inline cv::Vec3d mix(const cv::Vec3b& a, const cv::Vec3b& b, double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

cv::Vec3d textureColour(const Appearance& ap, const Eigen::Vector2d& q, const Eigen::Vector2d& centre) {
  switch (ap.texture) {
    case Texture::Solid: return mix(ap.primary, ap.primary, 0);
    case Texture::TwoTone: {
      const double s = (q - centre).dot(Eigen::Vector2d(std::cos(ap.stripe_angle_rad), std::sin(ap.stripe_angle_rad)));
      return mix(ap.primary, ap.secondary, s > 0 ? 1.0 : 0.0);
    }
    case Texture::Stripes: {
      const double s = q.dot(Eigen::Vector2d(std::cos(ap.stripe_angle_rad), std::sin(ap.stripe_angle_rad)));
      const double ph = s / ap.period_m;
      return mix(ap.primary, ap.secondary, (ph - std::floor(ph)) < 0.5 ? 0.0 : 1.0);
    }
    case Texture::Dots: {
      const double gx = q.x() / ap.period_m, gy = q.y() / ap.period_m;
      const double dx = gx - std::floor(gx) - 0.5, dy = gy - std::floor(gy) - 0.5;
      return mix(ap.primary, ap.secondary, dx * dx + dy * dy < 0.09 ? 1.0 : 0.0);
    }
    case Texture::Noise:
      return mix(ap.primary, ap.secondary, valueNoise(q.x() / ap.period_m, q.y() / ap.period_m, ap.pattern_seed));
  }
  return mix(ap.primary, ap.primary, 0);
}

struct Slice {
  int object;
  int part;
  double z;      // robot-frame height of the slice plane
  double f;      // height fraction within the part
  bool top;      // the part's top face (prisms)
};

// Fast robot -> pixel projection with the camera's rotation precomputed.
struct Projector {
  Eigen::Matrix3d rt;  // camera_from_robot rotation
  Eigen::Vector3d c;   // camera centre in the robot frame
  Eigen::Matrix3d r;   // robot_from_camera rotation
  double fx, fy, cx, cy;
  explicit Projector(const CameraModel& cam) {
    r = cam.robotFromCamera().linear();
    rt = r.transpose();
    c = cam.robotFromCamera().translation();
    const auto& k = cam.intrinsics();
    fx = k.fx; fy = k.fy; cx = k.cx; cy = k.cy;
  }
  Eigen::Vector2d project(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = rt * (p - c);
    return {fx * q.x() / q.z() + cx, fy * q.y() / q.z() + cy};
  }
  // Robot-frame ray direction through pixel (u, v), scaled so its camera-z component is 1.
  Eigen::Vector3d ray(double u, double v) const {
    return r * Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1.0);
  }
};

}  // namespace

Renderer::Renderer(CameraModel camera) : camera_(std::move(camera)) {
  const Eigen::Vector3d axis = camera_.robotFromCamera().linear().col(2);
  const double height = camera_.robotFromCamera().translation().z();
  if (!(axis.z() < -0.5) || !(height > 0.2)) {
    std::ostringstream s;
    s << "renderer camera: optical axis (" << axis.x() << ", " << axis.y() << ", " << axis.z()
      << ") at height " << height << " m; expected a camera above z = 0.2 m looking down (axis z < -0.5)";
    throw InputError(s.str());
  }
}

RenderResult Renderer::render(const Scene& scene) const {
  Rng unused(0);
  return render(scene, NoiseOptions{}, unused);
}

RenderResult Renderer::render(const Scene& scene, const NoiseOptions& noise, Rng& rng) const {
  if (scene.objects.size() > 254)
    throw UsageError("Renderer::render: " + std::to_string(scene.objects.size()) + " objects; at most 254");
  const auto& k = camera_.intrinsics();
  const int W = k.width, H = k.height;
  const Projector proj(camera_);

  // 1. Slices of every part, sorted by height: painting in that order is the z-buffer.
  std::vector<Slice> slices;
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
    const auto& o = scene.objects[oi];
    for (std::size_t pi = 0; pi < o.model->parts.size(); ++pi) {
      const Part& p = o.model->parts[pi];
      const double z0 = o.pose.base_z + p.profile.bottom_m;
      const double z1 = z0 + p.profile.height_m;
      double shift = 0;
      for (const auto& v : p.outline) {
        const Eigen::Vector2d a = proj.project(o.pose.toRobot(v, p.profile.bottom_m));
        const Eigen::Vector2d b = proj.project(o.pose.toRobot(v, p.profile.bottom_m + p.profile.height_m));
        shift = std::max(shift, (a - b).norm());
      }
      if (p.profile.kind == ProfileKind::Prism) {
        const int n = std::max(1, int(std::ceil(shift / 1.2)));
        for (int s = 0; s <= n; ++s) {
          const double f = double(s) / n;
          slices.push_back({int(oi), int(pi), z0 + (z1 - z0) * f, f, s == n});
        }
      } else {
        const int n = std::max(10, int(std::ceil(shift / 1.2)));
        for (int s = 0; s <= n; ++s) {
          const double f = 0.97 * double(s) / n;
          slices.push_back({int(oi), int(pi), z0 + (z1 - z0) * f, f, false});
        }
      }
    }
  }
  std::stable_sort(slices.begin(), slices.end(), [](const Slice& a, const Slice& b) { return a.z < b.z; });
  if (slices.size() >= 65535) throw UsageError("Renderer::render: scene too complex (more than 65534 slices)");

  cv::Mat sliceIndex(H, W, CV_16UC1, cv::Scalar(0));
  std::vector<cv::Mat> footprints(scene.objects.size());
  std::vector<cv::Rect> footprintRois(scene.objects.size());
  constexpr int kShift = 3;
  std::vector<std::vector<cv::Point>> poly(1);
  std::vector<std::vector<std::vector<cv::Point>>> topPolys(scene.objects.size());
  for (std::size_t si = 0; si < slices.size(); ++si) {
    const Slice& sl = slices[si];
    const auto& o = scene.objects[std::size_t(sl.object)];
    const Part& p = o.model->parts[std::size_t(sl.part)];
    poly[0].clear();
    for (const auto& v : p.crossSection(sl.f)) {
      const Eigen::Vector2d px = proj.project(o.pose.toRobot(v, sl.z - o.pose.base_z));
      poly[0].emplace_back(int(std::lround(px.x() * (1 << kShift))), int(std::lround(px.y() * (1 << kShift))));
    }
    cv::fillPoly(sliceIndex, poly, cv::Scalar(double(si + 1)), cv::LINE_8, kShift);
    topPolys[std::size_t(sl.object)].push_back(poly[0]);
  }

  // 2. Shade every pixel from its slice; depth from the ray-plane intersection.
  RenderResult out;
  out.image.camera = camera_;
  out.image.rgb.create(H, W, CV_8UC3);
  out.image.depth.create(H, W, CV_32FC1);
  out.instances.create(H, W, CV_8UC1);
  Scene::Table table = scene.table;
  if (noise.background_change) {
    table.primary = cv::Vec3b(uchar(rng.integer(40, 230)), uchar(rng.integer(40, 230)), uchar(rng.integer(40, 230)));
    table.secondary = table.primary * rng.uniform(0.6, 0.95);
    table.period_m = rng.uniform(0.01, 0.06);
    table.pattern_seed = std::uint32_t(rng.next());
  }
  std::vector<std::vector<Eigen::Vector2d>> centroids(scene.objects.size());
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi)
    for (const auto& p : scene.objects[oi].model->parts) centroids[oi].push_back(p.centroid());
  const Eigen::Vector3d C = proj.c;
  // The table's pattern is smooth over centimetres: evaluate it every 4 px and interpolate.
  cv::Mat tableRgb;
  {
    constexpr int kStep = 4;
    const int gw = W / kStep + 2, gh = H / kStep + 2;
    cv::Mat coarse(gh, gw, CV_32FC3);
    for (int gv = 0; gv < gh; ++gv)
      for (int gu = 0; gu < gw; ++gu) {
        const Eigen::Vector3d d = proj.ray(gu * kStep, gv * kStep);
        const Eigen::Vector3d p = C + ((0.0 - C.z()) / d.z()) * d;
        const double n = valueNoise(p.x() / table.period_m, p.y() / (table.period_m * 4), table.pattern_seed);
        const cv::Vec3d c = mix(table.primary, table.secondary, n);
        coarse.at<cv::Vec3f>(gv, gu) = cv::Vec3f(float(c[0]), float(c[1]), float(c[2]));
      }
    cv::Mat fine;
    cv::resize(coarse, fine, cv::Size(gw * kStep, gh * kStep), 0, 0, cv::INTER_LINEAR);
    // resize maps coarse sample i to fine pixel i*kStep + (kStep-1)/2; shift so they coincide.
    fine(cv::Rect((kStep - 1) / 2, (kStep - 1) / 2, W, H)).convertTo(tableRgb, CV_8UC3);
  }
  for (int v = 0; v < H; ++v) {
    const auto* sidx = sliceIndex.ptr<std::uint16_t>(v);
    auto* rgb = out.image.rgb.ptr<cv::Vec3b>(v);
    auto* dep = out.image.depth.ptr<float>(v);
    auto* ins = out.instances.ptr<std::uint8_t>(v);
    for (int u = 0; u < W; ++u) {
      const Eigen::Vector3d d = proj.ray(u, v);
      if (sidx[u] == 0) {
        rgb[u] = tableRgb.at<cv::Vec3b>(v, u);
        dep[u] = float((0.0 - C.z()) / d.z());
        ins[u] = 0;
        continue;
      }
      const Slice& sl = slices[sidx[u] - 1u];
      const auto& o = scene.objects[std::size_t(sl.object)];
      const Part& part = o.model->parts[std::size_t(sl.part)];
      const double t = (sl.z - C.z()) / d.z();
      const Eigen::Vector3d p = C + t * d;
      const Eigen::Vector2d q = o.pose.toObject(p.head<2>());
      const cv::Vec3d c = textureColour(part.appearance, q, centroids[std::size_t(sl.object)][std::size_t(sl.part)]);
      double shade;
      if (part.profile.kind == ProfileKind::Prism) shade = sl.top ? 1.0 : 0.72;
      else shade = 0.5 + 0.5 * std::pow(sl.f / 0.97, 0.6);
      rgb[u] = cv::Vec3b(cv::saturate_cast<uchar>(c[0] * shade), cv::saturate_cast<uchar>(c[1] * shade),
                         cv::saturate_cast<uchar>(c[2] * shade));
      dep[u] = float(t);
      ins[u] = std::uint8_t(sl.object + 1);
    }
  }

  // 3. Visibility: visible pixels against the footprint each object would have alone.
  out.visibility.assign(scene.objects.size(), {});
  {
    std::vector<int> counts(scene.objects.size() + 1, 0);
    for (int v = 0; v < H; ++v) {
      const auto* ins = out.instances.ptr<std::uint8_t>(v);
      for (int u = 0; u < W; ++u) counts[ins[u]]++;
    }
    cv::Mat scratch(H, W, CV_8UC1, cv::Scalar(0));
    for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
      out.visibility[oi].visible_px = counts[oi + 1];
      if (topPolys[oi].empty()) continue;
      cv::Rect box;
      for (const auto& pl : topPolys[oi]) {
        for (const auto& pt : pl) {
          const cv::Rect r(pt.x >> kShift, pt.y >> kShift, 1, 1);
          box = box.area() ? (box | r) : r;
        }
      }
      // fillPoly also sets boundary pixels, so widen the box by 2 px on every side.
      box = cv::Rect(box.x - 2, box.y - 2, box.width + 4, box.height + 4) & cv::Rect(0, 0, W, H);
      if (box.area() == 0) continue;
      // One call per slice: fillPoly with several polygons uses the even-odd rule, which would
      // cut overlapping slices out of each other.
      for (const auto& pl : topPolys[oi])
        cv::fillPoly(scratch, std::vector<std::vector<cv::Point>>{pl}, cv::Scalar(255), cv::LINE_8, kShift);
      out.visibility[oi].footprint_px = cv::countNonZero(scratch(box));
      scratch(box).setTo(0);
    }
  }

  // 4. Environmental noise.
  if (noise.enabled()) {
    cv::Mat& rgb = out.image.rgb;
    if (noise.shadows && !scene.objects.empty()) {
      // A soft shadow of each object's silhouette, offset away from a light up and to one side,
      // falling on whatever is lower than the caster.
      const double ang = rng.uniform(0, 2 * M_PI), len = rng.uniform(6, 14);
      const int sx = int(std::lround(len * std::cos(ang))), sy = int(std::lround(len * std::sin(ang)));
      cv::Mat casters(H, W, CV_32FC1, cv::Scalar(0));
      for (int v = 0; v < H; ++v) {
        const int v2 = v + sy;
        if (v2 < 0 || v2 >= H) continue;
        const auto* ins = out.instances.ptr<std::uint8_t>(v);
        const auto* dep = out.image.depth.ptr<float>(v);
        const auto* dep2 = out.image.depth.ptr<float>(v2);
        auto* cs = casters.ptr<float>(v2);
        for (int u = 0; u < W; ++u) {
          const int u2 = u + sx;
          if (ins[u] == 0 || u2 < 0 || u2 >= W) continue;
          if (dep2[u2] > dep[u] + 0.004f) cs[u2] = 1.0f;
        }
      }
      cv::blur(casters, casters, cv::Size(9, 9));
      for (int v = 0; v < H; ++v) {
        auto* px = rgb.ptr<cv::Vec3b>(v);
        const auto* cs = casters.ptr<float>(v);
        for (int u = 0; u < W; ++u) {
          const double g = 1.0 - noise.shadow_strength * cs[u];
          for (int c = 0; c < 3; ++c) px[u][c] = cv::saturate_cast<uchar>(px[u][c] * g);
        }
      }
    }
    if (noise.lighting > 0) {
      const double gain = 1.0 + noise.lighting * rng.uniform(-0.6, 0.6);
      const double ga = rng.uniform(0, 2 * M_PI), slope = noise.lighting * rng.uniform(0.2, 0.6);
      const cv::Vec3d tint(1 + noise.lighting * rng.uniform(-0.15, 0.15), 1 + noise.lighting * rng.uniform(-0.15, 0.15),
                           1 + noise.lighting * rng.uniform(-0.15, 0.15));
      for (int v = 0; v < H; ++v) {
        auto* px = rgb.ptr<cv::Vec3b>(v);
        for (int u = 0; u < W; ++u) {
          const double g = gain * (1.0 + slope * (((u - W / 2.0) * std::cos(ga) + (v - H / 2.0) * std::sin(ga)) / W));
          for (int c = 0; c < 3; ++c) px[u][c] = cv::saturate_cast<uchar>(px[u][c] * g * tint[c]);
        }
      }
    }
    if (noise.depth_noise_m > 0) {
      for (int v = 0; v < H; ++v) {
        auto* dep = out.image.depth.ptr<float>(v);
        for (int u = 0; u < W; ++u) dep[u] = float(dep[u] + rng.normal(0.0, noise.depth_noise_m));
      }
    }
    if (noise.depth_hole_fraction > 0) {
      // Holes in blobs of 2..7 px radius, the way stereo sensors drop reflective or edge pixels.
      const double target = noise.depth_hole_fraction * W * H;
      double covered = 0;
      while (covered < target) {
        const int r = int(rng.integer(2, 7));
        const int cu = int(rng.integer(0, W - 1)), cv_ = int(rng.integer(0, H - 1));
        cv::circle(out.image.depth, {cu, cv_}, r, cv::Scalar(0), cv::FILLED);
        covered += M_PI * r * r;
      }
    }
  }
  return out;
}

}  // namespace fewgrasp::world
