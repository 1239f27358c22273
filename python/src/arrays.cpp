#include "arrays.h"

#include <cmath>
#include <cstring>
#include <sstream>

#include <pybind11/pybind11.h>

namespace fewgrasp::python {

std::string describeArray(const py::array& array) {
  std::ostringstream s;
  s << py::str(array.dtype()).cast<std::string>() << " of shape (";
  for (py::ssize_t i = 0; i < array.ndim(); ++i) s << (i ? ", " : "") << array.shape(i);
  s << (array.ndim() == 1 ? ",)" : ")");
  return s.str();
}

namespace {

[[noreturn]] void wrong(const std::string& name, const py::array& array, const std::string& expected) {
  throw py::value_error(name + ": got " + describeArray(array) + "; expected " + expected);
}

// Copies a C-contiguous view of `array` (already of the right dtype) into a new Mat.
template <typename T>
cv::Mat copyInto(const py::array& array, int rows, int cols, int type) {
  auto c = py::array_t<T, py::array::c_style>::ensure(array);
  cv::Mat out(rows, cols, type);
  std::memcpy(out.data, c.data(), out.total() * out.elemSize());
  return out;
}

}  // namespace

cv::Mat rgbFromArray(const py::array& array, const std::string& name) {
  const std::string expected = "uint8 of shape (H, W, 3), R-G-B order";
  if (array.ndim() != 3 || array.shape(2) != 3 || array.shape(0) < 1 || array.shape(1) < 1) wrong(name, array, expected);
  if (!array.dtype().is(py::dtype::of<std::uint8_t>())) wrong(name, array, expected);
  return copyInto<std::uint8_t>(array, int(array.shape(0)), int(array.shape(1)), CV_8UC3);
}

cv::Mat depthFromArray(const py::array& array, const std::string& name) {
  const std::string expected = "float32 or float64 of shape (H, W), metres, 0 = no reading";
  if (array.ndim() != 2 || array.shape(0) < 1 || array.shape(1) < 1) wrong(name, array, expected);
  const int rows = int(array.shape(0)), cols = int(array.shape(1));
  if (array.dtype().is(py::dtype::of<float>())) return copyInto<float>(array, rows, cols, CV_32FC1);
  if (array.dtype().is(py::dtype::of<double>())) {
    cv::Mat d = copyInto<double>(array, rows, cols, CV_64FC1), f;
    d.convertTo(f, CV_32FC1);
    return f;
  }
  wrong(name, array, expected);
}

cv::Mat maskFromArray(const py::array& array, const std::string& name) {
  const std::string expected = "uint8 or bool of shape (H, W), non-zero on the object";
  if (array.ndim() != 2 || array.shape(0) < 1 || array.shape(1) < 1) wrong(name, array, expected);
  const int rows = int(array.shape(0)), cols = int(array.shape(1));
  cv::Mat m;
  if (array.dtype().is(py::dtype::of<std::uint8_t>())) m = copyInto<std::uint8_t>(array, rows, cols, CV_8UC1);
  else if (array.dtype().is(py::dtype::of<bool>())) m = copyInto<bool>(array, rows, cols, CV_8UC1);
  else wrong(name, array, expected);
  return m != 0;  // 0 / 255, as the dataset reader makes masks
}

cv::Mat mapFromArray(const py::array& array, const std::string& name) {
  const std::string expected = "float32 of shape (h, w)";
  if (array.ndim() != 2 || array.shape(0) < 1 || array.shape(1) < 1) wrong(name, array, expected);
  if (!array.dtype().is(py::dtype::of<float>())) wrong(name, array, expected);
  return copyInto<float>(array, int(array.shape(0)), int(array.shape(1)), CV_32FC1);
}

py::array arrayFromMat(const cv::Mat& mat) {
  if (mat.empty()) return py::array_t<float>(std::vector<py::ssize_t>{0, 0});
  const cv::Mat m = mat.isContinuous() ? mat : mat.clone();
  std::vector<py::ssize_t> shape = {m.rows, m.cols};
  if (m.channels() > 1) shape.push_back(m.channels());
  py::dtype dtype;
  switch (m.depth()) {
    case CV_8U: dtype = py::dtype::of<std::uint8_t>(); break;
    case CV_16U: dtype = py::dtype::of<std::uint16_t>(); break;
    case CV_32S: dtype = py::dtype::of<std::int32_t>(); break;
    case CV_32F: dtype = py::dtype::of<float>(); break;
    case CV_64F: dtype = py::dtype::of<double>(); break;
    default: throw py::type_error("image of OpenCV depth " + std::to_string(m.depth()) + " has no numpy dtype here");
  }
  py::array out(dtype, shape);
  std::memcpy(out.mutable_data(), m.data, m.total() * m.elemSize());
  return out;
}

Eigen::Isometry3d isometryFromArray(const py::array& array, const std::string& name) {
  const std::string expected = "a (4, 4) or (3, 4) array of numbers: rows of [R | t], R a rotation, t in metres";
  if (array.ndim() != 2 || array.shape(1) != 4 || (array.shape(0) != 3 && array.shape(0) != 4)) wrong(name, array, expected);
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!a) wrong(name, array, expected);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int r = 0; r < int(array.shape(0)); ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = a.at(r, c);
  const Eigen::Matrix3d rot = m.topLeftCorner<3, 3>();
  if (!m.allFinite() || (rot * rot.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || rot.determinant() < 0)
    throw py::value_error(name + ": its top-left 3x3 block is not a rotation; expected " + expected);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rot;
  t.translation() = m.topRightCorner<3, 1>();
  return t;
}

py::array arrayFromIsometry(const Eigen::Isometry3d& t) {
  py::array_t<double> out(std::vector<py::ssize_t>{4, 4});
  auto o = out.mutable_unchecked<2>();
  const Eigen::Matrix4d m = t.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) o(r, c) = m(r, c);
  return out;
}

Eigen::VectorXd vectorFromArray(const py::array& array, int n, const std::string& name) {
  const std::string expected = std::to_string(n) + " finite numbers";
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!a || a.ndim() != 1 || a.shape(0) != n) wrong(name, array, expected);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = a.at(i);
  if (!v.allFinite()) throw py::value_error(name + ": holds NaN or infinity; expected " + expected);
  return v;
}

py::array arrayFromVector(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::memcpy(out.mutable_data(), v.data(), std::size_t(v.size()) * sizeof(double));
  return out;
}

}  // namespace fewgrasp::python
