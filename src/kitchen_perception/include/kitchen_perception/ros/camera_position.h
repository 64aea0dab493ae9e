// cameraPose, cameraPosition: where the camera is in a cloud's frame, from tf.
#pragma once

#include <std_msgs/Header.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>

#include <Eigen/Geometry>

#include <string>

namespace kitchen_perception
{
/// The pose of `camera_frame` (an optical frame: z forward, y down) in the frame of `header`
/// at its stamp: the camera an unorganized cloud is laid out through. An empty `camera_frame`
/// means the cloud is in the camera's own frame: the identity.
/// @throws tf2::TransformException when tf has no such transform within 0.1 s.
inline Eigen::Isometry3f cameraPose(const tf2_ros::Buffer& tf, const std_msgs::Header& header,
                                    const std::string& camera_frame)
{
  if (camera_frame.empty())
    return Eigen::Isometry3f::Identity();
  return tf2::transformToEigen(tf.lookupTransform(header.frame_id, camera_frame, header.stamp, ros::Duration(0.1)))
      .cast<float>();
}

/// The origin of cameraPose: the viewpoint that orients plane normals, concavity tests and
/// object normals (Pipeline takes the same point from the registration, world_from_camera's
/// translation).
/// @throws tf2::TransformException when tf has no such transform within 0.1 s.
inline Eigen::Vector3f cameraPosition(const tf2_ros::Buffer& tf, const std_msgs::Header& header,
                                      const std::string& camera_frame)
{
  return cameraPose(tf, header, camera_frame).translation();
}

}  // namespace kitchen_perception
