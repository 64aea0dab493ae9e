// GridProjection: an unorganized cloud laid out on a camera's pixel grid, so
// that the organized object segmentation runs on it unchanged.
#pragma once

#include "kitchen_perception/types.h"

#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace kitchen_perception
{
/// A pinhole camera: pixel (u, v) sees the ray ((u - cx) / fx, (v - cy) / fy, 1)
/// of its optical frame (z forward, x right, y down), which lies at `pose` in
/// the cloud's frame.
struct PinholeCamera
{
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  float fx = 0.f, fy = 0.f, cx = 0.f, cy = 0.f;
  int width = 0, height = 0;

  /// The optical frame at `eye` looking at `target`, the image's up towards `up`.
  static Eigen::Isometry3f lookingAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                                     const Eigen::Vector3f& up);
};

/// Whether a cloud may have been taken by a sensor at `pose` (its optical
/// frame in the cloud's frame): 95 % of its finite points lie in front of it
/// within 60 degrees of its optical axis, as a depth camera's do.
bool seenFrom(const Cloud& cloud, const Eigen::Isometry3f& pose);

/// Whether 95 % of the cloud's finite points fall inside `camera`'s image, as
/// a cloud taken by it does (cropped, NaNs removed); a cloud merged from
/// several cameras does not.
bool inImage(const Cloud& cloud, const PinholeCamera& camera);

/// Where an unorganized cloud is seen from when no sensor pose is known: the
/// origin for a cloud in its sensor's frame (seenFrom the origin), else
/// viewpointAbove with z up (a world frame, REP 103).
Eigen::Vector3f viewpointOf(const Cloud& cloud);

/// A viewpoint for a cloud in a world frame whose up axis is `up`: 1.2 m
/// straight above the points' median. A merged or reconstructed scene has no
/// single sensor; from straight above no object standing on the surface hides
/// another, every top is in view, and the sides the cloud holds lie behind the
/// tops they belong to (GridProjection::toInput joins them), at the range of a
/// Kinect over a table, for which the segmentation's tolerances are set.
Eigen::Vector3f viewpointAbove(const Cloud& cloud, const Eigen::Vector3f& up);

/// The pose of the camera an unorganized cloud is projected through: the
/// sensor's at `sensor_pose` when the points lie in front of it (seenFrom),
/// else one at its position looking at the points' centroid, the image's up
/// along `up`.
Eigen::Isometry3f projectionPose(const Cloud& cloud, const Eigen::Isometry3f& sensor_pose, const Eigen::Vector3f& up);

/// The intrinsics of a camera at `pose` for an unorganized cloud (pose and
/// extrinsics are not estimated). A cloud that was organized once (its NaNs
/// removed, cropped) keeps its points on the rays of whole pixels: x/z and y/z
/// step by 1/fx and 1/fy, which gives the original camera's fx, fy and a grid
/// holding each point on its own pixel. Any other cloud (merged, voxelized)
/// gets a pixel for about two points: f is the square root of half the points
/// per square radian of the image area they cover (0.01 rad cells). The image
/// spans the rays of the points in front of the camera and has at most
/// kMaxCloudPoints pixels. Throws InputError if no point is in front of it.
PinholeCamera fitPinhole(const Cloud& cloud, const Eigen::Isometry3f& pose);

/// The camera of an unorganized cloud whose own camera model is not known:
/// fitPinhole at projectionPose. Throws InputError.
PinholeCamera projectionCamera(const Cloud& cloud, const Eigen::Isometry3f& sensor_pose, const Eigen::Vector3f& up);

/// An unorganized cloud on a camera's pixel grid: each pixel holds the input
/// point nearest the camera among those on its ray; the others are hidden.
class GridProjection
{
public:
  /// Keeps a reference to `cloud`, which must outlive the projection.
  GridProjection(const Cloud& cloud, const PinholeCamera& camera);

  /// Organized, the input points in the input's frame; NaN where no point is.
  const Cloud& grid() const { return *grid_; }
  /// Per pixel, the index of the input point it holds, or -1.
  int inputIndex(int pixel) const { return input_index_[static_cast<std::size_t>(pixel)]; }
  /// The pixel holding input point `index`, or -1 (a hidden point, or one outside the image).
  int pixelOf(int index) const { return pixel_of_[static_cast<std::size_t>(index)]; }
  /// The fraction of the finite input points the grid holds (the others are hidden).
  double heldFraction() const { return static_cast<double>(held_) / static_cast<double>(held_ + hidden_.size()); }

  /// Each set of grid pixels as input indices, sorted. The hidden points join
  /// them layer by layer: a hidden point behind one of a set's pixels or its rim
  /// (the pixels of no set within 2 of its own and of no other set's, which the
  /// grid's outlier removal may have dropped) joins it if it lies within
  /// `tolerance` times its range from the camera of the nearest point that
  /// joined in the layer before (the set's own pixels first) on its pixel or the
  /// 8 around it. So the sides of an object that a merged cloud holds behind
  /// its top join it as far as they are connected, never through another
  /// set's pixels. Only the hidden points `may_join` accepts (all without it) join.
  std::vector<std::vector<int>> toInput(const std::vector<std::vector<int>>& pixel_sets, float tolerance,
                                        const std::function<bool(int)>& may_join = {}) const;

private:
  /// A point joining a set: at `distance` from the point it joined through.
  struct Joined
  {
    float distance;
    int index, pixel, set;
  };

  const Cloud& input_;
  PinholeCamera camera_;
  Cloud::Ptr grid_;
  std::vector<int> input_index_;
  std::vector<int> pixel_of_;
  std::vector<std::pair<int, int>> hidden_;  ///< (input index, its pixel)
  std::size_t held_ = 0;
};

/// A cloud on a pixel grid, for the steps that work on one (segmentation,
/// recognition, pictures): an organized cloud as it is, an unorganized one laid
/// out through a camera (GridProjection).
class PixelGrid
{
public:
  /// `organized` itself; it must outlive the grid.
  explicit PixelGrid(const Cloud& organized) : cloud_(&organized) {}
  /// `cloud` on `camera`'s grid; `cloud` must outlive the grid.
  PixelGrid(const Cloud& cloud, const PinholeCamera& camera)
    : cloud_(&cloud), projection_(std::in_place, cloud, camera)
  {
  }

  /// The organized cloud.
  const Cloud& grid() const { return projection_ ? projection_->grid() : *cloud_; }
  /// The pixels of the cloud's points `indices` (an organized cloud's are its
  /// pixels), those on no pixel left out. Throws InputError for an index
  /// outside an unorganized cloud.
  std::vector<int> pixelsOf(const std::vector<int>& indices) const;

private:
  const Cloud* cloud_;
  std::optional<GridProjection> projection_;
};

}  // namespace kitchen_perception
