#include "kitchen_perception/synthetic_scene.h"
#include "kitchen_perception/grid_projection.h"

#include <limits>
#include <random>

namespace kitchen_perception
{
namespace
{
constexpr float kNoHit = std::numeric_limits<float>::infinity();

/// Ray parameter of the first hit with a box (slab method in its frame).
float hitBox(const SyntheticBox& box, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir)
{
  const Eigen::Matrix3f to_box = Eigen::AngleAxisf(-box.yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  const Eigen::Vector3f o = to_box * (origin - box.center), d = to_box * dir;
  float t_near = -kNoHit, t_far = kNoHit;
  for (int k = 0; k < 3; ++k)
  {
    const float half = 0.5f * box.size[k];
    if (std::abs(d[k]) < 1e-9f)
    {
      if (std::abs(o[k]) > half)
        return kNoHit;
      continue;
    }
    float t0 = (-half - o[k]) / d[k], t1 = (half - o[k]) / d[k];
    if (t0 > t1)
      std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return t_near <= t_far && t_near > 0.f ? t_near : kNoHit;
}

float hitCylinder(const SyntheticCylinder& c, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir)
{
  float best = kNoHit;
  // Side: |(o + t d - base)_xy| = r.
  const Eigen::Vector2f o = (origin - c.base).head<2>(), d = dir.head<2>();
  const float a = d.squaredNorm(), b = 2.f * o.dot(d), q = o.squaredNorm() - c.radius * c.radius;
  const float disc = b * b - 4.f * a * q;
  if (a > 1e-12f && disc >= 0.f)
    for (float t : { (-b - std::sqrt(disc)) / (2.f * a), (-b + std::sqrt(disc)) / (2.f * a) })
    {
      const float z = origin.z() + t * dir.z() - c.base.z();
      if (t > 0.f && z >= 0.f && z <= c.height)
        best = std::min(best, t);
    }
  // Top cap (the bottom one rests on something).
  if (std::abs(dir.z()) > 1e-9f)
  {
    const float t = (c.base.z() + c.height - origin.z()) / dir.z();
    if (t > 0.f && ((origin + t * dir - c.base).head<2>()).norm() <= c.radius)
      best = std::min(best, t);
  }
  return best;
}
}  // namespace

SyntheticCamera SyntheticCamera::lookingAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target)
{
  SyntheticCamera camera;
  camera.world_from_camera = PinholeCamera::lookingAt(eye, target, Eigen::Vector3f::UnitZ());
  return camera;
}

Cloud::Ptr SyntheticScene::render(const SyntheticCamera& camera, float noise_at_1m, unsigned seed,
                                  std::vector<int>* labels) const
{
  Cloud::Ptr cloud(new Cloud(static_cast<std::uint32_t>(camera.width), static_cast<std::uint32_t>(camera.height)));
  cloud->is_dense = false;
  if (labels)
    labels->assign(cloud->size(), kNothing);
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.f, 1.f);
  const Eigen::Vector3f origin = camera.world_from_camera.translation();
  const Eigen::Matrix3f rotation = camera.world_from_camera.linear();
  const SyntheticBox floor{ Eigen::Vector3f(0.f, 0.f, -0.05f), Eigen::Vector3f(8.f, 8.f, 0.1f) };
  const SyntheticBox wall_x{ Eigen::Vector3f(2.f, 0.f, 1.5f), Eigen::Vector3f(0.1f, 8.f, 3.f) };
  const SyntheticBox wall_y{ Eigen::Vector3f(0.f, 2.f, 1.5f), Eigen::Vector3f(8.f, 0.1f, 3.f) };

  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u)
    {
      const Eigen::Vector3f ray_cam((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.f);
      const Eigen::Vector3f dir = (rotation * ray_cam).normalized();
      float best = kNoHit;
      int label = kNothing;
      std::uint8_t r = 0, g = 0, b = 0;
      const auto consider = [&](float t, int l, std::uint8_t cr, std::uint8_t cg, std::uint8_t cb) {
        if (t < best)
        {
          best = t;
          label = l;
          r = cr;
          g = cg;
          b = cb;
        }
      };
      consider(hitBox(table, origin, dir), kTable, table.r, table.g, table.b);
      if (room)
        for (const SyntheticBox* s : { &floor, &wall_x, &wall_y })
          consider(hitBox(*s, origin, dir), kRoom, 120, 120, 125);
      for (std::size_t k = 0; k < boxes.size(); ++k)
        consider(hitBox(boxes[k], origin, dir), kObjectLabel + static_cast<int>(k), boxes[k].r, boxes[k].g, boxes[k].b);
      for (std::size_t k = 0; k < cylinders.size(); ++k)
        consider(hitCylinder(cylinders[k], origin, dir), kObjectLabel + static_cast<int>(boxes.size() + k),
                 cylinders[k].r, cylinders[k].g, cylinders[k].b);

      PointT& p = cloud->at(u, v);
      if (best > camera.max_range)
      {
        p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      // Range noise along the ray; the hit point is in the world frame.
      const float range = best + noise_at_1m * best * best * noise(rng);
      p.getVector3fMap() = ray_cam.normalized() * range;
      p.r = r;
      p.g = g;
      p.b = b;
      if (labels)
      {
        const bool table_side = label == kTable && origin.z() + best * dir.z() < tableTop() - 1e-3f;
        (*labels)[static_cast<std::size_t>(v * camera.width + u)] = table_side ? kRoom : label;
      }
    }
  return cloud;
}

}  // namespace kitchen_perception
