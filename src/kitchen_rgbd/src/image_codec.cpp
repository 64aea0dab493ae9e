#include "kitchen_rgbd/image_codec.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>

namespace kitchen_rgbd
{
namespace
{
std::string trimmed(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos)
    return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::string naturalEncoding(const cv::Mat& image)
{
  switch (image.type())
  {
    case CV_16UC1:
      return "16UC1";
    case CV_8UC1:
      return "mono8";
    case CV_8UC3:
      return "bgr8";
    case CV_8UC4:
      return "bgra8";
    default:
      throw DecodeError("decoded image has an unsupported pixel type " + std::to_string(image.type()));
  }
}

int pixelTypeOf(const std::string& encoding)
{
  if (encoding == "16UC1" || encoding == "mono16")
    return CV_16UC1;
  if (encoding == "8UC1" || encoding == "mono8")
    return CV_8UC1;
  if (encoding == "bgr8" || encoding == "rgb8" || encoding == "8UC3")
    return CV_8UC3;
  if (encoding == "bgra8" || encoding == "rgba8" || encoding == "8UC4")
    return CV_8UC4;
  return -1;
}
}  // namespace

std::string rawEncodingOf(const std::string& format)
{
  const auto separator = format.find(';');
  if (separator == std::string::npos)
    return "";
  return trimmed(format.substr(0, separator));
}

DecodedImage decodeCompressed(const std::vector<uint8_t>& data, const std::string& format, std::size_t max_pixels)
{
  if (data.empty())
    throw DecodeError("compressed image has no data");
  DecodedImage result;
  result.image = cv::imdecode(data, cv::IMREAD_UNCHANGED);
  if (result.image.empty())
    throw DecodeError("compressed image (format '" + format + "', " + std::to_string(data.size()) + " bytes) cannot be decoded");
  if (result.image.total() > max_pixels)
    throw DecodeError("decoded image " + std::to_string(result.image.cols) + "x" + std::to_string(result.image.rows) +
                      " is larger than the limit of " + std::to_string(max_pixels) + " pixels");
  const std::string named = rawEncodingOf(format);
  const int named_type = pixelTypeOf(named);
  if (named_type >= 0 && named_type != result.image.type())
    throw DecodeError("format names encoding '" + named + "' but the payload decodes to pixel type " + std::to_string(result.image.type()));
  // JPEG/PNG colour always decodes as BGR(A); an "rgb8" name only says what was encoded.
  result.encoding = (named_type >= 0 && named.rfind("rgb", 0) != 0) ? named : naturalEncoding(result.image);
  return result;
}
}  // namespace kitchen_rgbd
