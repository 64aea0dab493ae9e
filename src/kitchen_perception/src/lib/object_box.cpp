// Step 6 of the object segmentation: an object's surface, centroid and box.
#include "kitchen_perception/segmentation_steps.h"

#include <algorithm>

namespace kitchen_perception
{
namespace segmentation_steps
{
namespace
{
constexpr float kBottomBand = 0.03f;  ///< m, an object's lower edge: points this far above its lowest one
/// An occluder is this much closer (per metre of range: about twice the
/// depth noise of two neighbouring points at 2.5 m).
constexpr float kOccluderJump = 0.004f;
/// m, an object's top: the median height of its points this far below its highest one
constexpr float kTopBand = 0.015f;

float bottomOf(const OrientedBox& box, const Surface& surface)
{
  return surface.height(box.center) - 0.5f * box.dimensions.z();
}

/// Moves the box's bottom down to `height` above the surface, its top where it is.
void lowerBottom(OrientedBox& box, const Surface& surface, float height)
{
  const float drop = bottomOf(box, surface) - height;
  box.center -= 0.5f * drop * surface.normal();
  box.dimensions.z() += drop;
}

Eigen::Vector3f centroidOf(const Cloud& cloud, const std::vector<int>& indices)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i : indices)
    sum += cloud[i].getVector3fMap().cast<double>();
  return (sum / static_cast<double>(indices.size())).cast<float>();
}
}  // namespace

float topOvershoot(std::vector<float> heights)
{
  const float highest = *std::max_element(heights.begin(), heights.end());
  const auto end = std::partition(heights.begin(), heights.end(), [&](float h) { return h >= highest - kTopBand; });
  const auto middle = heights.begin() + (end - heights.begin()) / 2;
  std::nth_element(heights.begin(), middle, end);
  return highest - *middle;
}

bool bottomHidden(int width, int height, const Cloud& cloud, const Segments& segments, int id,
                  const Surface& surface, float bottom, const Eigen::Vector3f& viewpoint, float focal)
{
  // Within kBottomBand of the lowest, as an occluder's top edge is rarely level.
  int hidden = 0, seen = 0;
  for (int i : segments.members[id])
  {
    const Eigen::Vector3f p = cloud[i].getVector3fMap();
    const float height_i = surface.height(p);
    if (height_i > bottom + kBottomBand)
      continue;
    const int u = i % width, v = i / width;
    const float r = (p - viewpoint).norm();
    const float jump = kOccluderJump * r;
    for (int j : { u > 0 ? i - 1 : -1, u + 1 < width ? i + 1 : -1, v > 0 ? i - width : -1, v + 1 < height ? i + width : -1 })
    {
      if (j < 0 || segments.segment_of[j] == id || !isFinite(cloud[j]))
        continue;
      // Only the neighbours below it (their ray at the same range passes
      // lower), not those beside the object.
      const Eigen::Vector3f q = cloud[j].getVector3fMap();
      const float rj = (q - viewpoint).norm();
      const Eigen::Vector3f beyond = viewpoint + (q - viewpoint) * (r / rj);
      if (surface.height(beyond) > height_i - 0.3f * r / focal)
        continue;
      // Nearer: an occluder. Farther: what lies behind the object's bottom
      // edge is seen. As far: another object it stands on, or its own
      // flying and outlier pixels (no evidence either way).
      if (rj < r - jump)
        ++hidden;
      else if (rj > r + jump || segments.segment_of[j] >= 0)
        ++seen;
    }
  }
  return hidden > seen;
}

OrientedBox topTrimmedBox(const Cloud& cloud, const std::vector<int>& indices, const Surface& surface)
{
  OrientedBox box = fitBox(cloud, indices, surface.normal());
  std::vector<float> heights;
  heights.reserve(indices.size());
  for (int i : indices)
    heights.push_back(surface.height(cloud[i].getVector3fMap()));
  const float overshoot = topOvershoot(std::move(heights));
  box.center -= 0.5f * overshoot * surface.normal();
  box.dimensions.z() -= overshoot;
  return box;
}

void refitBox(const Cloud& cloud, const std::vector<Surface>& surfaces, const ObjectSegmentationParams& params,
              Object& object)
{
  const Surface& surface = surfaces[object.surface_index];
  const float grid_bottom = bottomOf(object.box, surface);
  object.box = topTrimmedBox(cloud, object.indices, surface);
  const float bottom = bottomOf(object.box, surface);
  // Standing on the surface by the grid's rules, or reaching down to it with the points it hid.
  if (grid_bottom < 1e-4f || bottom < 2.f * static_cast<float>(params.surface_border))
    lowerBottom(object.box, surface, 0.f);
  else if (grid_bottom < bottom)
    lowerBottom(object.box, surface, grid_bottom);
  object.centroid = centroidOf(cloud, object.indices);
}

Object describeObject(int width, int height, const Cloud& cloud, const std::vector<Surface>& surfaces,
                      const std::vector<int>& stands_on, const Segments& segments, int id,
                      const Eigen::Vector3f& viewpoint, float focal, const ObjectSegmentationParams& params)
{
  const std::vector<int>& indices = segments.members[id];
  Object object;
  object.surface_index = mostStoodOn(stands_on, indices, surfaces.size());
  object.centroid = centroidOf(cloud, indices);
  const Surface& surface = surfaces[object.surface_index];
  object.box = topTrimmedBox(cloud, indices, surface);

  // The lowest band is cut off as surface: an object reaching down to it
  // stands on the surface, so its box does too. So does an object whose
  // lower part an occluder in front hides: the box of its visible part alone
  // would float above the surface.
  const float bottom = bottomOf(object.box, surface);
  if (bottom < 2.f * static_cast<float>(params.surface_border) ||
      bottomHidden(width, height, cloud, segments, id, surface, bottom, viewpoint, focal))
    lowerBottom(object.box, surface, 0.f);
  return object;
}

}  // namespace segmentation_steps
}  // namespace kitchen_perception
