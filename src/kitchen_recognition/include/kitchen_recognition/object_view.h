// ObjectView: the pixels of one segmented object in an organized cloud, with
// everything the descriptors need (points, colours, normals, up, viewpoint).
#pragma once

#include "kitchen_recognition/enum_names.h"

#include <kitchen_perception/types.h>

#include <opencv2/core.hpp>

#include <Eigen/Core>

#include <stdexcept>
#include <vector>

namespace kitchen_recognition
{
// The recogniser reads kitchen_perception's clouds. Its InputError (input the
// recogniser cannot process: empty or all-NaN object, indices outside the cloud,
// an unorganized cloud, a zero up vector; one line saying which) is perception's.
using kitchen_perception::Cloud;
using kitchen_perception::InputError;
using kitchen_perception::PointT;

/// A model directory or file that is missing, unreadable, of the wrong kind
/// or inconsistent with the features it is used with.
class ModelError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Shape categories, numbered as kitchen_msgs/Object SHAPE_*.
enum class Shape
{
  kUnknown = 0,
  kBox = 1,
  kCylinder = 2,
};

/// How shapes are named in model files and reports.
inline constexpr EnumNames<Shape, 3> kShapeNames = {
  { { Shape::kUnknown, "unknown" }, { Shape::kBox, "box" }, { Shape::kCylinder, "cylinder" } }
};
inline const char* shapeName(Shape shape)
{
  return nameOf(shape, kShapeNames);
}
/// "box" or "cylinder" (also "cube", the thesis's word) -> Shape; kUnknown otherwise.
Shape shapeFromName(const std::string& name);

struct ObjectViewParams
{
  int min_points = 20;         ///< fewer finite points than this is an InputError
  /// A point's neighbourhood is the object's points of its 5 x 5 pixel
  /// window closer than `neighbour_radius` times its range. With fewer than
  /// `min_grid_neighbours` (at least 2) it is a flying pixel and dropped;
  /// otherwise the plane through the neighbourhood gives its normal. Unlike
  /// a statistical filter this keeps the sparse, slanted faces of a box.
  int min_grid_neighbours = 4;
  double neighbour_radius = 0.012;  ///< m per m of range: 2.4 cm at 2 m, ~4 Kinect v2 pixels
};

/// One object seen by one camera. Built once per object and shared by all
/// descriptors. Works on the organized pixel grid (no kd-tree): flying-pixel
/// removal and normal estimation in one pass over each pixel's 5 x 5 window.
class ObjectView
{
public:
  /// `indices` are row * width + column into the organized `cloud`; points
  /// with NaN coordinates among them are skipped (segmentation may keep
  /// holes), and so are the flying pixels a time-of-flight camera leaves
  /// along depth edges, which would stretch the object and spoil the
  /// normals. `up` is the world's up direction and
  /// `viewpoint` the camera position, both in the cloud's frame. Throws
  /// InputError.
  ObjectView(const Cloud& cloud, const std::vector<int>& indices, const Eigen::Vector3f& up,
             const Eigen::Vector3f& viewpoint = Eigen::Vector3f::Zero(),
             const ObjectViewParams& params = ObjectViewParams());

  std::size_t size() const { return points_.size(); }
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  /// N x 1 CV_8UC3 colours of the points, in BGR order.
  const cv::Mat& bgr() const { return bgr_; }
  /// Unit normals, normals()[i] at points()[i], oriented towards the viewpoint.
  const std::vector<Eigen::Vector3f>& normals() const { return normals_; }
  const Eigen::Vector3f& up() const { return up_; }
  const Eigen::Vector3f& centroid() const { return centroid_; }
  /// Horizontal unit vector from the object towards the camera: the azimuth
  /// origin, so that descriptors do not depend on where the camera stands.
  const Eigen::Vector3f& towardsCamera() const { return towards_camera_; }

private:
  std::vector<Eigen::Vector3f> points_;
  std::vector<Eigen::Vector3f> normals_;
  cv::Mat bgr_;
  Eigen::Vector3f up_;
  Eigen::Vector3f centroid_;
  Eigen::Vector3f towards_camera_;
};

}  // namespace kitchen_recognition
