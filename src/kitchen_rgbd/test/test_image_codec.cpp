#include "kitchen_rgbd/image_codec.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

using kitchen_rgbd::decodeCompressed;
using kitchen_rgbd::DecodeError;

class ImageCodecTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    depth = cv::Mat(424, 512, CV_16UC1);
    cv::randu(depth, 0, 4500);
    colour = cv::Mat(424, 512, CV_8UC3, cv::Scalar(20, 120, 230));
  }

  static std::vector<uint8_t> encoded(const cv::Mat& image, const std::string& extension)
  {
    std::vector<uint8_t> data;
    cv::imencode(extension, image, data);
    return data;
  }

  cv::Mat depth, colour;
};

TEST_F(ImageCodecTest, PngDepthDecodesLosslessly)
{
  const auto decoded = decodeCompressed(encoded(depth, ".png"), "16UC1; png compressed");
  EXPECT_EQ(decoded.encoding, "16UC1");
  EXPECT_EQ(cv::countNonZero(decoded.image != depth), 0);
}

TEST_F(ImageCodecTest, JpegColourDecodesAsBgr8)
{
  const auto decoded = decodeCompressed(encoded(colour, ".jpg"), "bgr8; jpeg compressed bgr8");
  EXPECT_EQ(decoded.encoding, "bgr8");
  ASSERT_EQ(decoded.image.type(), CV_8UC3);
  const cv::Vec3b pixel = decoded.image.at<cv::Vec3b>(200, 300);
  EXPECT_NEAR(pixel[2], 230, 4);
}

TEST_F(ImageCodecTest, PlainFormatFallsBackToThePixelType)
{
  EXPECT_EQ(decodeCompressed(encoded(depth, ".png"), "png").encoding, "16UC1");
  EXPECT_EQ(decodeCompressed(encoded(colour, ".jpg"), "jpeg").encoding, "bgr8");
}

TEST_F(ImageCodecTest, RgbNameStillGivesBgrPixels)
{
  EXPECT_EQ(decodeCompressed(encoded(colour, ".png"), "rgb8; png compressed").encoding, "bgr8");
}

TEST_F(ImageCodecTest, ImageOverThePixelLimitIsRejected)
{
  EXPECT_EQ(decodeCompressed(encoded(depth, ".png"), "16UC1; png compressed", 512 * 424).image.total(), 512u * 424u);
  try
  {
    decodeCompressed(encoded(depth, ".png"), "16UC1; png compressed", 512 * 424 - 1);
    FAIL() << "no DecodeError";
  }
  catch (const DecodeError& error)
  {
    EXPECT_STREQ(error.what(), "decoded image 512x424 is larger than the limit of 217087 pixels");
  }
}

TEST_F(ImageCodecTest, EmptyPayloadIsRejected)
{
  EXPECT_THROW(decodeCompressed({}, "16UC1; png compressed"), DecodeError);
}

TEST_F(ImageCodecTest, GarbagePayloadIsRejected)
{
  EXPECT_THROW(decodeCompressed({ 1, 2, 3, 4, 5 }, "png"), DecodeError);
}

TEST_F(ImageCodecTest, TruncatedPngIsRejected)
{
  auto data = encoded(depth, ".png");
  data.resize(data.size() / 3);
  EXPECT_THROW(decodeCompressed(data, "16UC1; png compressed"), DecodeError);
}

TEST_F(ImageCodecTest, EncodingContradictingThePixelsIsRejected)
{
  EXPECT_THROW(decodeCompressed(encoded(colour, ".png"), "16UC1; png compressed"), DecodeError);
}

TEST(RawEncodingOf, ReadsTheNameBeforeTheSemicolon)
{
  EXPECT_EQ(kitchen_rgbd::rawEncodingOf("16UC1; png compressed"), "16UC1");
  EXPECT_EQ(kitchen_rgbd::rawEncodingOf("jpeg"), "");
}
