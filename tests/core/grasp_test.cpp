#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/grasp_maps.h"

using namespace fewgrasp;

TEST(GraspAngle, DistanceUsesHalfTurnSymmetry) {
  EXPECT_DOUBLE_EQ(graspAngleDistanceDeg(10, 170), 20);
  EXPECT_DOUBLE_EQ(graspAngleDistanceDeg(0, 180), 0);
  EXPECT_DOUBLE_EQ(graspAngleDistanceDeg(-30, 30), 60);
  EXPECT_DOUBLE_EQ(graspAngleDistanceDeg(45, 135), 90);
}

TEST(GraspAngle, WrapIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrapGraspAngleDeg(-30), 150);
  EXPECT_DOUBLE_EQ(wrapGraspAngleDeg(180), 0);
  EXPECT_DOUBLE_EQ(wrapGraspAngleDeg(365), 5);
}

TEST(PrimitiveLayout, PaperDefaults) {
  PrimitiveLayout l;
  EXPECT_EQ(l.channels(), 9);
  EXPECT_DOUBLE_EQ(l.orientationDeg(5), 150);
  EXPECT_DOUBLE_EQ(l.widthPx(0), 32);
  EXPECT_DOUBLE_EQ(l.widthPx(2), 96);
}

TEST(GraspMaps, ValidateCatchesWrongChannelCount) {
  GraspMaps m;
  m.image_size = {448, 448};
  m.branches.assign(2, std::vector<cv::Mat>(9, cv::Mat::zeros(28, 28, CV_32F)));
  EXPECT_NO_THROW(m.validate());
  EXPECT_DOUBLE_EQ(m.cellWidthPx(), 16.0);
  m.branches[1].pop_back();
  EXPECT_THROW(m.validate(), UsageError);
}
