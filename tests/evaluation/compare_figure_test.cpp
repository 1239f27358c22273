// Task figures of fewgrasp compare: text stays readable inside the figure.
#include <gtest/gtest.h>

#include "fewgrasp/evaluation/compare_figure.h"

namespace fewgrasp::evaluation {
namespace {

TEST(CompareFigure, LongPolicyLabelsAreShrunkToStayInsideTheFigure) {
  TaskFigure f;
  f.title = "test1/task_000 (N)";
  f.query.rgb = cv::Mat(448, 448, CV_8UC3, cv::Scalar(120, 120, 120));
  f.truths = {{}, {}};
  FigureRow row;
  row.label = "Template matching with a rather long configuration name, 5-shot";
  f.rows = {row};
  const cv::Mat fig = renderTaskFigure(f);
  ASSERT_FALSE(fig.empty());
  // Clipped text would run into the right edge: its last columns must be background only.
  int dark = 0;
  for (int y = 0; y < fig.rows; ++y)
    for (int x = fig.cols - 4; x < fig.cols; ++x) {
      const cv::Vec3b p = fig.at<cv::Vec3b>(y, x);
      dark += (p[0] < 200 || p[1] < 200 || p[2] < 200) ? 1 : 0;
    }
  EXPECT_EQ(dark, 0);
}

}  // namespace
}  // namespace fewgrasp::evaluation
