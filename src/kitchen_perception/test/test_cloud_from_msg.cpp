// Fuzz test of cloudFromMsg, the one door from PointCloud2 into the pipeline: thousands of
// messages from a fixed seed with random layouts (field offsets, types, counts, strides,
// sizes, endianness, data lengths). A well-formed message must convert to exactly the points
// it was built from; a broken one must be refused with InputError. Built with AddressSanitizer
// (CMakeLists.txt), so a read outside the message data fails the test instead of passing by luck.
#include "kitchen_perception/ros/conversions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <random>

using kitchen_perception::Cloud;
using kitchen_perception::cloudFromMsg;
using kitchen_perception::InputError;
using sensor_msgs::PointField;

// ROS's libraries keep some allocations until exit; only out-of-bounds accesses matter here.
extern "C" const char* __asan_default_options()
{
  return "detect_leaks=0";
}

namespace
{
struct Truth
{
  std::vector<float> x, y, z;
  std::vector<std::uint32_t> colour;
};

/// A random well-formed message (little-endian, float32 x y z, rgb or rgba) and the values
/// it holds. Fields sit at random, possibly unaligned, non-overlapping offsets among padding
/// and unrelated fields; rows may be padded.
sensor_msgs::PointCloud2 wellFormed(std::mt19937& rng, Truth& truth)
{
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  sensor_msgs::PointCloud2 msg;
  msg.width = uniform(0, 3) == 0 ? 0 : uniform(1, 24);
  msg.height = msg.width == 0 ? uniform(0, 3) : uniform(1, 16);  // 1: unorganized
  std::vector<std::string> names = { "x", "y", "z", uniform(0, 1) ? "rgb" : "rgba" };
  if (uniform(0, 1))
    names.push_back("intensity");
  std::shuffle(names.begin(), names.end(), rng);
  std::uint32_t offset = 0;
  for (const std::string& name : names)
  {
    offset += uniform(0, 3) == 0 ? uniform(1, 5) : 0;  // padding, maybe unaligned
    PointField field;
    field.name = name;
    field.offset = offset;
    field.count = 1;
    field.datatype = name == "rgba" || (name == "rgb" && uniform(0, 1)) ? PointField::UINT32 : PointField::FLOAT32;
    msg.fields.push_back(field);
    offset += 4;
  }
  msg.point_step = offset + uniform(0, 8);
  msg.row_step = msg.width * msg.point_step + (uniform(0, 2) == 0 ? uniform(1, 16) : 0);
  msg.data.resize(static_cast<std::size_t>(msg.row_step) * msg.height);
  for (auto& byte : msg.data)
    byte = static_cast<std::uint8_t>(uniform(0, 255));  // padding holds garbage, never read as a value
  msg.is_dense = uniform(0, 1);

  const std::size_t n = static_cast<std::size_t>(msg.width) * msg.height;
  std::uniform_real_distribution<float> coordinate(-5.f, 5.f);
  truth = Truth();
  for (std::size_t i = 0; i < n; ++i)
  {
    truth.x.push_back(uniform(0, 20) == 0 ? std::numeric_limits<float>::quiet_NaN() : coordinate(rng));
    truth.y.push_back(coordinate(rng));
    truth.z.push_back(coordinate(rng));
    truth.colour.push_back(static_cast<std::uint32_t>(rng()));
  }
  for (std::size_t v = 0; v < msg.height; ++v)
    for (std::size_t u = 0; u < msg.width; ++u)
    {
      const std::size_t i = v * msg.width + u;
      std::uint8_t* point = msg.data.data() + v * msg.row_step + u * msg.point_step;
      for (const PointField& field : msg.fields)
      {
        const void* value = field.name == "x"   ? static_cast<const void*>(&truth.x[i])
                            : field.name == "y" ? static_cast<const void*>(&truth.y[i])
                            : field.name == "z" ? static_cast<const void*>(&truth.z[i])
                            : field.name == "intensity" ? nullptr
                                                        : static_cast<const void*>(&truth.colour[i]);
        if (value)
          std::memcpy(point + field.offset, value, 4);
      }
    }
  return msg;
}

void expectSameFloat(float actual, float expected)
{
  if (std::isnan(expected))
    EXPECT_TRUE(std::isnan(actual));
  else
    EXPECT_EQ(actual, expected);
}

/// One random defect; each makes the message one that must be refused.
void breakIt(std::mt19937& rng, sensor_msgs::PointCloud2& msg)
{
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  PointField& field = msg.fields[uniform(0, static_cast<int>(msg.fields.size()) - 1)];
  const bool used = field.name != "intensity";
  switch (uniform(0, 8))
  {
    case 0:
      msg.is_bigendian = true;
      break;
    case 1:  // data one or more bytes short or long
      msg.data.resize(uniform(0, 1) && !msg.data.empty() ? msg.data.size() - uniform(1, std::min<int>(8, msg.data.size()))
                                                         : msg.data.size() + uniform(1, 8));
      break;
    case 2:  // rows claimed shorter than their points
      if (msg.width > 0 && msg.point_step > 0)
      {
        msg.row_step = msg.width * msg.point_step - 1;
        msg.data.resize(static_cast<std::size_t>(msg.row_step) * msg.height);
      }
      else
        msg.is_bigendian = true;
      break;
    case 3:  // an offset past the point, or one that wraps a 32-bit sum
      if (!used)
        msg.is_bigendian = true;
      field.offset = uniform(0, 1) ? msg.point_step - uniform(0, 3) : std::numeric_limits<std::uint32_t>::max() - uniform(0, 3);
      break;
    case 4:  // wrong type
      if (!used)
        msg.is_bigendian = true;
      field.datatype = std::vector<std::uint8_t>{ PointField::INT8, PointField::UINT16, PointField::FLOAT64,
                                                  PointField::INT32, 0, 9 }[uniform(0, 5)];
      break;
    case 5:  // a count other than one
      if (!used)
        msg.is_bigendian = true;
      field.count = uniform(0, 1) ? 0 : uniform(2, 1000);
      break;
    case 6:  // the field missing or misnamed
      if (!used)
        msg.is_bigendian = true;
      field.name = uniform(0, 1) ? "" : field.name + "_";
      break;
    case 7:  // more points than any camera has, with no data behind them
      msg.width = 100000 + uniform(0, 100000);
      msg.height = 100000;
      break;
    default:  // a point step smaller than the fields in it
      msg.point_step = uniform(0, 3);
      msg.row_step = msg.width * msg.point_step;
      msg.data.resize(static_cast<std::size_t>(msg.row_step) * msg.height);
  }
}

TEST(CloudFromMsgFuzz, WellFormedRandomLayoutsConvertToTheirValues)
{
  std::mt19937 rng(20261213);
  Truth truth;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const sensor_msgs::PointCloud2 msg = wellFormed(rng, truth);
    Cloud cloud;
    ASSERT_NO_THROW(cloud = cloudFromMsg(msg)) << "trial " << trial;
    ASSERT_EQ(cloud.width, msg.width);
    ASSERT_EQ(cloud.height, msg.height);
    ASSERT_EQ(cloud.size(), truth.x.size());
    EXPECT_EQ(cloud.is_dense, static_cast<bool>(msg.is_dense));
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
      expectSameFloat(cloud[i].x, truth.x[i]);
      expectSameFloat(cloud[i].y, truth.y[i]);
      expectSameFloat(cloud[i].z, truth.z[i]);
      ASSERT_EQ(cloud[i].rgba, truth.colour[i]) << "trial " << trial << " point " << i;
    }
  }
}

TEST(CloudFromMsg, UnorganizedCloudConvertsToItsPointsInOrder)
{
  // A filtered or merged cloud: one row of points, which the stages lay out on a pixel grid.
  std::mt19937 rng(17);
  Truth truth;
  sensor_msgs::PointCloud2 msg;
  do
    msg = wellFormed(rng, truth);
  while (msg.height < 2);
  // The rows end to end, their padding dropped: the points in the same order.
  std::vector<std::uint8_t> row;
  for (std::uint32_t v = 0; v < msg.height; ++v)
    row.insert(row.end(), msg.data.begin() + v * msg.row_step,
               msg.data.begin() + v * msg.row_step + msg.width * msg.point_step);
  msg.width *= msg.height;
  msg.height = 1;
  msg.row_step = msg.width * msg.point_step;
  msg.data = row;
  const Cloud cloud = cloudFromMsg(msg);
  ASSERT_EQ(cloud.width, msg.width);
  ASSERT_EQ(cloud.height, 1u);
  ASSERT_EQ(cloud.size(), truth.x.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
  {
    expectSameFloat(cloud[i].x, truth.x[i]);
    expectSameFloat(cloud[i].y, truth.y[i]);
    expectSameFloat(cloud[i].z, truth.z[i]);
    ASSERT_EQ(cloud[i].rgba, truth.colour[i]) << "point " << i;
  }
}

TEST(CloudFromMsgFuzz, BrokenMessagesAreRefusedWithAReason)
{
  std::mt19937 rng(8);
  Truth truth;
  for (int trial = 0; trial < 3000; ++trial)
  {
    sensor_msgs::PointCloud2 msg = wellFormed(rng, truth);
    breakIt(rng, msg);
    try
    {
      cloudFromMsg(msg);
      ADD_FAILURE() << "trial " << trial << ": a broken message was converted";
    }
    catch (const InputError& e)
    {
      EXPECT_GT(std::strlen(e.what()), 10u);
    }
  }
}

TEST(CloudFromMsgFuzz, RandomBytesEverywhereNeverCrash)
{
  // Headers drawn with no structure at all: most are refused, the few accepted convert in bounds.
  std::mt19937 rng(99);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int accepted = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    sensor_msgs::PointCloud2 msg;
    msg.width = uniform(0, 6);
    msg.height = uniform(0, 6);
    msg.point_step = uniform(0, 24);
    msg.row_step = std::max(0, static_cast<int>(msg.width * msg.point_step) + uniform(-2, 4));
    msg.is_bigendian = uniform(0, 9) == 0;
    msg.data.resize(std::max(0, static_cast<int>(msg.row_step * msg.height) + (uniform(0, 4) == 0 ? uniform(-3, 3) : 0)));
    for (const char* name : { "x", "y", "z", "rgb", "rgba" })
      if (uniform(0, 5) > 0)
      {
        PointField field;
        field.name = name;
        field.offset = uniform(0, 9) == 0 ? std::numeric_limits<std::uint32_t>::max() - uniform(0, 4) : uniform(0, 24);
        field.datatype = uniform(0, 2) ? PointField::FLOAT32 : uniform(0, 9);
        field.count = uniform(0, 3) ? 1 : uniform(0, 4);
        msg.fields.push_back(field);
      }
    try
    {
      const Cloud cloud = cloudFromMsg(msg);
      ++accepted;
      EXPECT_EQ(cloud.size(), static_cast<std::size_t>(msg.width) * msg.height);
    }
    catch (const InputError&)
    {
    }
  }
  EXPECT_GT(accepted, 0);  // the generator does reach the conversion itself
}
}  // namespace
