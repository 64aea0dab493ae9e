// Conversions between the library's types and kitchen_msgs / visualisation messages.
#pragma once

#include "kitchen_perception/object_segmentation.h"
#include "kitchen_perception/plane_segmentation.h"
#include "kitchen_perception/surface_segmentation.h"

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Vector3.h>
#include <kitchen_msgs/Object.h>
#include <kitchen_msgs/PlaneArray.h>
#include <kitchen_msgs/SurfaceArray.h>
#include <pcl_ros/point_cloud.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

namespace kitchen_perception
{
/// Clouds as they travel between the nodelets of one manager (zero-copy).
using CloudMsg = Cloud;

geometry_msgs::Pose toPose(const OrientedBox& box);
geometry_msgs::Vector3 toVector(const Eigen::Vector3f& v);
OrientedBox toBox(const geometry_msgs::Pose& pose, const geometry_msgs::Vector3& dimensions);

kitchen_msgs::Plane toMsg(const Plane& plane);
kitchen_msgs::Surface toMsg(const Surface& surface);
/// `camera` goes into the object's `cameras`.
kitchen_msgs::Object toMsg(const Object& object, const std::string& camera);
/// A Surface from its message (see Surface::fromBox).
Surface fromMsg(const kitchen_msgs::Surface& msg);
/// The surfaces of one frame.
std::vector<Surface> fromMsg(const kitchen_msgs::SurfaceArray& msg);
/// The plane coefficients (a, b, c, d of ax + by + cz + d = 0) of one frame.
std::vector<PlaneCoefficients> fromMsg(const kitchen_msgs::PlaneArray& msg);

/// One translucent CUBE marker per box (after a DELETEALL, so that boxes of
/// earlier frames disappear), in namespace `ns`.
visualization_msgs::MarkerArray boxMarkers(const std_msgs::Header& header, const std::vector<OrientedBox>& boxes,
                                           const std::string& ns, float r, float g, float b);

/// A camera cloud message as the pipeline needs it, organized or not (the stages that work on
/// the pixel grid lay an unorganized one out on its camera's, CameraModel), converted; throws
/// InputError naming what is wrong first: too many points, big-endian, data length not matching
/// width x height (row_step, point_step), float32 x, y, z (count 1) and an rgb (float32 or
/// uint32) or rgba (uint32) field missing, of another type or not inside the point. Never
/// reads outside `msg.data`.
Cloud cloudFromMsg(const sensor_msgs::PointCloud2& msg);

/// The points of each index set, each set in its own colour, for rviz.
Cloud::Ptr colouredPoints(const Cloud& cloud, const std::vector<const std::vector<int>*>& sets);

}  // namespace kitchen_perception
