#pragma once
/// @file Copies between numpy arrays and fewgrasp's OpenCV and Eigen values, with one-line
/// errors that name the argument, the dtype and shape given, and the ones expected.
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <pybind11/numpy.h>

namespace fewgrasp::python {

namespace py = pybind11;

/// An RGB image: a uint8 array of shape (H, W, 3), R-G-B order; copied. ValueError otherwise.
cv::Mat rgbFromArray(const py::array& array, const std::string& name);
/// A depth image in metres: float32 or float64 of shape (H, W) (float64 is converted); copied.
cv::Mat depthFromArray(const py::array& array, const std::string& name);
/// A mask: uint8 or bool of shape (H, W), non-zero on the object; copied as CV_8UC1 (0 / 255).
cv::Mat maskFromArray(const py::array& array, const std::string& name);
/// One map: float32 of shape (h, w); copied as CV_32FC1.
cv::Mat mapFromArray(const py::array& array, const std::string& name);

/// A copy of an image as a numpy array: (H, W) or (H, W, C), the Mat's element type.
py::array arrayFromMat(const cv::Mat& mat);

/// A rigid transform from a (4, 4) or (3, 4) float array (rows of [R | t]); ValueError if the
/// shape is wrong or R is not a rotation (to 1e-6).
Eigen::Isometry3d isometryFromArray(const py::array& array, const std::string& name);
/// The transform as a (4, 4) float64 array.
py::array arrayFromIsometry(const Eigen::Isometry3d& t);

/// A fixed-size float vector from any sequence of `n` numbers; ValueError otherwise.
Eigen::VectorXd vectorFromArray(const py::array& array, int n, const std::string& name);
/// A vector as a float64 numpy array.
py::array arrayFromVector(const Eigen::VectorXd& v);

/// "float64 of shape (480, 640, 3)" for messages.
std::string describeArray(const py::array& array);

}  // namespace fewgrasp::python
