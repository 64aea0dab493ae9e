// Steps 1-4 of the object segmentation on the pixel grid, and the stage that
// chains every step (segmentation_steps.h).
#include "kitchen_perception/object_segmentation.h"
#include "kitchen_perception/grid_projection.h"
#include "kitchen_perception/segmentation_steps.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>

namespace kitchen_perception
{
namespace segmentation_steps
{
namespace
{
struct UnionFind
{
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<int> parent;
};
}  // namespace

int standsOn(const Eigen::Vector3f& p, const std::vector<Surface>& surfaces, const ObjectSegmentationParams& params)
{
  const float border = static_cast<float>(params.surface_border);
  float best = static_cast<float>(params.max_obj_height);
  int on = -1;
  for (std::size_t s = 0; s < surfaces.size(); ++s)
  {
    const float h = surfaces[s].height(p);
    if (h > border && h < best && surfaces[s].above(p, border))
    {
      best = h;
      on = static_cast<int>(s);
    }
  }
  return on;
}

int mostStoodOn(const std::vector<int>& stands_on, const std::vector<int>& pixels, std::size_t surface_count)
{
  std::vector<int> votes(surface_count, 0);
  for (int i : pixels)
    ++votes[stands_on[i]];
  return static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
}

SurfaceOfPixel assignSurfaces(const Cloud& cloud, const std::vector<Surface>& surfaces,
                              const ObjectSegmentationParams& params)
{
  const float border = static_cast<float>(params.surface_border);
  const std::size_t n = cloud.size();
  SurfaceOfPixel surface_of{ std::vector<int>(n, -1), std::vector<int>(n, -1) };
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!isFinite(cloud[i]))
      continue;
    const Eigen::Vector3f p = cloud[i].getVector3fMap();
    for (std::size_t s = 0; s < surfaces.size(); ++s)
      if (std::abs(surfaces[s].height(p)) <= border && surfaces[s].above(p, 0.f))
        surface_of.lies_on[i] = static_cast<int>(s);
    surface_of.stands_on[i] = standsOn(p, surfaces, params);
  }
  return surface_of;
}

Candidates removeOutliers(const Cloud& cloud, const std::vector<int>& stands_on, const Eigen::Vector3f& viewpoint,
                          const ObjectSegmentationParams& params)
{
  // The same neighbours smooth the inverse range used for the concavity test.
  // Neighbourhoods and tolerances grow with the range, like the pixels' footprint.
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  const std::size_t n = cloud.size();
  const auto point = [&](int i) { return cloud[i].getVector3fMap(); };
  Candidates candidates{ PixelMask(n, 0), std::vector<float>(n, 0.f), std::vector<float>(n, 0.f) };
  std::vector<float>& range = candidates.range;
  for (std::size_t i = 0; i < n; ++i)
    if (stands_on[i] >= 0)
      range[i] = (point(static_cast<int>(i)) - viewpoint).norm();
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const int i = v * width + u;
      if (stands_on[i] < 0)
        continue;
      const float radius = static_cast<float>(params.radius_search) * range[i];
      const float radius_sq = radius * radius;
      int neighbours = 0;
      float sum = 1.f / range[i];
      for (int dv = -2; dv <= 2; ++dv)
        for (int du = -2; du <= 2; ++du)
        {
          const int uu = u + du, vv = v + dv;
          if ((du || dv) && uu >= 0 && uu < width && vv >= 0 && vv < height)
          {
            const int j = vv * width + uu;
            if (stands_on[j] >= 0 && (point(j) - point(i)).squaredNorm() < radius_sq)
            {
              ++neighbours;
              sum += 1.f / range[j];
            }
          }
        }
      candidates.keep[i] = neighbours >= params.min_neighbors;
      candidates.inverse_range[i] = sum / static_cast<float>(neighbours + 1);
    }
  return candidates;
}

float estimateFocalLength(const Cloud& cloud, const Eigen::Vector3f& viewpoint)
{
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  const int step = std::max(1, width / 16);
  std::vector<float> samples;
  for (int v = height / 8; v < height; v += std::max(1, height / 16))
    for (int u = 0; u + step < width; u += step)
    {
      const PointT& a = cloud.at(u, v);
      const PointT& b = cloud.at(u + step, v);
      if (!isFinite(a) || !isFinite(b))
        continue;
      const Eigen::Vector3f ra = (a.getVector3fMap() - viewpoint).normalized();
      const Eigen::Vector3f rb = (b.getVector3fMap() - viewpoint).normalized();
      const float angle = std::acos(std::clamp(ra.dot(rb), -1.f, 1.f));
      if (angle > 1e-6f)
        samples.push_back(static_cast<float>(step) / angle);
    }
  if (samples.empty())
    return 0.5f * static_cast<float>(width);  // about a 90 degree field of view
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
  return samples[samples.size() / 2];
}

PixelMask findConcaveEdges(const Cloud& cloud, const Candidates& candidates, float focal,
                           const ObjectSegmentationParams& params, PixelMask* slight_creases)
{
  // For a plane, inverse range is (nearly) affine in the pixel coordinates, so
  // the second difference of 1/r over a chord measures how far the middle
  // point lies behind (concave) or in front of (convex) the chord. Chord ends
  // must be kept candidates on the same surface patch.
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  // Raw pointers in locals: a write through uint8_t may alias any memory, so
  // after each one the vectors' data pointers would be loaded again.
  const PointT* points = cloud.points.data();
  const auto point = [&](int i) { return points[i].getVector3fMap(); };
  const std::uint8_t* keep = candidates.keep.data();
  const float* range = candidates.range.data();
  const float* inverse_range = candidates.inverse_range.data();
  PixelMask edge_mask(cloud.size(), 0);
  std::uint8_t* edge = edge_mask.data();
  if (slight_creases)
    slight_creases->assign(cloud.size(), 0);
  std::uint8_t* slight = slight_creases ? slight_creases->data() : nullptr;
  const int du[4] = { 1, 0, 1, 1 }, dv[4] = { 0, 1, 1, -1 };
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const int i = v * width + u;
      if (!keep[i])
        continue;
      const float r = range[i];
      const int k = std::max(2, static_cast<int>(std::lround(params.concavity_scale * focal / r)));
      // Depth noise grows with the range: beyond 1 m the threshold grows with it.
      const float threshold = static_cast<float>(params.concavity_threshold) * std::max(1.f, r);
      // Chord ends farther than this lie across a depth jump, not on the surface.
      const float max_gap_sq = std::pow(6.f * k * r / focal, 2.f);
      for (int d = 0; d < 4 && !edge[i]; ++d)
      {
        const int u0 = u - k * du[d], v0 = v - k * dv[d], u1 = u + k * du[d], v1 = v + k * dv[d];
        if (u0 < 0 || u1 < 0 || u0 >= width || u1 >= width || v0 < 0 || v1 < 0 || v0 >= height || v1 >= height)
          continue;
        const int a = v0 * width + u0, b = v1 * width + u1;
        if (!keep[a] || !keep[b] || (point(a) - point(i)).squaredNorm() > max_gap_sq ||
            (point(b) - point(i)).squaredNorm() > max_gap_sq)
          continue;
        const float behind = (0.5f * (inverse_range[a] + inverse_range[b]) - inverse_range[i]) * r * r;
        edge[i] = behind > threshold;
        if (slight)
          slight[i] |= behind > kSlightConcavity * threshold;
      }
    }
  return edge_mask;
}

std::vector<int> connectComponents(int width, int height, const PixelMask& keep, const PixelMask& edge,
                                   const PixelLinks& linked)
{
  const int n = width * height;
  UnionFind components(n);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const int i = v * width + u;
      if (!keep[i] || edge[i])
        continue;
      if (u + 1 < width && !edge[i + 1] && linked(i, i + 1))
        components.unite(i, i + 1);
      if (v + 1 < height && !edge[i + width] && linked(i, i + width))
        components.unite(i, i + width);
    }
  std::vector<int> component(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i)
    if (keep[i] && !edge[i])
      component[i] = components.find(i);
  return component;
}

void attachEdgePixels(int width, int height, const PixelMask& edge, const PixelLinks& linked,
                      std::vector<int>& component)
{
  std::deque<int> frontier;
  for (int i = 0; i < width * height; ++i)
    if (component[i] >= 0)
      frontier.push_back(i);
  while (!frontier.empty())
  {
    const int i = frontier.front();
    frontier.pop_front();
    const int u = i % width, v = i / width;
    const int neighbours[4] = { u > 0 ? i - 1 : -1, u + 1 < width ? i + 1 : -1, v > 0 ? i - width : -1,
                                v + 1 < height ? i + width : -1 };
    for (int j : neighbours)
      if (j >= 0 && edge[j] && component[j] < 0 && linked(i, j))
      {
        component[j] = component[i];
        frontier.push_back(j);
      }
  }
}

Segments numberSegments(const std::vector<int>& component)
{
  Segments segments{ std::vector<int>(component.size(), -1), {} };
  std::vector<int> id_of_component(component.size(), -1);
  for (std::size_t i = 0; i < component.size(); ++i)
  {
    if (component[i] < 0)
      continue;
    int& id = id_of_component[component[i]];
    if (id < 0)
    {
      id = static_cast<int>(segments.members.size());
      segments.members.emplace_back();
    }
    segments.segment_of[i] = id;
    segments.members[id].push_back(static_cast<int>(i));
  }
  return segments;
}

}  // namespace segmentation_steps

std::vector<Object> ObjectSegmentation::segment(const Cloud& cloud, const std::vector<Surface>& surfaces,
                                                const Eigen::Vector3f& viewpoint) const
{
  return segment(cloud, surfaces, Eigen::Isometry3f(Eigen::Translation3f(viewpoint)));
}

std::vector<Object> ObjectSegmentation::segment(const Cloud& cloud, const std::vector<Surface>& surfaces,
                                                const Eigen::Isometry3f& sensor_pose) const
{
  if (cloud.height > 1 || cloud.empty())
    return segmentOrganized(cloud, surfaces, sensor_pose.translation());
  requireUsable(cloud, "ObjectSegmentation", 1);
  const Eigen::Vector3f up = surfaces.empty() ? Eigen::Vector3f::UnitZ() : surfaces.front().normal();
  return segment(cloud, surfaces, projectionCamera(cloud, sensor_pose, up));
}

std::vector<Object> ObjectSegmentation::segment(const Cloud& cloud, const std::vector<Surface>& surfaces,
                                                const PinholeCamera& camera) const
{
  const Eigen::Vector3f viewpoint = camera.pose.translation();
  if (cloud.height > 1 || cloud.empty())
    return segmentOrganized(cloud, surfaces, viewpoint);
  requireUsable(cloud, "ObjectSegmentation", 1);
  const GridProjection projection(cloud, camera);
  // Points per steradian: fx fy pixels, each holding a point and hiding others.
  const double density = static_cast<double>(camera.fx) * camera.fy / projection.heldFraction();
  const double resolution = std::min(1.0, density / (kReferenceFocalLength * kReferenceFocalLength));
  const int min_points = std::max(1, static_cast<int>(std::ceil(params_.min_points * resolution)));
  // min_points counts input points: a grid holding fewer has as many fewer pixels.
  ObjectSegmentationParams on_grid = params_;
  on_grid.min_points = static_cast<int>(std::ceil(min_points * projection.heldFraction()));
  std::vector<Object> objects = ObjectSegmentation(on_grid).segmentOrganized(projection.grid(), surfaces, viewpoint);
  std::vector<std::vector<int>> pixels;
  for (Object& object : objects)
    pixels.push_back(std::move(object.indices));
  // Hidden points join objects where the grid's candidates lie: above a surface.
  const auto above_surface = [&](int i) {
    return segmentation_steps::standsOn(cloud[i].getVector3fMap(), surfaces, params_) >= 0;
  };
  std::vector<std::vector<int>> indices =
      projection.toInput(pixels, static_cast<float>(params_.distance_tol), above_surface);
  std::vector<Object> kept;
  for (std::size_t k = 0; k < objects.size(); ++k)
    if (static_cast<int>(indices[k].size()) >= min_points)
    {
      const bool hidden_joined = indices[k].size() > pixels[k].size();
      objects[k].indices = std::move(indices[k]);
      if (hidden_joined)
        segmentation_steps::refitBox(cloud, surfaces, params_, objects[k]);
      kept.push_back(std::move(objects[k]));
    }
  return kept;
}

std::vector<Object> ObjectSegmentation::segmentOrganized(const Cloud& cloud, const std::vector<Surface>& surfaces,
                                                         const Eigen::Vector3f& viewpoint) const
{
  namespace steps = segmentation_steps;
  requireOrganized(cloud, "ObjectSegmentation", 1);
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);

  const steps::SurfaceOfPixel surface_of = steps::assignSurfaces(cloud, surfaces, params_);
  const steps::Candidates candidates = steps::removeOutliers(cloud, surface_of.stands_on, viewpoint, params_);
  const float focal = steps::estimateFocalLength(cloud, viewpoint);
  const bool colour = params_.colour_edge > 0;
  steps::PixelMask creases;  // slight ones, where colour seams cut
  steps::PixelMask edge = params_.split_concave || colour ?
                              steps::findConcaveEdges(cloud, candidates, focal, params_, colour ? &creases : nullptr) :
                              steps::PixelMask(cloud.size(), 0);
  if (!params_.split_concave)
    edge.assign(edge.size(), 0);
  const steps::PixelLinks linked(cloud, candidates, params_.distance_tol);
  std::vector<int> component = steps::connectComponents(width, height, candidates.keep, edge, linked);
  steps::attachEdgePixels(width, height, edge, linked, component);
  steps::Segments segments =
      colour ? steps::splitAtColourSeams(params_, cloud, surfaces, surface_of, candidates, linked, edge, creases, component) :
               steps::numberSegments(component);
  if (params_.merge_parts)
    steps::mergeParts(params_, cloud, surfaces, viewpoint, surface_of, linked, segments);
  if (params_.top_step > 0)
    steps::splitAtTopSteps(width, height, cloud, surfaces, surface_of.stands_on, viewpoint, focal, params_, segments);

  std::vector<Object> objects;
  for (int id = 0; id < static_cast<int>(segments.members.size()); ++id)
  {
    const int count = static_cast<int>(segments.members[id].size());
    if (count < params_.min_points || count > params_.max_points)
      continue;
    Object object = steps::describeObject(width, height, cloud, surfaces, surface_of.stands_on, segments, id,
                                          viewpoint, focal, params_);
    object.indices = std::move(segments.members[id]);
    objects.push_back(std::move(object));
  }
  return objects;
}

std::vector<Object> ObjectSegmentation::describe(const Cloud& cloud, const std::vector<Surface>& surfaces,
                                                 const Eigen::Vector3f& viewpoint,
                                                 const std::vector<std::vector<int>>& point_sets) const
{
  namespace steps = segmentation_steps;
  requireOrganized(cloud, "ObjectSegmentation", 1);
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  const steps::SurfaceOfPixel surface_of = steps::assignSurfaces(cloud, surfaces, params_);
  const steps::Candidates candidates = steps::removeOutliers(cloud, surface_of.stands_on, viewpoint, params_);
  const steps::PixelLinks linked(cloud, candidates, params_.distance_tol);
  steps::Segments segments{ std::vector<int>(cloud.size(), -1), {} };  // in the order of the sets
  for (const std::vector<int>& set : point_sets)
  {
    steps::PixelMask in_set(cloud.size(), 0);
    for (int i : set)
      if (i >= 0 && i < static_cast<int>(cloud.size()) && candidates.keep[i] && segments.segment_of[i] < 0)
        in_set[i] = 1;
    // Its largest connected part: what a segment of it can hold.
    const std::vector<int> component =
        steps::connectComponents(width, height, in_set, steps::PixelMask(cloud.size(), 0), linked);
    std::map<int, int> sizes;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (in_set[i])
        ++sizes[component[i]];
    if (sizes.empty())
      continue;
    const int largest = std::max_element(sizes.begin(), sizes.end(), [](const auto& a, const auto& b) {
                          return a.second < b.second;
                        })->first;
    std::vector<int> members;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (in_set[i] && component[i] == largest)
      {
        segments.segment_of[i] = static_cast<int>(segments.members.size());
        members.push_back(static_cast<int>(i));
      }
    segments.members.push_back(std::move(members));
  }
  const float focal = steps::estimateFocalLength(cloud, viewpoint);
  std::vector<Object> objects;
  for (int id = 0; id < static_cast<int>(segments.members.size()); ++id)
    objects.push_back(steps::describeObject(width, height, cloud, surfaces, surface_of.stands_on, segments, id,
                                            viewpoint, focal, params_));
  for (std::size_t k = 0; k < objects.size(); ++k)
    objects[k].indices = std::move(segments.members[k]);
  return objects;
}

}  // namespace kitchen_perception
