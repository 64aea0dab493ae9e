// cameraPosition: where the camera is in a cloud's frame, from tf.
#pragma once

#include <std_msgs/Header.h>
#include <tf2_ros/buffer.h>

#include <Eigen/Core>

#include <string>

namespace kitchen_perception
{
/// The origin of `camera_frame` in the frame of `header` at its stamp: the viewpoint that
/// orients plane normals, concavity tests and object normals (Pipeline takes the same point
/// from the registration, world_from_camera's translation). An empty `camera_frame` means
/// the cloud is in the camera's own frame: its origin.
/// @throws tf2::TransformException when tf has no such transform within 0.1 s.
inline Eigen::Vector3f cameraPosition(const tf2_ros::Buffer& tf, const std_msgs::Header& header,
                                      const std::string& camera_frame)
{
  if (camera_frame.empty())
    return Eigen::Vector3f::Zero();
  const geometry_msgs::Vector3 t =
      tf.lookupTransform(header.frame_id, camera_frame, header.stamp, ros::Duration(0.1)).transform.translation;
  return Eigen::Vector3f(float(t.x), float(t.y), float(t.z));
}

}  // namespace kitchen_perception
