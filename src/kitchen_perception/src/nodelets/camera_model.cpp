#include "kitchen_perception/ros/camera_model.h"

#include <cmath>

namespace kitchen_perception
{
PinholeCamera pinholeFromInfo(const sensor_msgs::CameraInfo& info, const Eigen::Isometry3f& pose)
{
  PinholeCamera camera;
  camera.pose = pose;
  camera.fx = static_cast<float>(info.K[0]);
  camera.fy = static_cast<float>(info.K[4]);
  camera.cx = static_cast<float>(info.K[2]);
  camera.cy = static_cast<float>(info.K[5]);
  camera.width = static_cast<int>(info.width);
  camera.height = static_cast<int>(info.height);
  const bool focal_ok = std::isfinite(camera.fx) && std::isfinite(camera.fy) && camera.fx > 0.f && camera.fy > 0.f;
  const std::size_t pixels = static_cast<std::size_t>(info.width) * info.height;
  if (!focal_ok || !std::isfinite(camera.cx) || !std::isfinite(camera.cy) || pixels == 0 || pixels > kMaxCloudPoints)
    throw InputError("camera_info of frame '" + info.header.frame_id + "' has no usable intrinsics (K fx " +
                     std::to_string(info.K[0]) + ", fy " + std::to_string(info.K[4]) + ", image " +
                     std::to_string(info.width) + "x" + std::to_string(info.height) + ")");
  return camera;
}

void CameraModel::subscribe(ros::NodeHandle& nh, const std::string& topic)
{
  subscriber_ = nh.subscribe(topic, 1, &CameraModel::onInfo, this);
}

void CameraModel::onInfo(const sensor_msgs::CameraInfo::ConstPtr& info)
{
  const std::lock_guard<std::mutex> lock(mutex_);
  info_ = info;
}

PinholeCamera CameraModel::camera(const Cloud& cloud, const Eigen::Isometry3f& sensor_pose,
                                  const Eigen::Vector3f& up) const
{
  sensor_msgs::CameraInfo::ConstPtr info;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    info = info_;
  }
  if (info)
  {
    const PinholeCamera sensor = pinholeFromInfo(*info, sensor_pose);
    if (inImage(cloud, sensor))
      return sensor;
  }
  return projectionCamera(cloud, sensor_pose, up);
}

}  // namespace kitchen_perception
