// Types shared by every stage of the ROS-free perception library.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace kitchen_perception
{
using PointT = pcl::PointXYZRGB;
using Cloud = pcl::PointCloud<PointT>;

/// Plane a*x + b*y + c*z + d = 0 with (a, b, c) a unit normal.
using PlaneCoefficients = Eigen::Vector4f;

/// Thrown by every stage for input it cannot process: empty, all-NaN,
/// unorganized where an organized cloud is required, too few points or too
/// large. The message names the stage and the reason in one line.
class InputError : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

/// An oriented bounding box: centre, axes (the columns of a rotation matrix)
/// and edge lengths along those axes.
struct OrientedBox
{
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();
  Eigen::Vector3f dimensions = Eigen::Vector3f::Zero();

  Eigen::Quaternionf orientation() const { return Eigen::Quaternionf(axes); }
};

inline float signedDistance(const PlaneCoefficients& plane, const Eigen::Vector3f& p)
{
  return plane.head<3>().dot(p) + plane[3];
}

inline bool isFinite(const PointT& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// Largest cloud any stage accepts (Kinect v2's full-HD registered cloud); larger
/// input, e.g. ten sd frames in one, is refused rather than processed for seconds.
constexpr std::size_t kMaxCloudPoints = 1920 * 1080;

/// Counts the points with finite coordinates.
std::size_t countFinite(const Cloud& cloud);

/// Throws InputError naming `stage` unless `cloud` has at least `min_points`
/// finite points and at most kMaxCloudPoints points.
void requireUsable(const Cloud& cloud, const std::string& stage, std::size_t min_points);

/// As requireUsable, and also requires an organized cloud (height > 1).
void requireOrganized(const Cloud& cloud, const std::string& stage, std::size_t min_points);

/// The first field called `name` of a cloud's field list (pcl::PCLPointField or
/// sensor_msgs::PointField), or nullptr.
template <class Field>
const Field* findField(const std::vector<Field>& fields, const std::string& name)
{
  for (const Field& field : fields)
    if (field.name == name)
      return &field;
  return nullptr;
}

/// Oriented box of cloud[indices] whose z axis is `up` (unit): the
/// minimum-area rectangle of the points projected on the plane orthogonal to
/// `up`, and their extent along `up`. x is the rectangle's longer side.
OrientedBox fitBox(const Cloud& cloud, const std::vector<int>& indices, const Eigen::Vector3f& up);

/// Rotation whose third column is `up` (unit) and whose first column is the
/// projection of `hint` (or of any axis, if `hint` is parallel to `up`).
Eigen::Matrix3f frameWithUp(const Eigen::Vector3f& up, const Eigen::Vector3f& hint = Eigen::Vector3f::UnitX());

}  // namespace kitchen_perception
