#include "kitchen_perception/grid_projection.h"

#include <kitchen_diagnostics/statistics.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>

namespace kitchen_perception
{
namespace
{
/// Sample size for the lattice test: every column and row of a camera image
/// is represented many times over, and sorting it costs little.
constexpr std::size_t kLatticeSample = 20000;

/// The rays (x/z, y/z in the camera frame) of the finite points in front of the camera.
struct Rays
{
  std::vector<float> a, b;
  float a_min = std::numeric_limits<float>::max(), a_max = std::numeric_limits<float>::lowest();
  float b_min = std::numeric_limits<float>::max(), b_max = std::numeric_limits<float>::lowest();
};

Rays raysOf(const Cloud& cloud, const Eigen::Isometry3f& pose)
{
  const Eigen::Isometry3f camera_from_cloud = pose.inverse();
  Rays rays;
  rays.a.reserve(cloud.size());
  rays.b.reserve(cloud.size());
  for (const PointT& p : cloud.points)
  {
    if (!isFinite(p))
      continue;
    const Eigen::Vector3f q = camera_from_cloud * p.getVector3fMap();
    if (q.z() <= 0.f)
      continue;
    const float a = q.x() / q.z(), b = q.y() / q.z();
    rays.a.push_back(a);
    rays.b.push_back(b);
    rays.a_min = std::min(rays.a_min, a);
    rays.a_max = std::max(rays.a_max, a);
    rays.b_min = std::min(rays.b_min, b);
    rays.b_max = std::max(rays.b_max, b);
  }
  return rays;
}

/// The step of the lattice `values` lie on (each a whole number of steps from
/// the smallest, within a tenth of a step for 90 % of them), or 0 if none.
float latticeStep(const std::vector<float>& values)
{
  const std::size_t stride = 1 + values.size() / kLatticeSample;
  std::vector<float> sample;
  for (std::size_t k = 0; k < values.size(); k += stride)
    sample.push_back(values[k]);
  std::sort(sample.begin(), sample.end());
  std::vector<float> steps;
  for (std::size_t k = 1; k < sample.size(); ++k)
    if (sample[k] - sample[k - 1] > 1e-5f)  // the same pixel's ray within float rounding
      steps.push_back(sample[k] - sample[k - 1]);
  if (steps.size() < 10)
    return 0.f;
  const float step = static_cast<float>(kitchen_diagnostics::percentile(steps, 0.5));
  const auto on_lattice = std::count_if(sample.begin(), sample.end(), [&](float value) {
    const float k = (value - sample.front()) / step;
    return std::abs(k - std::round(k)) < 0.1f;
  });
  return on_lattice >= 0.9 * static_cast<double>(sample.size()) ? step : 0.f;
}

/// Pixels per radian for about two points per pixel where the points are:
/// scattered points leave a grid of one per pixel full of holes, which cut
/// objects apart; the points a pixel hides join it again (toInput).
float densityFocalLength(const Rays& rays)
{
  const float cell = 0.01f;  // rad
  const int cols = static_cast<int>((rays.a_max - rays.a_min) / cell) + 1;
  const int rows = static_cast<int>((rays.b_max - rays.b_min) / cell) + 1;
  if (static_cast<double>(cols) * rows > 1e7)
    throw InputError("ObjectSegmentation: the points span more than the field of view of a camera");
  std::vector<std::uint8_t> occupied(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), 0);
  for (std::size_t k = 0; k < rays.a.size(); ++k)
    occupied[static_cast<std::size_t>((rays.b[k] - rays.b_min) / cell) * cols +
             static_cast<std::size_t>((rays.a[k] - rays.a_min) / cell)] = 1;
  const double area = cell * cell * static_cast<double>(std::count(occupied.begin(), occupied.end(), 1));
  return static_cast<float>(std::sqrt(0.5 * static_cast<double>(rays.a.size()) / area));
}

/// How far (pixels) the grid's outlier removal can eat into an object's
/// border: a pixel needs neighbours within the 5x5 window around it.
constexpr int kRimPixels = 2;

/// `set_of` (per pixel, its set or -1) with each object's rim: a pixel of no
/// set next to one set's pixels and no other's becomes that set's, kRimPixels
/// times over; pixels between two sets stay in none (-2 while growing).
std::vector<int> withRims(std::vector<int> set_of, int width, int height)
{
  for (int round = 0; round < kRimPixels; ++round)
  {
    std::vector<int> grown = set_of;
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u)
      {
        const std::size_t c = static_cast<std::size_t>(v * width + u);
        if (set_of[c] != -1)
          continue;
        int owner = -1;
        for (int vv = std::max(0, v - 1); vv <= std::min(height - 1, v + 1); ++vv)
          for (int uu = std::max(0, u - 1); uu <= std::min(width - 1, u + 1); ++uu)
          {
            const int o = set_of[static_cast<std::size_t>(vv * width + uu)];
            if (o == -2 || (o >= 0 && owner >= 0 && o != owner))
              owner = -2;
            else if (o >= 0 && owner == -1)
              owner = o;
          }
        grown[c] = owner;
      }
    set_of.swap(grown);
  }
  return set_of;
}
}  // namespace

Eigen::Isometry3f PinholeCamera::lookingAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                                           const Eigen::Vector3f& up)
{
  const Eigen::Vector3f z = (target - eye).normalized();
  Eigen::Vector3f x = z.cross(up);  // image right
  if (x.norm() < 1e-3f)             // looking along `up`: any right will do
    x = z.cross(std::abs(z.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY());
  x.normalize();
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.linear() << x, z.cross(x), z;  // y: image down
  pose.translation() = eye;
  return pose;
}

bool seenFrom(const Cloud& cloud, const Eigen::Isometry3f& pose)
{
  const Eigen::Isometry3f camera_from_cloud = pose.inverse();
  std::size_t finite = 0, in_front = 0;
  const float tan60 = std::sqrt(3.f);
  for (const PointT& p : cloud.points)
    if (isFinite(p))
    {
      ++finite;
      const Eigen::Vector3f q = camera_from_cloud * p.getVector3fMap();
      in_front += q.z() > 0.f && std::hypot(q.x(), q.y()) < tan60 * q.z();
    }
  return finite > 0 && in_front >= 0.95 * static_cast<double>(finite);
}

bool inImage(const Cloud& cloud, const PinholeCamera& camera)
{
  const Eigen::Isometry3f camera_from_cloud = camera.pose.inverse();
  std::size_t finite = 0, inside = 0;
  for (const PointT& p : cloud.points)
    if (isFinite(p))
    {
      ++finite;
      const Eigen::Vector3f q = camera_from_cloud * p.getVector3fMap();
      const float u = camera.fx * q.x() / q.z() + camera.cx, v = camera.fy * q.y() / q.z() + camera.cy;
      inside += q.z() > 0.f && u > -0.5f && v > -0.5f && u < camera.width - 0.5f && v < camera.height - 0.5f;
    }
  return finite > 0 && inside >= 0.95 * static_cast<double>(finite);
}

Eigen::Vector3f viewpointOf(const Cloud& cloud)
{
  if (seenFrom(cloud, Eigen::Isometry3f::Identity()))
    return Eigen::Vector3f::Zero();
  return viewpointAbove(cloud, Eigen::Vector3f::UnitZ());
}

Eigen::Vector3f viewpointAbove(const Cloud& cloud, const Eigen::Vector3f& up)
{
  std::vector<float> xs, ys, zs;
  for (const PointT& p : cloud.points)
    if (isFinite(p))
    {
      xs.push_back(p.x);
      ys.push_back(p.y);
      zs.push_back(p.z);
    }
  if (xs.empty())
    throw InputError("ObjectSegmentation: every point is NaN");
  const Eigen::Vector3f median(static_cast<float>(kitchen_diagnostics::percentile(xs, 0.5)),
                               static_cast<float>(kitchen_diagnostics::percentile(ys, 0.5)),
                               static_cast<float>(kitchen_diagnostics::percentile(zs, 0.5)));
  // The tolerances grow with the range as a Kinect's noise does: a virtual
  // camera farther away than a real one at a table would loosen them.
  const float distance = 1.2f;
  return median + distance * up.normalized();
}

Eigen::Isometry3f projectionPose(const Cloud& cloud, const Eigen::Isometry3f& sensor_pose, const Eigen::Vector3f& up)
{
  if (seenFrom(cloud, sensor_pose))
    return sensor_pose;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t finite = 0;
  for (const PointT& p : cloud.points)
    if (isFinite(p))
    {
      sum += p.getVector3fMap().cast<double>();
      ++finite;
    }
  if (finite == 0)
    throw InputError("ObjectSegmentation: every point is NaN");
  return PinholeCamera::lookingAt(sensor_pose.translation(), (sum / static_cast<double>(finite)).cast<float>(), up);
}

PinholeCamera fitPinhole(const Cloud& cloud, const Eigen::Isometry3f& pose)
{
  const Rays rays = raysOf(cloud, pose);
  if (rays.a.empty())
    throw InputError("ObjectSegmentation: no point in front of the camera the cloud is projected through");
  PinholeCamera camera;
  camera.pose = pose;
  const float step_a = latticeStep(rays.a), step_b = latticeStep(rays.b);
  if (step_a > 0.f && step_b > 0.f)
  {
    camera.fx = 1.f / step_a;
    camera.fy = 1.f / step_b;
  }
  else
    camera.fx = camera.fy = densityFocalLength(rays);
  // At most kMaxCloudPoints pixels: a coarser grid for a cloud spread too wide.
  const double pixels = static_cast<double>(camera.fx) * camera.fy * (rays.a_max - rays.a_min) * (rays.b_max - rays.b_min);
  if (pixels > 0.9 * kMaxCloudPoints)
  {
    const float shrink = static_cast<float>(std::sqrt(0.9 * kMaxCloudPoints / pixels));
    camera.fx *= shrink;
    camera.fy *= shrink;
  }
  camera.cx = -camera.fx * rays.a_min;
  camera.cy = -camera.fy * rays.b_min;
  camera.width = static_cast<int>(std::lround(camera.fx * (rays.a_max - rays.a_min))) + 1;
  camera.height = static_cast<int>(std::lround(camera.fy * (rays.b_max - rays.b_min))) + 1;
  return camera;
}

PinholeCamera projectionCamera(const Cloud& cloud, const Eigen::Isometry3f& sensor_pose, const Eigen::Vector3f& up)
{
  return fitPinhole(cloud, projectionPose(cloud, sensor_pose, up));
}

GridProjection::GridProjection(const Cloud& cloud, const PinholeCamera& camera)
  : input_(cloud)
  , camera_(camera)
  , input_index_(static_cast<std::size_t>(camera.width) * camera.height, -1)
  , pixel_of_(cloud.size(), -1)
{
  PointT empty;
  empty.x = empty.y = empty.z = std::numeric_limits<float>::quiet_NaN();
  grid_.reset(new Cloud(static_cast<std::uint32_t>(camera.width), static_cast<std::uint32_t>(camera.height), empty));
  grid_->is_dense = false;
  grid_->header = cloud.header;
  std::vector<float> depth(input_index_.size(), std::numeric_limits<float>::max());
  const Eigen::Isometry3f camera_from_cloud = camera.pose.inverse();
  for (int i = 0; i < static_cast<int>(cloud.size()); ++i)
  {
    if (!isFinite(cloud[i]))
      continue;
    const Eigen::Vector3f q = camera_from_cloud * cloud[i].getVector3fMap();
    const long u = q.z() > 0.f ? std::lround(camera.fx * q.x() / q.z() + camera.cx) : -1;
    const long v = q.z() > 0.f ? std::lround(camera.fy * q.y() / q.z() + camera.cy) : -1;
    if (u < 0 || v < 0 || u >= camera.width || v >= camera.height)
    {
      hidden_.emplace_back(i, -1);  // behind the camera or outside its image: in no object
      continue;
    }
    const int pixel = static_cast<int>(v * camera.width + u);
    int& held = input_index_[pixel];
    if (held >= 0 && depth[pixel] <= q.z())
    {
      hidden_.emplace_back(i, pixel);
      continue;
    }
    if (held >= 0)
    {
      hidden_.emplace_back(held, pixel);
      pixel_of_[static_cast<std::size_t>(held)] = -1;
    }
    else
      ++held_;
    held = i;
    pixel_of_[static_cast<std::size_t>(i)] = pixel;
    depth[pixel] = q.z();
    (*grid_)[pixel] = cloud[i];
  }
}

std::vector<std::vector<int>> GridProjection::toInput(const std::vector<std::vector<int>>& pixel_sets, float tolerance,
                                                      const std::function<bool(int)>& may_join) const
{
  // The hidden points that may join, grouped by pixel; those still free are
  // kept at the front of their pixel's group.
  const std::size_t pixels = input_index_.size();
  std::vector<int> group_start(pixels + 1, 0);
  for (const auto& [i, pixel] : hidden_)
    if (pixel >= 0 && (!may_join || may_join(i)))
      ++group_start[static_cast<std::size_t>(pixel) + 1];
  std::partial_sum(group_start.begin(), group_start.end(), group_start.begin());
  std::vector<int> grouped(static_cast<std::size_t>(group_start.back()));
  std::vector<int> free_end(group_start.begin(), group_start.end() - 1);
  for (const auto& [i, pixel] : hidden_)
    if (pixel >= 0 && (!may_join || may_join(i)))
      grouped[static_cast<std::size_t>(free_end[static_cast<std::size_t>(pixel)]++)] = i;

  std::vector<std::vector<int>> sets(pixel_sets.size());
  std::vector<int> set_of(pixels, -1);
  for (std::size_t s = 0; s < pixel_sets.size(); ++s)
    for (int pixel : pixel_sets[s])
      set_of[static_cast<std::size_t>(pixel)] = static_cast<int>(s);
  std::vector<Joined> front;  // the points that joined last: the sets' own pixels first
  for (std::size_t s = 0; s < pixel_sets.size(); ++s)
    for (int pixel : pixel_sets[s])
    {
      sets[s].push_back(input_index_[static_cast<std::size_t>(pixel)]);
      front.push_back({ 0.f, input_index_[static_cast<std::size_t>(pixel)], pixel, static_cast<int>(s) });
    }
  const int width = camera_.width, height = camera_.height;
  if (!grouped.empty())  // else nothing to join: a cloud on its own camera's grid
    set_of = withRims(std::move(set_of), width, height);
  std::unordered_map<int, Joined> nearest;  // free input index -> how it joins
  while (!front.empty() && !grouped.empty())
  {
    nearest.clear();
    for (const Joined& m : front)
    {
      const Eigen::Vector3f p = input_[m.index].getVector3fMap();
      const int u = m.pixel % width, v = m.pixel / width;
      for (int vv = std::max(0, v - 1); vv <= std::min(height - 1, v + 1); ++vv)
        for (int uu = std::max(0, u - 1); uu <= std::min(width - 1, u + 1); ++uu)
        {
          // Only the points behind the set's own pixels or its rim: its far side.
          const int j = vv * width + uu;
          if (set_of[static_cast<std::size_t>(j)] != m.set)
            continue;
          for (int k = group_start[static_cast<std::size_t>(j)]; k < free_end[static_cast<std::size_t>(j)]; ++k)
          {
            const int i = grouped[static_cast<std::size_t>(k)];
            const Eigen::Vector3f q = input_[i].getVector3fMap();
            const float distance = (q - p).norm();
            if (distance >= tolerance * (q - camera_.pose.translation()).norm())
              continue;
            const auto [entry, added] = nearest.try_emplace(i, Joined{ distance, i, j, m.set });
            if (!added && distance < entry->second.distance)
              entry->second = { distance, i, j, m.set };
          }
        }
    }
    front.clear();
    for (const auto& [i, joined] : nearest)
    {
      sets[static_cast<std::size_t>(joined.set)].push_back(i);
      front.push_back(joined);
      // No longer free: behind its pixel's free points.
      const std::size_t pixel = static_cast<std::size_t>(joined.pixel);
      const auto at = std::find(grouped.begin() + group_start[pixel], grouped.begin() + free_end[pixel], i);
      std::iter_swap(at, grouped.begin() + --free_end[pixel]);
    }
  }
  for (std::vector<int>& set : sets)
    std::sort(set.begin(), set.end());
  return sets;
}

std::vector<int> PixelGrid::pixelsOf(const std::vector<int>& indices) const
{
  if (!projection_)
    return indices;
  std::vector<int> pixels;
  pixels.reserve(indices.size());
  for (int index : indices)
  {
    if (index < 0 || static_cast<std::size_t>(index) >= cloud_->size())
      throw InputError("index " + std::to_string(index) + " outside the cloud of " + std::to_string(cloud_->size()) +
                       " points");
    if (projection_->pixelOf(index) >= 0)
      pixels.push_back(projection_->pixelOf(index));
  }
  return pixels;
}

}  // namespace kitchen_perception
