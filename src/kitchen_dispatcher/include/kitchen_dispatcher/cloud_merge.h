// Concatenation of the object-point clouds of several cameras into one (for rviz and
// planners: every object point on the table in one message).
#pragma once

#include <sensor_msgs/PointCloud2.h>

#include <string>
#include <vector>

namespace kitchen_dispatcher
{
/** Appends the points of every cloud (same fields and point layout, any width/height) to one
 *  unorganized cloud with the first cloud's header. Returns false, with the reason in *error,
 *  when a layout differs or a cloud's data does not match its size; out is then unchanged. */
bool concatenateClouds(const std::vector<const sensor_msgs::PointCloud2*>& clouds, sensor_msgs::PointCloud2& out,
                       std::string* error);
}  // namespace kitchen_dispatcher
