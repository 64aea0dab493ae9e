// The steps of ObjectSegmentation::segment, one function each, in the order of
// the algorithm object_segmentation.h describes. They are declared here, apart
// from the stage's API, so that a test can run one step alone on a small grid;
// callers outside the library and its tests use ObjectSegmentation.
#pragma once

#include "kitchen_perception/object_segmentation.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace kitchen_perception
{
namespace segmentation_steps
{
/// One flag per pixel of the organized cloud.
using PixelMask = std::vector<std::uint8_t>;

/// Step 1, per pixel: the surface it stands on (the nearest below it, between
/// `surface_border` and `max_obj_height` above and over the box grown by the
/// border) and the surface it lies on (within the border, over the box); -1 for none.
struct SurfaceOfPixel
{
  std::vector<int> stands_on;
  std::vector<int> lies_on;
};
/// The surface `p` stands on (the nearest below it, between `surface_border`
/// and `max_obj_height` above it and over its box grown by the border), or -1.
int standsOn(const Eigen::Vector3f& p, const std::vector<Surface>& surfaces, const ObjectSegmentationParams& params);
SurfaceOfPixel assignSurfaces(const Cloud& cloud, const std::vector<Surface>& surfaces,
                              const ObjectSegmentationParams& params);
/// The surface most of `pixels` stand on (`stands_on` of each is a surface
/// index, none -1), by index among `surface_count`.
int mostStoodOn(const std::vector<int>& stands_on, const std::vector<int>& pixels, std::size_t surface_count);

/// Step 2's result: which candidates (pixels standing on a surface) survive the
/// outlier removal, and per candidate its range from the viewpoint and its
/// inverse range smoothed over its close grid neighbours (0 elsewhere).
struct Candidates
{
  PixelMask keep;
  std::vector<float> range;
  std::vector<float> inverse_range;
};
/// Step 2: a candidate is kept with `min_neighbors` candidates among its 24
/// grid neighbours within `radius_search` (both scaled by its range).
Candidates removeOutliers(const Cloud& cloud, const std::vector<int>& stands_on, const Eigen::Vector3f& viewpoint,
                          const ObjectSegmentationParams& params);

/// Pixels per radian of the camera that produced an organized cloud, from the
/// angle between the rays of pixels a few columns apart (works in any frame).
float estimateFocalLength(const Cloud& cloud, const Eigen::Vector3f& viewpoint);

/// A slight crease: a point behind the chord by this fraction of the concave
/// edges' threshold. Where a colour edge lies on one, it is a seam (touching
/// objects' creases are blurred at 2 m; a flat printed face has none).
constexpr float kSlightConcavity = 0.2f;

/// Step 3: kept candidates lying `concavity_threshold` behind the chord of
/// `concavity_scale` to either side in any of four grid directions. `focal`
/// (pixels per radian) turns the chord's length into pixels. `slight_creases`,
/// when given, gets the kept candidates on a slight crease (kSlightConcavity).
PixelMask findConcaveEdges(const Cloud& cloud, const Candidates& candidates, float focal,
                           const ObjectSegmentationParams& params, PixelMask* slight_creases = nullptr);

/// Whether neighbouring pixels i and j are connected in 3D: j is a kept
/// candidate within `distance_tol` (scaled by i's range) of i.
class PixelLinks
{
public:
  PixelLinks(const Cloud& cloud, const Candidates& candidates, double distance_tol)
    : cloud_(cloud), candidates_(candidates), distance_tol_(static_cast<float>(distance_tol))
  {
  }
  bool operator()(int i, int j) const
  {
    if (!candidates_.keep[j])
      return false;
    const float tol = distance_tol_ * candidates_.range[i];
    return (cloud_[j].getVector3fMap() - cloud_[i].getVector3fMap()).squaredNorm() < tol * tol;
  }

private:
  const Cloud& cloud_;
  const Candidates& candidates_;
  float distance_tol_;
};

/// Step 3b: kept candidates within a pixel of a pixel of `creases` whose
/// right or lower neighbour, linked in 3D, differs in rg chromaticity
/// (averaged over 3x3) by more than `threshold`; dark pixels, whose
/// chromaticity is noise, make none. The seams of touching objects of
/// different colours, and the label bands and lids of one object.
PixelMask findColourEdges(int width, int height, const Cloud& cloud, const Candidates& candidates,
                          const PixelLinks& linked, float threshold, const PixelMask& creases);

/// Step 4a: per pixel, the connected component (4-neighbours joined by
/// `linked`) of the kept non-edge pixels, named by one of its pixels; -1 for
/// edge and dropped pixels.
std::vector<int> connectComponents(int width, int height, const PixelMask& keep, const PixelMask& edge,
                                   const PixelLinks& linked);

/// Step 4b: edge pixels join the component that reaches them first,
/// breadth-first from every component at once (the nearest one along the surface).
void attachEdgePixels(int width, int height, const PixelMask& edge, const PixelLinks& linked,
                      std::vector<int>& component);

/// Segments numbered in the order of their first pixel: each pixel's segment
/// (-1 for none) and each segment's pixels in increasing order.
struct Segments
{
  std::vector<int> segment_of;
  std::vector<std::vector<int>> members;
};
Segments numberSegments(const std::vector<int>& component);

/// Step 4c: neighbouring segments of one `geometric_component` (step 4
/// without colour edges) that colour edges split are joined again when most
/// points of one stand over the other's footprint (the bands and lid of one
/// object), not when they stand side by side (touching objects). Pieces
/// left with fewer than `min_points` join their component's neighbour they
/// share most linked pixel pairs with.
void joinColourBands(int width, int height, const Cloud& cloud, const std::vector<Surface>& surfaces,
                     const std::vector<int>& stands_on, const PixelLinks& linked,
                     const std::vector<int>& geometric_component, int min_points, Segments& segments);

/// Steps 3b-4c together (`colour_edge` > 0): the segments of step 4 with
/// the colour seams cut too; `concave_edge`, `slight_creases` and
/// `geometric_component` are step 3's and step 4's.
Segments splitAtColourSeams(const ObjectSegmentationParams& params, const Cloud& cloud,
                            const std::vector<Surface>& surfaces, const SurfaceOfPixel& surface_of,
                            const Candidates& candidates, const PixelLinks& linked, const PixelMask& concave_edge,
                            const PixelMask& slight_creases, const std::vector<int>& geometric_component);

// Step 5: parts of one object merged (part_merging.cpp).

/// A circle in the plane and the RMS distance of the fitted points from it.
struct Circle
{
  cv::Point2f center;
  float radius = 0.f;
  float rms = std::numeric_limits<float>::max();  ///< max when no circle fits
};

/// Algebraic least-squares circle (x^2 + y^2 + D x + E y + F = 0 is linear in
/// D, E, F), refitted once to the 80 % closest points so that handles and
/// spouts on a rim do not spoil it. Fewer than 5 points fit no circle.
Circle fitCircle(std::vector<cv::Point2f> points);

/// Convex hull of two point sets together.
std::vector<cv::Point2f> unionHull(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b);

/// Where a surface is seen uncovered: cells of its box frame holding surface points.
class SurfaceVisibility
{
public:
  static constexpr float kCell = 0.005f;  // m

  /// Cells over the surface's box grown by `border` (m).
  SurfaceVisibility(const Surface& surface, float border);
  void add(const Eigen::Vector3f& p);
  /// A point in the surface box's frame (x, y along its axes, from its centre).
  cv::Point2f toPlane(const Eigen::Vector3f& p) const;
  /// Call once all points are added: far from the camera the points are
  /// sparser than the cells, so the gaps between seen cells are closed.
  void finish();
  /// Fraction of the cells between two footprints (inside the hull of their
  /// union, outside both, shrunk by 1 cm) where the surface is seen; 0 if
  /// there is no such cell.
  double seenBetween(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) const;

private:
  cv::Point cell(const cv::Point2f& p) const;
  std::vector<cv::Point> cells(const std::vector<cv::Point2f>& polygon) const;

  OrientedBox box_;
  Eigen::Vector2f origin_;
  cv::Mat seen_;
};

/// Step 5a: one SurfaceVisibility per surface from the pixels lying on it,
/// counted only away from objects (their lowest band is within the border of
/// the surface too) and in large regions (not the inside bottom of a bowl).
std::vector<SurfaceVisibility> seenSurfaces(int width, int height, const Cloud& cloud,
                                            const std::vector<Surface>& surfaces, const SurfaceOfPixel& surface_of,
                                            float border);

/// A segment summarised for the part-merging rules. `points` is the
/// segment's size before any merge (fragments and rim pieces are told by it);
/// the rest is filled for rim pieces only: its surface, its height (95th
/// percentile above the surface), its footprint on the surface (convex hull in
/// the surface box frame, `centre` the mean of the footprint points), its mean
/// image position and its top edge (points near its height, same frame: a
/// container's rim).
struct Part
{
  int points = 0;
  int surface = -1;
  float top = 0.f;
  cv::Point2f centre;
  cv::Point pixel;
  std::vector<cv::Point2f> hull;
  std::vector<cv::Point2f> rim;
};

/// Step 5b: every segment as a Part.
std::vector<Part> describeParts(int width, const Cloud& cloud, const std::vector<Surface>& surfaces,
                                const std::vector<SurfaceVisibility>& visibility, const std::vector<int>& stands_on,
                                const Segments& segments, const ObjectSegmentationParams& params);

/// Pixel pairs along the image boundary of two segments: connected in 3D
/// (a crease: touching objects) or across a depth jump (an occlusion).
struct Boundary
{
  int linked = 0, jumps = 0;
};
/// Boundaries by (smaller, larger) segment number.
using Boundaries = std::map<std::pair<int, int>, Boundary>;

/// Step 5c: the boundaries between segments (right and lower grid neighbours).
Boundaries segmentBoundaries(int width, const std::vector<int>& segment_of, const PixelLinks& linked);

/// Step 5d: each fragment (fewer than `min_points`) names the non-fragment it
/// shares most linked pixel pairs with; every other segment names itself.
std::vector<int> attachFragments(const std::vector<Part>& parts, const Boundaries& boundaries, int min_points);

/// The circle through the top edges of two parts; rms is max when none fits
/// or its radius is over `max_radius`.
Circle rimCircle(const Part& a, const Part& b, double max_radius);

/// Both parts' footprints centred inside one circle through their top edges
/// (only tried for footprints whose bounding rectangles, rounded out to whole
/// metres, lie within 1 cm of each other).
bool rimAround(const Part& a, const Part& b, const ObjectSegmentationParams& params);

/// Along the image line between two parts' mean pixels, the pixels show
/// another segment (an occluder) and hardly any surface.
bool occludedBetween(int width, int height, const Part& a, const Part& b, int a_id, int b_id,
                     const std::vector<int>& segment_of, const std::vector<int>& lies_on);

/// Step 5e: the rules deciding whether two parts are one object, applied
/// pairwise until nothing changes (see sameObject).
class PartMerger
{
public:
  struct Scene
  {
    int width, height;
    const std::vector<int>& segment_of;
    const std::vector<int>& lies_on;
    const std::vector<SurfaceVisibility>& visibility;
    Eigen::Vector3f viewpoint;
  };

  PartMerger(const ObjectSegmentationParams& params, const Scene& scene, std::vector<Part> parts,
             Boundaries boundaries);

  /// Parts of one object reach the same height on the same surface, and
  /// either touch across an occlusion with their top edges on one circle (a
  /// round container whose rim hides its inside), or have their top edges on
  /// one circle around both (a dark container, whose inside and outside
  /// missing returns may separate or join at a few pixels), or lie apart,
  /// sideways as seen from the camera, with another segment between them in
  /// the image and the surface between their footprints nowhere seen (an
  /// occluder cuts one object in two). Neither holds for objects touching side
  /// by side (a crease between them), one behind another (their tops are not
  /// one rim) or standing apart (the surface is seen between them).
  bool sameObject(int a, int b) const;

  /// Merges parts (rim pieces only) pairwise until no rule joins two more;
  /// `merged_into` (from attachFragments) gains the merges.
  void mergeAll(std::vector<int>& merged_into);

private:
  bool isFragment(int k) const { return parts_[k].points < params_.min_points; }
  /// A dark container (few returns) may fall apart into pieces smaller than
  /// an object; pieces of half that size may still join one by the rim rules.
  bool isRimPiece(int k) const { return 2 * parts_[k].points >= params_.min_points; }
  bool apartButOccluded(int a, int b) const;
  void absorb(int a, int b, std::vector<int>& merged_into);

  const ObjectSegmentationParams& params_;
  Scene scene_;
  std::vector<Part> parts_;
  Boundaries boundaries_;
};

/// Step 5f: moves the pixels of each merged segment into the segment it
/// merged into (following `merged_into` to its root), keeping them sorted.
void applyMerges(const std::vector<int>& merged_into, Segments& segments);

/// Step 5, all of it: merges the segments that are parts of one object.
void mergeParts(const ObjectSegmentationParams& params, const Cloud& cloud, const std::vector<Surface>& surfaces,
                const Eigen::Vector3f& viewpoint, const SurfaceOfPixel& surface_of, const PixelLinks& linked,
                Segments& segments);

/// Step 5g (top_steps.cpp): a segment of at least twice `min_points` whose
/// top faces (level pixels, in faces of `min_points` / 4) lie at heights
/// `top_step` or more apart is split, one object per top: touching objects
/// of different heights and stacked objects whose crease the concave edges
/// missed. Each pixel goes to the nearest footprint of the tops it does not
/// rise above. A top surrounded by what of the segment rises above it (a
/// container's floor) splits nothing; no piece is left under `min_points`.
void splitAtTopSteps(int width, int height, const Cloud& cloud, const std::vector<Surface>& surfaces,
                     const std::vector<int>& stands_on, const Eigen::Vector3f& viewpoint, float focal,
                     const ObjectSegmentationParams& params, Segments& segments);

// Step 6: objects and their boxes (object_box.cpp).

/// How far the highest of `heights` lies above the top face: the highest
/// minus the median of those within 1.5 cm of it (the highest alone
/// overshoots by the depth noise).
float topOvershoot(std::vector<float> heights);

/// The box of `indices` on `surface` (z along its normal), its top lowered by topOvershoot.
OrientedBox topTrimmedBox(const Cloud& cloud, const std::vector<int>& indices, const Surface& surface);

/// An object's box and centroid again from all its points `object.indices` of
/// `cloud` (an unorganized cloud's, with the points its grid hid: the sides of
/// an object that a merged cloud holds). The bottom is on the surface where the
/// grid's rules put it there or the points now reach down to it (within twice
/// `surface_border`), else no higher than before.
void refitBox(const Cloud& cloud, const std::vector<Surface>& surfaces, const ObjectSegmentationParams& params,
              Object& object);

/// Whether segment `id`'s bottom (its points up to 3 cm above `bottom`, the
/// height of its box's bottom) is hidden behind a nearer occluder: the pixels
/// below them in the image show something closer to the camera more often
/// than what lies behind the object or a support it stands on.
bool bottomHidden(int width, int height, const Cloud& cloud, const Segments& segments, int id,
                  const Surface& surface, float bottom, const Eigen::Vector3f& viewpoint, float focal);

/// Step 6: the object of segment `id` (without its indices): its surface (the
/// one most of its pixels stand on), centroid and box; the box top lowered by
/// topOvershoot, its bottom moved down to the surface when the object reaches
/// down to it or its bottom is hidden.
Object describeObject(int width, int height, const Cloud& cloud, const std::vector<Surface>& surfaces,
                      const std::vector<int>& stands_on, const Segments& segments, int id,
                      const Eigen::Vector3f& viewpoint, float focal, const ObjectSegmentationParams& params);

}  // namespace segmentation_steps
}  // namespace kitchen_perception
