#pragma once
// Decoding of sensor_msgs/CompressedImage payloads (PNG depth, JPEG/PNG colour)
// back into raw images. Debian ships no compressed image_transport plugin, so
// bags recorded with compressed images are decoded by this on playback.
// ROS-free: the nodelet only copies the message fields in and out.

#include <opencv2/core.hpp>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace kitchen_rgbd
{
/** Raised for payloads that cannot be decoded; what() is a one-line reason. */
class DecodeError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct DecodedImage
{
  cv::Mat image;
  std::string encoding;  // sensor_msgs::image_encodings name, e.g. "16UC1", "bgr8"
};

/**
 * The raw encoding named at the start of a CompressedImage format string
 * ("16UC1; png compressed", "bgr8; jpeg compressed bgr8"), or "" when the
 * format names none (plain "jpeg", "png").
 */
std::string rawEncodingOf(const std::string& format);

/**
 * Decodes one payload. The result's encoding is the one the format names when
 * it matches the decoded pixel type, else the natural one of that type
 * (16UC1, mono8, bgr8, bgra8). Throws DecodeError for empty or undecodable data,
 * for a format whose encoding contradicts the decoded pixels and for an image of
 * more than `max_pixels` pixels.
 */
DecodedImage decodeCompressed(const std::vector<uint8_t>& data, const std::string& format,
                              std::size_t max_pixels = std::numeric_limits<std::size_t>::max());
}  // namespace kitchen_rgbd
