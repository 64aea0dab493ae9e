// CameraModel: the camera the nodelets lay an unorganized cloud out through.
#pragma once

#include "kitchen_perception/grid_projection.h"

#include <ros/node_handle.h>
#include <sensor_msgs/CameraInfo.h>

#include <mutex>
#include <string>

namespace kitchen_perception
{
/// The intrinsics of `info` (K, width, height) at `pose`. Throws InputError unless fx and fy
/// are positive and finite and the image has 1 to kMaxCloudPoints pixels.
PinholeCamera pinholeFromInfo(const sensor_msgs::CameraInfo& info, const Eigen::Isometry3f& pose);

/// The camera an unorganized cloud is laid out through, one rule for every nodelet that works
/// on the pixel grid (object segmentation, recognition), so that they see the same pixels: the
/// intrinsics of the latest camera_info at the camera's pose when 95 % of the points fall in
/// its image (a camera cloud whose NaNs were removed, or cropped; the few others belong to no
/// object), else projectionCamera (the intrinsics fitted to the points, also without
/// camera_info: a cloud merged from several cameras). Thread-safe.
class CameraModel
{
public:
  /// Keeps the latest sensor_msgs/CameraInfo of `topic` (resolved in `nh`).
  void subscribe(ros::NodeHandle& nh, const std::string& topic);

  /// `sensor_pose`: the camera's optical frame in the cloud's frame (cameraPose); `up`: the
  /// image's up for a camera of its own. Throws InputError.
  PinholeCamera camera(const Cloud& cloud, const Eigen::Isometry3f& sensor_pose, const Eigen::Vector3f& up) const;

private:
  void onInfo(const sensor_msgs::CameraInfo::ConstPtr& info);

  mutable std::mutex mutex_;
  sensor_msgs::CameraInfo::ConstPtr info_;
  ros::Subscriber subscriber_;
};

}  // namespace kitchen_perception
