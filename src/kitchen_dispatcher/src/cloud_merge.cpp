#include "kitchen_dispatcher/cloud_merge.h"

namespace kitchen_dispatcher
{
bool sameLayout(const sensor_msgs::PointCloud2& a, const sensor_msgs::PointCloud2& b)
{
  if (a.point_step != b.point_step || a.is_bigendian != b.is_bigendian || a.fields.size() != b.fields.size())
    return false;
  for (std::size_t i = 0; i < a.fields.size(); ++i)
  {
    const auto &fa = a.fields[i], &fb = b.fields[i];
    if (fa.name != fb.name || fa.offset != fb.offset || fa.datatype != fb.datatype || fa.count != fb.count)
      return false;
  }
  return true;
}

std::string cloudDataProblem(const sensor_msgs::PointCloud2& cloud)
{
  // Rows may be padded (row_step > width * point_step): only the points themselves are copied.
  if (cloud.row_step < cloud.width * cloud.point_step || cloud.data.size() < static_cast<std::size_t>(cloud.row_step) * cloud.height)
    return std::to_string(cloud.data.size()) + " bytes of data for " + std::to_string(static_cast<std::size_t>(cloud.width) * cloud.height) +
           " points of " + std::to_string(cloud.point_step) + " bytes";
  return "";
}

bool concatenateClouds(const std::vector<const sensor_msgs::PointCloud2*>& clouds, sensor_msgs::PointCloud2& out,
                       std::string* error)
{
  if (clouds.empty())
  {
    *error = "no cloud to concatenate";
    return false;
  }
  std::size_t points = 0;
  for (const sensor_msgs::PointCloud2* cloud : clouds)
  {
    const std::size_t count = static_cast<std::size_t>(cloud->width) * cloud->height;
    const std::string problem = cloudDataProblem(*cloud);
    if (!problem.empty())
    {
      *error = "cloud in frame '" + cloud->header.frame_id + "' has " + problem;
      return false;
    }
    if (!sameLayout(*cloud, *clouds.front()))
    {
      *error = "clouds with different point fields cannot be concatenated";
      return false;
    }
    points += count;
  }
  sensor_msgs::PointCloud2 merged;
  merged.header = clouds.front()->header;
  merged.fields = clouds.front()->fields;
  merged.is_bigendian = clouds.front()->is_bigendian;
  merged.point_step = clouds.front()->point_step;
  merged.height = 1;
  merged.width = static_cast<uint32_t>(points);
  merged.row_step = merged.width * merged.point_step;
  merged.is_dense = false;
  merged.data.reserve(points * merged.point_step);
  for (const sensor_msgs::PointCloud2* cloud : clouds)
    for (uint32_t row = 0; row < cloud->height; ++row)
    {
      const auto begin = cloud->data.begin() + static_cast<std::ptrdiff_t>(row) * cloud->row_step;
      merged.data.insert(merged.data.end(), begin, begin + static_cast<std::ptrdiff_t>(cloud->width) * cloud->point_step);
    }
  out = std::move(merged);
  return true;
}
}  // namespace kitchen_dispatcher
