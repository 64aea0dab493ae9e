#include "kitchen_dispatcher/cloud_merge.h"

#include <gtest/gtest.h>
#include <sensor_msgs/point_cloud2_iterator.h>

using kitchen_dispatcher::cloudDataProblem;
using kitchen_dispatcher::concatenateClouds;
using kitchen_dispatcher::sameLayout;

namespace
{
sensor_msgs::PointCloud2 cloud(uint32_t width, uint32_t height, float first_x, const std::string& frame = "world")
{
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = frame;
  sensor_msgs::PointCloud2Modifier modifier(c);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(width * height);
  c.width = width;
  c.height = height;
  c.row_step = width * c.point_step;
  sensor_msgs::PointCloud2Iterator<float> x(c, "x");
  for (uint32_t i = 0; i < width * height; ++i, ++x)
    *x = first_x + static_cast<float>(i);
  return c;
}

std::vector<float> xs(const sensor_msgs::PointCloud2& c)
{
  std::vector<float> out;
  for (sensor_msgs::PointCloud2ConstIterator<float> x(c, "x"); x != x.end(); ++x)
    out.push_back(*x);
  return out;
}
}  // namespace

TEST(CloudMerge, AppendsEveryPointInOrderAsOneUnorganizedCloud)
{
  const sensor_msgs::PointCloud2 a = cloud(2, 2, 0.f), b = cloud(3, 1, 10.f, "other");
  sensor_msgs::PointCloud2 out;
  std::string error;
  ASSERT_TRUE(concatenateClouds({ &a, &b }, out, &error)) << error;
  EXPECT_EQ(out.height, 1u);
  EXPECT_EQ(out.width, 7u);
  EXPECT_EQ(out.header.frame_id, "world");
  EXPECT_EQ(xs(out), (std::vector<float>{ 0, 1, 2, 3, 10, 11, 12 }));
}

TEST(CloudMerge, RefusesMismatchedLayoutsAndShortData)
{
  const sensor_msgs::PointCloud2 a = cloud(2, 1, 0.f);
  sensor_msgs::PointCloud2 other_fields = cloud(2, 1, 0.f);
  other_fields.fields.pop_back();
  sensor_msgs::PointCloud2 short_data = cloud(2, 1, 0.f);
  short_data.data.resize(5);
  sensor_msgs::PointCloud2 out;
  std::string error;
  EXPECT_FALSE(concatenateClouds({ &a, &other_fields }, out, &error));
  EXPECT_NE(error.find("fields"), std::string::npos);
  EXPECT_FALSE(concatenateClouds({ &a, &short_data }, out, &error));
  EXPECT_NE(error.find("bytes"), std::string::npos);
  EXPECT_FALSE(concatenateClouds({}, out, &error));
  EXPECT_EQ(out.width, 0u);  // unchanged
}

TEST(CloudMerge, CloudDataProblemNamesShortData)
{
  EXPECT_EQ(cloudDataProblem(cloud(2, 1, 0.f)), "");
  sensor_msgs::PointCloud2 short_data = cloud(2, 1, 0.f);
  short_data.data.resize(5);
  EXPECT_EQ(cloudDataProblem(short_data), "5 bytes of data for 2 points of " + std::to_string(short_data.point_step) + " bytes");
}

TEST(CloudMerge, SameLayoutComparesFieldsNotSizes)
{
  EXPECT_TRUE(sameLayout(cloud(2, 1, 0.f), cloud(5, 3, 1.f)));
  sensor_msgs::PointCloud2 other_fields = cloud(2, 1, 0.f);
  other_fields.fields.pop_back();
  EXPECT_FALSE(sameLayout(cloud(2, 1, 0.f), other_fields));
}
