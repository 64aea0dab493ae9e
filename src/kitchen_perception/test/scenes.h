// Synthetic scenes shared by the gtests.
#pragma once

#include "kitchen_perception/surface_segmentation.h"
#include "kitchen_perception/synthetic_scene.h"

namespace kitchen_perception
{
namespace test
{
/// A Kinect v2-like camera 1.1 m from the table centre, 0.8 m above the top.
inline SyntheticCamera tableCamera(const SyntheticScene& scene)
{
  return SyntheticCamera::lookingAt(Eigen::Vector3f(-0.9f, -0.5f, scene.tableTop() + 0.8f),
                                    Eigen::Vector3f(0.f, 0.f, scene.tableTop()));
}

/// Kinect v2-like range noise: 1.5 mm at 1 m.
constexpr float kNoise = 0.0015f;

/// Points of `cloud` moved to the world frame of `camera`.
inline Cloud::Ptr toWorld(const Cloud& cloud, const SyntheticCamera& camera)
{
  Cloud::Ptr world(new Cloud(cloud));
  for (PointT& p : world->points)
    if (isFinite(p))
      p.getVector3fMap() = camera.world_from_camera * p.getVector3fMap();
  return world;
}

/// An organized width x height cloud whose pixel (u, v) is `point_of(u, v)`.
template <class PointOf>
Cloud gridCloud(int width, int height, PointOf point_of)
{
  Cloud cloud(static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height));
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      cloud[static_cast<std::size_t>(v * width + u)].getVector3fMap() = point_of(u, v);
  return cloud;
}

/// A level surface at height `z` (normal +z), a square of `size` m centred on (x, y).
inline Surface levelSurface(float size, float x = 0.f, float y = 0.f, float z = 0.f)
{
  OrientedBox box;
  box.center = Eigen::Vector3f(x, y, z);
  box.dimensions = Eigen::Vector3f(size, size, 0.01f);
  return Surface::fromBox(box);
}
}  // namespace test
}  // namespace kitchen_perception
