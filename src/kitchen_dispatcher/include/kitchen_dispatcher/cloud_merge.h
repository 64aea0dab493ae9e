// Concatenation of the object-point clouds of several cameras into one (for rviz and
// planners: every object point on the table in one message).
#pragma once

#include <sensor_msgs/PointCloud2.h>

#include <string>
#include <vector>

namespace kitchen_dispatcher
{
/** True when both clouds have the same point fields, point step and byte order. */
bool sameLayout(const sensor_msgs::PointCloud2& a, const sensor_msgs::PointCloud2& b);

/** Why a cloud's data does not match its size ("N bytes of data for M points of K bytes"), "" when it does. */
std::string cloudDataProblem(const sensor_msgs::PointCloud2& cloud);

/** Appends the points of every cloud (same fields and point layout, any width/height) to one
 *  unorganized cloud with the first cloud's header. Returns false, with the reason in *error,
 *  when a layout differs or a cloud's data does not match its size; out is then unchanged. */
bool concatenateClouds(const std::vector<const sensor_msgs::PointCloud2*>& clouds, sensor_msgs::PointCloud2& out,
                       std::string* error);
}  // namespace kitchen_dispatcher
