#include "cloud_overlay.h"

#include "kitchen_perception/grid_projection.h"
#include "kitchen_perception/tool_util.h"

namespace kitchen_perception
{
namespace tools
{
namespace
{
/// Rows below which a picture is enlarged: a sparse cloud's grid has few pixels
/// (PCL's industrial_training_table.pcd: about 130 x 90), too few to see its objects.
constexpr int kMinPictureRows = 360;

/// `grid` with each pixel a `scale` x `scale` block, and the objects' pixels with it.
Cloud enlarged(const Cloud& grid, std::vector<Object>& objects, int scale)
{
  Cloud large(grid.width * scale, grid.height * scale);
  for (std::uint32_t v = 0; v < large.height; ++v)
    for (std::uint32_t u = 0; u < large.width; ++u)
      large.at(u, v) = grid.at(u / scale, v / scale);
  for (Object& object : objects)
  {
    std::vector<int> pixels;
    for (int pixel : object.indices)
    {
      const int u = pixel % static_cast<int>(grid.width), v = pixel / static_cast<int>(grid.width);
      for (int dv = 0; dv < scale; ++dv)
        for (int du = 0; du < scale; ++du)
          pixels.push_back((v * scale + dv) * static_cast<int>(large.width) + u * scale + du);
    }
    object.indices = std::move(pixels);
  }
  return large;
}
}  // namespace

cv::Mat overlayAnyCloud(const Cloud& cloud, const std::vector<Object>& objects)
{
  if (cloud.height > 1)
    return overlayObjects(cloud, objects);
  const Eigen::Isometry3f eye(Eigen::Translation3f(viewpointOf(cloud)));
  const PixelGrid grid(cloud, projectionCamera(cloud, eye, Eigen::Vector3f::UnitZ()));
  std::vector<Object> on_grid(objects);
  for (Object& object : on_grid)
    object.indices = grid.pixelsOf(object.indices);
  const int scale = std::max(1, kMinPictureRows / static_cast<int>(grid.grid().height));
  if (scale == 1)
    return overlayObjects(grid.grid(), on_grid);
  return overlayObjects(enlarged(grid.grid(), on_grid, scale), on_grid);
}

}  // namespace tools
}  // namespace kitchen_perception
