// kitchen_rgbd/DecodeImage: sensor_msgs/CompressedImage on ~input -> sensor_msgs/Image
// on ~output, same header. Used on bag playback in each camera's nodelet manager,
// in front of depth_image_proc/point_cloud_xyzrgb. Payloads that do not decode, contradict
// their format or exceed ~max_pixels are dropped and reported in /diagnostics ("<nodelet>: input").

#include "kitchen_rgbd/image_codec.h"

#include <kitchen_diagnostics/input_health.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include <algorithm>
#include <memory>

namespace kitchen_rgbd
{
class DecodeImage : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    ros::NodeHandle& private_nh = getPrivateNodeHandle();
    const int queue_size = private_nh.param("queue_size", 5);
    // Kinect v2 colour (1920 x 1080) is the largest frame a camera of this system sends.
    max_pixels_ = static_cast<std::size_t>(std::max(1, private_nh.param("max_pixels", 1920 * 1080)));
    health_ = std::make_unique<kitchen_diagnostics::InputHealth>(getNodeHandle(), private_nh, getName(), "input");
    publisher_ = private_nh.advertise<sensor_msgs::Image>("output", queue_size);
    subscriber_ = private_nh.subscribe("input", queue_size, &DecodeImage::onCompressed, this);
  }

  void onCompressed(const sensor_msgs::CompressedImage::ConstPtr& compressed)
  {
    DecodedImage decoded;
    try
    {
      decoded = decodeCompressed(compressed->data, compressed->format, max_pixels_);
    }
    catch (const DecodeError& error)
    {
      health_->rejected("frame from " + subscriber_.getTopic() + " dropped: " + error.what());
      return;
    }
    health_->accepted();
    auto image = boost::make_shared<sensor_msgs::Image>();
    image->header = compressed->header;
    image->height = static_cast<uint32_t>(decoded.image.rows);
    image->width = static_cast<uint32_t>(decoded.image.cols);
    image->encoding = decoded.encoding;
    image->is_bigendian = false;
    image->step = static_cast<uint32_t>(decoded.image.cols * decoded.image.elemSize());
    image->data.resize(static_cast<std::size_t>(image->step) * image->height);
    for (int row = 0; row < decoded.image.rows; ++row)
      std::copy_n(decoded.image.ptr<uint8_t>(row), image->step, image->data.begin() + static_cast<std::ptrdiff_t>(row) * image->step);
    publisher_.publish(image);
  }

  std::size_t max_pixels_ = 0;
  std::unique_ptr<kitchen_diagnostics::InputHealth> health_;
  ros::Subscriber subscriber_;
  ros::Publisher publisher_;
};
}  // namespace kitchen_rgbd

PLUGINLIB_EXPORT_CLASS(kitchen_rgbd::DecodeImage, nodelet::Nodelet)
