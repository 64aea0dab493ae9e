#include "cloud_overlay.h"

#include "kitchen_perception/grid_projection.h"
#include "kitchen_perception/tool_util.h"

namespace kitchen_perception
{
namespace tools
{
cv::Mat overlayAnyCloud(const Cloud& cloud, const std::vector<Object>& objects)
{
  if (cloud.height > 1)
    return overlayObjects(cloud, objects);
  const Eigen::Isometry3f eye(Eigen::Translation3f(viewpointOf(cloud)));
  const GridProjection projection(cloud, fitPinhole(cloud, projectionPose(cloud, eye, Eigen::Vector3f::UnitZ())));
  std::vector<int> pixel_of(cloud.size(), -1);
  for (int pixel = 0; pixel < static_cast<int>(projection.grid().size()); ++pixel)
    if (projection.inputIndex(pixel) >= 0)
      pixel_of[projection.inputIndex(pixel)] = pixel;
  std::vector<Object> on_grid(objects);
  for (Object& object : on_grid)
  {
    std::vector<int> pixels;
    for (int i : object.indices)
      if (pixel_of[i] >= 0)
        pixels.push_back(pixel_of[i]);
    object.indices = std::move(pixels);
  }
  return overlayObjects(projection.grid(), on_grid);
}

}  // namespace tools
}  // namespace kitchen_perception
