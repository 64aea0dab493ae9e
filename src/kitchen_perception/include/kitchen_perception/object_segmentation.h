// ObjectSegmentation and Object: objects on the surfaces (thesis §10.5, Fig 10.10).
#pragma once

#include "kitchen_perception/grid_projection.h"
#include "kitchen_perception/surface_segmentation.h"
#include "kitchen_perception/types.h"

namespace kitchen_perception
{
/// Parameters of ObjectSegmentation; names as thesis Table 10.8 plus the
/// patch and convexity parameters that split touching and stacked objects.
struct ObjectSegmentationParams
{
  double radius_search = 0.0125;  ///< m at 1 m range (scales with the range), outlier removal: radius ...
  int min_neighbors = 5;         ///< ... and neighbours (of the 24 around a pixel) an inlier needs
  double surface_border = 0.01;  ///< m, border added to the surface boxes: points lower than this above them are surface
  double max_obj_height = 0.5;   ///< m, maximum height of an object above its surface
  double distance_tol = 0.016;   ///< m at 1 m range (scales with the range): neighbouring pixels farther apart are not connected
  int min_points = 300;          ///< minimum points of an object
  int max_points = 300000;       ///< maximum points of an object
  bool split_concave = true;     ///< split at concave edges (false: plain connected components)
  double concavity_scale = 0.01;      ///< m, half the chord over which concavity is measured
  double concavity_threshold = 0.004; ///< m (up to 1 m range, then growing with it), a point this far behind the chord lies on a concave edge
  double colour_edge = 0.0;           ///< rg chromaticity step that cuts at a slight crease (touching objects' seams); 0: off
  bool merge_parts = true;            ///< merge segments that are parts of one object
  double top_step = 0.02;             ///< m, a segment holding tops this far apart in height, side by side or stacked, is split; 0: off
  double part_height_tolerance = 0.02;  ///< m, parts of one object reach the same height within this
  double part_max_seen_surface = 0.05;  ///< separated parts: fraction of the surface under their union that may be seen
  double part_rim_residual = 0.007;   ///< m, touching parts: RMS distance of their top edges from one circle ...
  double part_max_rim_radius = 0.25;  ///< m, ... of at most this radius

  template <class Visitor>
  void visit(Visitor&& v)
  {
    v("radius_search", radius_search);
    v("min_neighbors", min_neighbors);
    v("surface_border", surface_border);
    v("max_obj_height", max_obj_height);
    v("distance_tol", distance_tol);
    v("min_points", min_points);
    v("max_points", max_points);
    v("split_concave", split_concave);
    v("concavity_scale", concavity_scale);
    v("concavity_threshold", concavity_threshold);
    v("colour_edge", colour_edge);
    v("merge_parts", merge_parts);
    v("top_step", top_step);
    v("part_height_tolerance", part_height_tolerance);
    v("part_max_seen_surface", part_max_seen_surface);
    v("part_rim_residual", part_rim_residual);
    v("part_max_rim_radius", part_max_rim_radius);
  }
};

/// Pixels per radian of the Kinect v2's 512x424 depth image, the camera the
/// segmentation's point counts are set for.
constexpr float kReferenceFocalLength = 365.f;

/// One object: its box (z along the surface normal), the centroid of its
/// points and their indices into the segmented cloud (row * width + column
/// for an organized one), in increasing order.
struct Object
{
  OrientedBox box;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  std::vector<int> indices;
  int surface_index = 0;
};

/// Segments the objects standing on the surfaces on the organized pixel grid
/// (no kd-tree: two orders of magnitude faster than euclidean clustering):
///  1. candidates: points between `surface_border` and `max_obj_height` above
///     a surface box;
///  2. outlier removal: a candidate needs `min_neighbors` candidates within
///     `radius_search` among its 24 grid neighbours (drops flying pixels);
///  3. concave edges: a point lying `concavity_threshold` behind the chord
///     between the points `concavity_scale` to either side (in any of four
///     directions) is on a concave edge. Faces of one convex object meet at
///     convex edges; touching and stacked objects meet at concave ones;
///  4. connected components of the non-edge candidates (neighbours closer than
///     the range-dependent `distance_tol`), then the edge pixels join the
///     nearest component. With `colour_edge`, colour seams cut too where the
///     surface bends in slightly (touching objects of different colours), and
///     the pieces of one component are joined again where the lower stands
///     over the upper's footprint (the bands and lid of one object);
///  5. parts of one object are merged (`merge_parts`): the inside and outside
///     of a round container, cut apart by its rim or by missing returns (their
///     top edges lie on one circle; pieces of half `min_points` count), and the
///     pieces of an object cut in two by an occluder (same height, the occluder
///     between them in the image, the surface between them unseen); see
///     mergeParts in the source. Then a segment holding the level tops of
///     objects `top_step` apart in height, side by side or one on the other,
///     is split, one object per top (not a container's floor: what rises
///     above it surrounds it); see splitAtTopSteps;
///  6. segments of `min_points`..`max_points` points become objects. Boxes:
///     z along the surface normal, the top at the median height of the points
///     within 1.5 cm of the highest (the highest alone overshoots by the depth
///     noise), the bottom on the surface when the object reaches down to it or
///     when a nearer occluder hides its lower part (the pixels below its lower
///     edge in the image are closer to the camera), else at its lowest point.
class ObjectSegmentation
{
public:
  explicit ObjectSegmentation(const ObjectSegmentationParams& params = ObjectSegmentationParams()) : params_(params)
  {
  }
  void setParams(const ObjectSegmentationParams& params) { params_ = params; }

  /// `viewpoint` is the camera position in the cloud's frame (it orients the
  /// normals). An unorganized cloud is segmented as the pose overload does
  /// for a sensor at the viewpoint with the cloud frame's axes. Throws
  /// InputError unless the cloud is usable.
  std::vector<Object> segment(const Cloud& cloud, const std::vector<Surface>& surfaces,
                              const Eigen::Vector3f& viewpoint) const;

  /// `sensor_pose` is the camera's optical frame in the cloud's frame. An
  /// unorganized cloud is segmented on the grid of its projectionCamera: the
  /// sensor's pose when the points lie in front of it (seenFrom), else one at
  /// its position looking at the points' centroid, the image's up along the
  /// first surface's normal; the intrinsics fitted (fitPinhole).
  std::vector<Object> segment(const Cloud& cloud, const std::vector<Surface>& surfaces,
                              const Eigen::Isometry3f& sensor_pose) const;

  /// An unorganized cloud laid out on `camera`'s pixel grid (GridProjection)
  /// and segmented there; the indices still refer to the input's points.
  /// `min_points` is set for a Kinect v2 image (kReferenceFocalLength^2 points
  /// per steradian): a sparser cloud has fewer points on an object, so the
  /// bound shrinks with its points per steradian as the camera sees them
  /// (fx fy over the fraction of the points the grid holds), else a sparse
  /// cloud's objects would fall below it. An organized cloud is segmented as
  /// it is, seen from the camera's position (its parameters are its site's).
  std::vector<Object> segment(const Cloud& cloud, const std::vector<Surface>& surfaces,
                              const PinholeCamera& camera) const;

  /// Step 6 alone on given point sets of an organized cloud (each a list of
  /// indices): the objects the stage would report for them as segments. Of a
  /// set it keeps the candidates steps 1-2 keep (standing on a surface, no
  /// outliers) and of those the largest part connected as step 4 connects
  /// pixels: what one segment can hold (a labelled object's pixels also hold
  /// flying pixels with the background's range). Sets with none left are
  /// skipped. Measures the boxes apart from the segmentation
  /// (evaluate_segmentation --true-segments). Throws InputError unless the
  /// cloud is organized and usable.
  std::vector<Object> describe(const Cloud& cloud, const std::vector<Surface>& surfaces,
                               const Eigen::Vector3f& viewpoint, const std::vector<std::vector<int>>& point_sets) const;

private:
  std::vector<Object> segmentOrganized(const Cloud& cloud, const std::vector<Surface>& surfaces,
                                       const Eigen::Vector3f& viewpoint) const;

  ObjectSegmentationParams params_;
};

}  // namespace kitchen_perception
