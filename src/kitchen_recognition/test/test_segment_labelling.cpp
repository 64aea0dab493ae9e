// cloudFromRgbd (depth_image_proc's point_cloud_xyzrgb) and labelSegment
// (ground-truth names of segments) on small synthetic input.
#include "kitchen_recognition/segment_labelling.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace kitchen_recognition;

TEST(cloudFromRgbd, BackProjectsLikeDepthImageProc)
{
  cv::Mat depth(4, 6, CV_16UC1, cv::Scalar(0)), bgr(4, 6, CV_8UC3, cv::Scalar(10, 20, 30));
  depth.at<std::uint16_t>(3, 5) = 2000;
  const Intrinsics k{ 365.0, 360.0, 2.5, 1.5 };
  const Cloud::Ptr cloud = cloudFromRgbd(depth, bgr, k);
  ASSERT_EQ(cloud->width, 6u);
  ASSERT_EQ(cloud->height, 4u);
  EXPECT_FALSE(cloud->is_dense);
  const PointT& p = (*cloud)(5, 3);
  EXPECT_FLOAT_EQ(p.z, 2.0f);
  EXPECT_NEAR(p.x, (5 - 2.5) * 2.0 / 365.0, 1e-6);
  EXPECT_NEAR(p.y, (3 - 1.5) * 2.0 / 360.0, 1e-6);
  EXPECT_EQ(p.r, 30);
  EXPECT_EQ(p.b, 10);
  EXPECT_TRUE(std::isnan((*cloud)(0, 0).z));  // no return: NaN, colour kept
  EXPECT_EQ((*cloud)(0, 0).g, 20);
}

TEST(cloudFromRgbd, RefusesMismatchedImages)
{
  const cv::Mat depth(4, 6, CV_16UC1, cv::Scalar(1000)), small(3, 6, CV_8UC3), grey(4, 6, CV_8UC1);
  const Intrinsics k{ 365.0, 365.0, 3, 2 };
  EXPECT_THROW(cloudFromRgbd(depth, small, k), InputError);
  EXPECT_THROW(cloudFromRgbd(depth, grey, k), InputError);
  EXPECT_THROW(cloudFromRgbd(depth, cv::Mat(4, 6, CV_8UC3), Intrinsics{}), InputError);
}

namespace
{
/// A 10 x 1 cloud: points 0-5 inside a 10 cm box at (1, 0, 1), 6-9 far away.
Cloud segmentCloud()
{
  Cloud cloud(10, 1);
  for (int i = 0; i < 10; ++i)
  {
    PointT& p = cloud[std::size_t(i)];
    p.x = i < 6 ? 1.0f + 0.01f * float(i - 3) : 3.0f;
    p.y = 0;
    p.z = 1.0f;
  }
  return cloud;
}
}  // namespace

TEST(labelSegment, NamesTheBoxHoldingMostPoints)
{
  const Cloud cloud = segmentCloud();
  GroundTruthBox box;
  box.label = "mug";
  box.shape = Shape::kCylinder;
  box.world_from_box.translation() = Eigen::Vector3f(1, 0, 1);
  box.dimensions = Eigen::Vector3f::Constant(0.1f);
  const SegmentTruth mostly_in = labelSegment(cloud, { 0, 1, 2, 3, 4, 5, 6 }, { box });
  EXPECT_EQ(mostly_in.label, "mug");
  EXPECT_EQ(mostly_in.shape, Shape::kCylinder);
  EXPECT_NEAR(mostly_in.fraction, 6.0 / 7.0, 1e-6);
  EXPECT_EQ(mostly_in.points, 7);
}

TEST(labelSegment, MostlyOutsideIsBackgroundWithItsOverlap)
{
  const Cloud cloud = segmentCloud();
  GroundTruthBox box;
  box.label = "mug";
  box.world_from_box.translation() = Eigen::Vector3f(1, 0, 1);
  box.dimensions = Eigen::Vector3f::Constant(0.1f);
  const SegmentTruth arm = labelSegment(cloud, { 0, 6, 7, 8, 9 }, { box });
  EXPECT_EQ(arm.label, kBackgroundLabel);
  EXPECT_EQ(arm.overlap, "mug");
  EXPECT_NEAR(arm.fraction, 0.2, 1e-6);
  EXPECT_EQ(labelSegment(cloud, { 6, 7 }, {}).label, kBackgroundLabel);
  EXPECT_THROW(labelSegment(cloud, { 10 }, { box }), InputError);
}
