// Exceptions, cameras, RGB-D images, grasps, support sets and grasp maps.
#include <cstring>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "fewgrasp/core/camera.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/grasp_maps.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/core/support_set.h"
#include "fewgrasp/pipeline/diagnostics.h"
#include "fewgrasp/plugin/registry.h"

namespace fewgrasp::python {
namespace {

std::string encodingName(MapEncoding e) {
  return e == MapEncoding::GraspPrimitives ? "grasp_primitives" : "quality_angle_width";
}

MapEncoding parseEncoding(const std::string& s) {
  if (s == "grasp_primitives") return MapEncoding::GraspPrimitives;
  if (s == "quality_angle_width") return MapEncoding::QualityAngleWidth;
  throw py::value_error("encoding '" + s + "'; expected 'grasp_primitives' or 'quality_angle_width'");
}

// (B, C, h, w) float32 copy of every branch.
py::array mapsArray(const GraspMaps& maps) {
  const py::ssize_t b = py::ssize_t(maps.branches.size());
  const py::ssize_t c = b ? py::ssize_t(maps.branches[0].size()) : 0;
  py::array_t<float> out(std::vector<py::ssize_t>{b, c, maps.rows(), maps.cols()});
  float* dst = out.mutable_data();
  for (const auto& branch : maps.branches)
    for (const cv::Mat& channel : branch) {
      const cv::Mat m = channel.isContinuous() ? channel : channel.clone();
      std::memcpy(dst, m.data, m.total() * sizeof(float));
      dst += m.total();
    }
  return out;
}

GraspMaps mapsFromArray(const py::array& array, std::pair<int, int> image_size, const std::string& encoding,
                        int orientations, int widths, double max_width_px, double width_scale_px) {
  if (array.ndim() != 4 || !array.dtype().is(py::dtype::of<float>()))
    throw py::value_error("maps: got " + describeArray(array) + "; expected float32 of shape (branches, channels, h, w)");
  GraspMaps maps;
  maps.encoding = parseEncoding(encoding);
  maps.layout.orientations = orientations;
  maps.layout.widths = widths;
  maps.layout.max_width_px = max_width_px;
  maps.width_scale_px = width_scale_px;
  maps.image_size = cv::Size(image_size.first, image_size.second);
  auto c = py::array_t<float, py::array::c_style>::ensure(array);
  const int rows = int(array.shape(2)), cols = int(array.shape(3));
  const float* src = c.data();
  for (py::ssize_t b = 0; b < array.shape(0); ++b) {
    maps.branches.emplace_back();
    for (py::ssize_t ch = 0; ch < array.shape(1); ++ch) {
      cv::Mat m(rows, cols, CV_32FC1);
      std::memcpy(m.data, src, m.total() * sizeof(float));
      src += m.total();
      maps.branches.back().push_back(m);
    }
  }
  maps.validate();
  return maps;
}

std::string graspRepr(const PlanarGrasp& g) {
  return "PlanarGrasp(x=" + std::to_string(g.x) + ", y=" + std::to_string(g.y) + ", angle_deg=" +
         std::to_string(g.angle_deg) + ", width_px=" + std::to_string(g.width_px) + ", score=" + std::to_string(g.score) + ")";
}

}  // namespace

void bindCore(py::module_& m) {
  // Exceptions: Error is every fewgrasp exception; bad input and misuse are ValueErrors too.
  // pybind11 tries translators newest first, so the most derived is registered last.
  static py::exception<Exception> error(m, "Error", PyExc_RuntimeError);
  static py::exception<InputError> input_error(m, "InputError", error.ptr());
  static py::exception<UsageError> usage_error(m, "UsageError", error.ptr());
  static py::exception<ValidationError> validation_error(m, "ValidationError", input_error.ptr());
  static py::exception<plugin::PluginError> plugin_error(m, "PluginError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const plugin::PluginError& e) {
      plugin_error(e.what());
    } catch (const ValidationError& e) {
      validation_error(e.what());
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const UsageError& e) {
      usage_error(e.what());
    } catch (const Exception& e) {
      error(e.what());
    }
  });

  py::class_<CameraModel>(m, "Camera", "Pinhole camera with its pose in the robot base frame (OpenCV axes)")
      .def(py::init([](double fx, double fy, double cx, double cy, int width, int height, const py::object& pose) {
             PinholeIntrinsics k{fx, fy, cx, cy, width, height};
             const Eigen::Isometry3d t = pose.is_none() ? Eigen::Isometry3d::Identity()
                                                        : isometryFromArray(py::array::ensure(pose), "robot_from_camera");
             return CameraModel(k, t);
           }),
           py::arg("fx"), py::arg("fy"), py::arg("cx"), py::arg("cy"), py::arg("width"), py::arg("height"),
           py::arg("robot_from_camera") = py::none(),
           "Intrinsics in pixels; robot_from_camera: (4, 4) or (3, 4) T_robot<-camera in metres (default identity)")
      .def_property_readonly("fx", [](const CameraModel& c) { return c.intrinsics().fx; })
      .def_property_readonly("fy", [](const CameraModel& c) { return c.intrinsics().fy; })
      .def_property_readonly("cx", [](const CameraModel& c) { return c.intrinsics().cx; })
      .def_property_readonly("cy", [](const CameraModel& c) { return c.intrinsics().cy; })
      .def_property_readonly("width", [](const CameraModel& c) { return c.intrinsics().width; })
      .def_property_readonly("height", [](const CameraModel& c) { return c.intrinsics().height; })
      .def_property_readonly("robot_from_camera", [](const CameraModel& c) { return arrayFromIsometry(c.robotFromCamera()); })
      .def("pixel_to_robot",
           [](const CameraModel& c, double u, double v, double depth_m) { return arrayFromVector(c.pixelToRobot(u, v, depth_m)); },
           py::arg("u"), py::arg("v"), py::arg("depth_m"), "Robot-frame point (m) seen at pixel (u, v) at depth z")
      .def("robot_to_pixel",
           [](const CameraModel& c, const py::array& p) { return arrayFromVector(c.robotToPixel(vectorFromArray(p, 3, "point"))); },
           py::arg("point"));

  py::class_<RgbdImage>(m, "RgbdImage", "RGB (uint8, H x W x 3) and depth (float32, metres) with their camera")
      .def(py::init([](const py::array& rgb, const py::array& depth, const CameraModel& camera) {
             RgbdImage im;
             im.rgb = rgbFromArray(rgb, "rgb");
             im.depth = depthFromArray(depth, "depth");
             im.camera = camera;
             im.validate();
             return im;
           }),
           py::arg("rgb"), py::arg("depth"), py::arg("camera"))
      .def_property_readonly("rgb", [](const RgbdImage& im) { return arrayFromMat(im.rgb); }, "copy, uint8 (H, W, 3)")
      .def_property_readonly("depth", [](const RgbdImage& im) { return arrayFromMat(im.depth); }, "copy, float32 (H, W) metres")
      .def_readonly("camera", &RgbdImage::camera)
      .def_property_readonly("width", &RgbdImage::width)
      .def_property_readonly("height", &RgbdImage::height);

  py::class_<PlanarGrasp>(m, "PlanarGrasp",
                          "4-DoF grasp in pixels: angle_deg = closing direction in [0, 180), counter-clockwise from +u")
      .def(py::init([](double x, double y, double angle_deg, double width_px, double score) {
             return PlanarGrasp{x, y, angle_deg, width_px, score};
           }),
           py::arg("x"), py::arg("y"), py::arg("angle_deg"), py::arg("width_px"), py::arg("score") = 0.0)
      .def_readwrite("x", &PlanarGrasp::x)
      .def_readwrite("y", &PlanarGrasp::y)
      .def_readwrite("angle_deg", &PlanarGrasp::angle_deg)
      .def_readwrite("width_px", &PlanarGrasp::width_px)
      .def_readwrite("score", &PlanarGrasp::score)
      .def("__repr__", &graspRepr);

  py::class_<InstanceGrasp>(m, "InstanceGrasp", "Robot-frame grasp IG_r: position (m), yaw about base z, width (m), score")
      .def(py::init([](const py::array& position, double yaw_rad, double width_m, double score) {
             InstanceGrasp g;
             g.position = vectorFromArray(position, 3, "position");
             g.yaw_rad = yaw_rad;
             g.width_m = width_m;
             g.score = score;
             return g;
           }),
           py::arg("position"), py::arg("yaw_rad"), py::arg("width_m"), py::arg("score") = 0.0)
      .def_property_readonly("position", [](const InstanceGrasp& g) { return arrayFromVector(g.position); })
      .def_readonly("yaw_rad", &InstanceGrasp::yaw_rad)
      .def_readonly("width_m", &InstanceGrasp::width_m)
      .def_readonly("score", &InstanceGrasp::score);

  py::class_<DecodedGrasp>(m, "DecodedGrasp", "A decoder's grasp: its branch, in pixels and in the robot frame")
      .def_readonly("branch", &DecodedGrasp::branch)
      .def_readonly("pixel", &DecodedGrasp::pixel)
      .def_readonly("robot", &DecodedGrasp::robot)
      .def_property_readonly("second_point_px",
                             [](const DecodedGrasp& g) -> py::object {
                               if (!g.second_point_px) return py::none();
                               return arrayFromVector(*g.second_point_px);
                             })
      .def_readonly("object_angle_deg", &DecodedGrasp::object_angle_deg)
      .def("__repr__", [](const DecodedGrasp& g) { return "DecodedGrasp(branch=" + std::to_string(g.branch) + ", " + graspRepr(g.pixel) + ")"; });

  py::class_<DemonstratedGrasp>(m, "Demonstration", "One demonstrated grasp of one target in one support image")
      .def(py::init([](const PlanarGrasp& grasp, const py::object& mask, const py::object& p2, bool pose_known) {
             DemonstratedGrasp d;
             d.grasp = grasp;
             d.pose_known = pose_known;
             if (!mask.is_none()) d.mask = maskFromArray(py::array::ensure(mask), "mask");
             if (!p2.is_none()) d.second_point_px = vectorFromArray(py::array::ensure(p2), 2, "p2");
             return d;
           }),
           py::arg("grasp"), py::arg("mask") = py::none(), py::arg("p2") = py::none(), py::arg("pose_known") = true,
           "mask: optional (H, W) uint8/bool of the object; p2: optional second point [x, y] in pixels")
      .def_readonly("grasp", &DemonstratedGrasp::grasp)
      .def_readonly("pose_known", &DemonstratedGrasp::pose_known)
      .def_property_readonly("mask", [](const DemonstratedGrasp& d) -> py::object {
        if (d.mask.empty()) return py::none();
        return arrayFromMat(d.mask);
      });

  py::class_<SupportExample>(m, "SupportExample", "One support image with a demonstration (or None) per branch")
      .def(py::init([](const RgbdImage& image, const std::vector<std::optional<DemonstratedGrasp>>& targets) {
             for (const auto& t : targets)
               if (t && !t->mask.empty() && t->mask.size() != image.rgb.size())
                 throw py::value_error("SupportExample: a demonstration's mask is " + std::to_string(t->mask.cols) + "x" +
                                       std::to_string(t->mask.rows) + "; expected the image's " +
                                       std::to_string(image.width()) + "x" + std::to_string(image.height()));
             return SupportExample{image, targets};
           }),
           py::arg("image"), py::arg("targets"))
      .def_readonly("image", &SupportExample::image)
      .def_readonly("targets", &SupportExample::targets);

  py::class_<SupportSet>(m, "SupportSet", "The k shots that define an instance-grasping task")
      .def(py::init([](const std::vector<SupportExample>& examples, const std::string& task_id) {
             SupportSet s{task_id, examples};
             s.validate();
             return s;
           }),
           py::arg("examples"), py::arg("task_id") = "")
      .def_readonly("task_id", &SupportSet::task_id)
      .def_readonly("examples", &SupportSet::examples)
      .def_property_readonly("branches", &SupportSet::branches)
      .def("__len__", [](const SupportSet& s) { return s.examples.size(); });

  py::class_<GraspMaps>(m, "GraspMaps", "A policy's per-branch maps (docs/architecture.md)")
      .def_static("from_array", &mapsFromArray, py::arg("maps"), py::arg("image_size"),
                  py::arg("encoding") = "grasp_primitives", py::arg("orientations") = 6, py::arg("widths") = 3,
                  py::arg("max_width_px") = 96.0, py::arg("width_scale_px") = 150.0,
                  "Maps from a float32 (branches, channels, h, w) array; image_size = (width, height) they cover")
      .def("to_array", &mapsArray, "float32 copy of shape (branches, channels, h, w)")
      .def_property_readonly("encoding", [](const GraspMaps& g) { return encodingName(g.encoding); })
      .def_property_readonly("image_size", [](const GraspMaps& g) { return std::make_pair(g.image_size.width, g.image_size.height); })
      .def_property_readonly("orientations", [](const GraspMaps& g) { return g.layout.orientations; })
      .def_property_readonly("widths", [](const GraspMaps& g) { return g.layout.widths; })
      .def_property_readonly("max_width_px", [](const GraspMaps& g) { return g.layout.max_width_px; })
      .def_property_readonly("width_scale_px", [](const GraspMaps& g) { return g.width_scale_px; })
      .def_property_readonly("branches", [](const GraspMaps& g) { return g.branches.size(); }, "number of branches")
      .def_property_readonly("shape", [](const GraspMaps& g) {
        return py::make_tuple(g.branches.size(), g.branches.empty() ? 0 : g.branches[0].size(), g.rows(), g.cols());
      });

  m.def("grasp_angle_distance_deg", &graspAngleDistanceDeg, py::arg("a_deg"), py::arg("b_deg"),
        "Smallest difference of two grasp angles with 180-degree symmetry, in [0, 90]");
}

}  // namespace fewgrasp::python
