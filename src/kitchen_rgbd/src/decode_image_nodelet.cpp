// kitchen_rgbd/DecodeImage: sensor_msgs/CompressedImage on ~input -> sensor_msgs/Image
// on ~output, same header. Used on bag playback in each camera's nodelet manager,
// in front of depth_image_proc/point_cloud_xyzrgb. Payloads that do not decode, contradict
// their format or exceed ~max_pixels are dropped and reported in /diagnostics ("<nodelet>: input").

#include "kitchen_rgbd/image_codec.h"

#include <kitchen_diagnostics/stage_nodelet.h>
#include <kitchen_rgbd/DecodeImageConfig.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include <algorithm>

namespace kitchen_rgbd
{
class DecodeImage : public kitchen_diagnostics::StageNodelet<DecodeImageConfig>
{
  void setup() override
  {
    publisher_ = advertise<sensor_msgs::Image>("output", static_cast<uint32_t>(queueSize()));
    input(std::string("input"), &DecodeImage::onCompressed);
  }

  void configure(const DecodeImageConfig& config) override { max_pixels_ = static_cast<std::size_t>(config.max_pixels); }

  void onCompressed(const sensor_msgs::CompressedImage::ConstPtr& compressed)
  {
    frame([&] {
      DecodedImage decoded;
      try
      {
        decoded = decodeCompressed(compressed->data, compressed->format, max_pixels_);
      }
      catch (const DecodeError& error)
      {
        throw DecodeError("frame from " + pnh_.resolveName("input") + " dropped: " + error.what());
      }
      auto image = boost::make_shared<sensor_msgs::Image>();
      image->header = compressed->header;
      image->height = static_cast<uint32_t>(decoded.image.rows);
      image->width = static_cast<uint32_t>(decoded.image.cols);
      image->encoding = decoded.encoding;
      image->is_bigendian = false;
      image->step = static_cast<uint32_t>(decoded.image.cols * decoded.image.elemSize());
      image->data.resize(static_cast<std::size_t>(image->step) * image->height);
      for (int row = 0; row < decoded.image.rows; ++row)
        std::copy_n(decoded.image.ptr<uint8_t>(row), image->step,
                    image->data.begin() + static_cast<std::ptrdiff_t>(row) * image->step);
      publisher_.publish(image);
    });
  }

  std::size_t max_pixels_ = 0;
  ros::Publisher publisher_;
};
}  // namespace kitchen_rgbd

PLUGINLIB_EXPORT_CLASS(kitchen_rgbd::DecodeImage, nodelet::Nodelet)
