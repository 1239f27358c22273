// The Cornell and Jacquard annotation and point-cloud files (dataset/import.h): parsed strictly,
// every malformed line reported with its file, line, text and what was expected.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fewgrasp/core/error.h"
#include "fewgrasp/dataset/import.h"

namespace fs = std::filesystem;

namespace fewgrasp::dataset {
namespace {

std::vector<std::string> readLines(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot be read");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  return lines;
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; }

// Whole-token number; "NaN" parses (Cornell has some), trailing garbage does not.
bool parseNumber(const std::string& token, double& out) {
  if (token.empty()) return false;
  char* end = nullptr;
  out = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  if (sep == ' ') {
    std::istringstream s(line);
    for (std::string t; s >> t;) out.push_back(t);
  } else {
    std::string cur;
    for (char ch : line) {
      if (ch == sep) {
        out.push_back(cur);
        cur.clear();
      } else if (ch != ' ' && ch != '\t') {
        cur += ch;
      }
    }
    out.push_back(cur);
  }
  return out;
}

[[noreturn]] void bad(const fs::path& file, std::size_t line, const std::string& text, const std::string& expected) {
  throw InputError(file.string() + ":" + std::to_string(line) + ": '" + text + "'; expected " + expected);
}

}  // namespace

std::vector<PlanarGrasp> readCornellRectangles(const fs::path& file, std::size_t* nan_rectangles) {
  const auto lines = readLines(file);
  std::vector<std::pair<std::size_t, std::array<double, 2>>> corners;  // (line, x y)
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (blank(lines[i])) continue;
    const auto t = split(lines[i], ' ');
    std::array<double, 2> p{};
    if (t.size() != 2 || !parseNumber(t[0], p[0]) || !parseNumber(t[1], p[1]))
      bad(file, i + 1, lines[i], "two numbers 'x y' (a corner of a grasp rectangle, pixels)");
    if (std::isinf(p[0]) || std::isinf(p[1])) bad(file, i + 1, lines[i], "finite pixel coordinates");
    corners.push_back({i + 1, p});
  }
  if (corners.size() % 4 != 0)
    throw InputError(file.string() + ": " + std::to_string(corners.size()) + " corner lines; expected four per rectangle "
                     "(a multiple of 4)");
  std::vector<PlanarGrasp> out;
  for (std::size_t r = 0; r < corners.size(); r += 4) {
    bool nan = false;
    for (std::size_t k = 0; k < 4; ++k) nan = nan || std::isnan(corners[r + k].second[0]) || std::isnan(corners[r + k].second[1]);
    if (nan) {
      if (nan_rectangles) ++*nan_rectangles;
      continue;
    }
    const auto& p0 = corners[r].second;
    const auto& p1 = corners[r + 1].second;
    PlanarGrasp g;
    for (std::size_t k = 0; k < 4; ++k) {
      g.x += corners[r + k].second[0] / 4;
      g.y += corners[r + k].second[1] / 4;
    }
    // p0 -> p1 is the closing direction; image v points down, the format's angles go up.
    const double dx = p1[0] - p0[0], dy = p1[1] - p0[1];
    g.width_px = std::hypot(dx, dy);
    if (g.width_px <= 0)
      throw InputError(file.string() + ":" + std::to_string(corners[r].first) + ": rectangle with p0 = p1; expected "
                       "its first edge to have a length (the opening)");
    g.angle_deg = wrapGraspAngleDeg(std::atan2(-dy, dx) * 180.0 / M_PI);
    out.push_back(g);
  }
  return out;
}

std::vector<PlanarGrasp> readJacquardGrasps(const fs::path& file) {
  const auto lines = readLines(file);
  std::vector<PlanarGrasp> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (blank(lines[i])) continue;
    const auto t = split(lines[i], ';');
    double v[5];
    bool ok = t.size() == 5;
    for (std::size_t k = 0; ok && k < 5; ++k) ok = parseNumber(t[k], v[k]) && std::isfinite(v[k]);
    if (!ok) bad(file, i + 1, lines[i], "five finite numbers 'x;y;theta;opening;jaw' (pixels, degrees)");
    if (v[3] <= 0) bad(file, i + 1, lines[i], "an opening > 0 px (the fourth field)");
    PlanarGrasp g;
    g.x = v[0];
    g.y = v[1];
    g.angle_deg = wrapGraspAngleDeg(-v[2]);
    g.width_px = v[3];
    out.push_back(g);
  }
  return out;
}

cv::Mat readCornellPointCloud(const fs::path& file, cv::Size size) {
  const auto lines = readLines(file);
  cv::Mat depth(size, CV_32FC1, cv::Scalar(0));
  bool data = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (!data) {
      if (l.rfind("FIELDS", 0) == 0) {
        const auto t = split(l, ' ');
        if (t.size() != 6 || t[1] != "x" || t[2] != "y" || t[3] != "z" || t[5] != "index")
          bad(file, i + 1, l, "'FIELDS x y z rgb index' (Cornell's PCD v.7 point clouds)");
      }
      if (l.rfind("DATA", 0) == 0) {
        if (l.find("ascii") == std::string::npos) bad(file, i + 1, l, "'DATA ascii'");
        data = true;
      }
      continue;
    }
    if (blank(l)) continue;
    const auto t = split(l, ' ');
    double v[5];
    bool ok = t.size() == 5;
    for (std::size_t k = 0; ok && k < 5; ++k) ok = parseNumber(t[k], v[k]);
    if (!ok) bad(file, i + 1, l, "five numbers 'x y z rgb index'");
    const double index = v[4];
    if (!(index >= 0) || index != std::floor(index) || index >= double(size.area()))
      bad(file, i + 1, l, "an index in [0, " + std::to_string(size.area()) + ") (row * " + std::to_string(size.width) +
                              " + column)");
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) continue;  // no reading there
    const int idx = int(index);
    depth.at<float>(idx / size.width, idx % size.width) = float(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) / 1000.0);
  }
  if (!data) throw InputError(file.string() + ": no 'DATA ascii' line; expected a PCD v.7 point cloud");
  return depth;
}

}  // namespace fewgrasp::dataset
