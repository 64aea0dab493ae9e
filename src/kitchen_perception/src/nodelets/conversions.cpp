#include "kitchen_perception/ros/conversions.h"

#include <pcl_conversions/pcl_conversions.h>

#include <array>
#include <cstring>

namespace kitchen_perception
{
geometry_msgs::Pose toPose(const OrientedBox& box)
{
  geometry_msgs::Pose pose;
  pose.position.x = box.center.x();
  pose.position.y = box.center.y();
  pose.position.z = box.center.z();
  const Eigen::Quaternionf q = box.orientation().normalized();
  pose.orientation.x = q.x();
  pose.orientation.y = q.y();
  pose.orientation.z = q.z();
  pose.orientation.w = q.w();
  return pose;
}

geometry_msgs::Vector3 toVector(const Eigen::Vector3f& v)
{
  geometry_msgs::Vector3 out;
  out.x = v.x();
  out.y = v.y();
  out.z = v.z();
  return out;
}

OrientedBox toBox(const geometry_msgs::Pose& pose, const geometry_msgs::Vector3& dimensions)
{
  OrientedBox box;
  box.center = Eigen::Vector3f(pose.position.x, pose.position.y, pose.position.z);
  box.axes = Eigen::Quaternionf(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z)
                 .normalized()
                 .toRotationMatrix();
  box.dimensions = Eigen::Vector3f(dimensions.x, dimensions.y, dimensions.z);
  return box;
}

kitchen_msgs::Plane toMsg(const Plane& plane)
{
  kitchen_msgs::Plane msg;
  for (int k = 0; k < 4; ++k)
    msg.coefficients[k] = plane.coefficients[k];
  msg.inlier_count = static_cast<uint32_t>(plane.indices.size());
  return msg;
}

kitchen_msgs::Surface toMsg(const Surface& surface)
{
  kitchen_msgs::Surface msg;
  msg.pose = toPose(surface.box);
  msg.dimensions = toVector(surface.box.dimensions);
  msg.plane_index = static_cast<uint32_t>(surface.plane_index);
  msg.point_count = static_cast<uint32_t>(surface.indices.size());
  return msg;
}

kitchen_msgs::Object toMsg(const Object& object, const std::string& camera)
{
  kitchen_msgs::Object msg;
  msg.shape = kitchen_msgs::Object::SHAPE_UNKNOWN;
  msg.pose = toPose(object.box);
  msg.dimensions = toVector(object.box.dimensions);
  msg.cameras.push_back(camera);
  msg.point_count = static_cast<uint32_t>(object.indices.size());
  msg.indices.assign(object.indices.begin(), object.indices.end());
  return msg;
}

Surface fromMsg(const kitchen_msgs::Surface& msg)
{
  return Surface::fromBox(toBox(msg.pose, msg.dimensions), static_cast<int>(msg.plane_index));
}

std::vector<Surface> fromMsg(const kitchen_msgs::SurfaceArray& msg)
{
  std::vector<Surface> surfaces;
  for (const kitchen_msgs::Surface& s : msg.surfaces)
    surfaces.push_back(fromMsg(s));
  return surfaces;
}

std::vector<PlaneCoefficients> fromMsg(const kitchen_msgs::PlaneArray& msg)
{
  std::vector<PlaneCoefficients> coefficients;
  for (const kitchen_msgs::Plane& p : msg.planes)
    coefficients.emplace_back(p.coefficients[0], p.coefficients[1], p.coefficients[2], p.coefficients[3]);
  return coefficients;
}

visualization_msgs::MarkerArray boxMarkers(const std_msgs::Header& header, const std::vector<OrientedBox>& boxes,
                                           const std::string& ns, float r, float g, float b)
{
  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker clear;
  clear.header = header;
  clear.ns = ns;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  for (std::size_t k = 0; k < boxes.size(); ++k)
  {
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = ns;
    m.id = static_cast<int>(k);
    m.type = visualization_msgs::Marker::CUBE;
    m.action = visualization_msgs::Marker::ADD;
    m.pose = toPose(boxes[k]);
    // rviz does not draw zero-thickness cubes.
    m.scale = toVector(boxes[k].dimensions.cwiseMax(Eigen::Vector3f::Constant(0.002f)));
    m.color.r = r;
    m.color.g = g;
    m.color.b = b;
    m.color.a = 0.4f;
    markers.markers.push_back(m);
  }
  return markers;
}

namespace
{
std::string fieldNames(const sensor_msgs::PointCloud2& msg)
{
  std::string names;
  for (const sensor_msgs::PointField& field : msg.fields)
    names += (names.empty() ? "" : " ") + field.name;
  return names.empty() ? "none" : names;
}

/// True when `field` is one 4-byte value of type `datatype` inside a point of `point_step`
/// bytes (64-bit sum: an offset near 2^32 must not wrap around into the point).
bool holdsOne(const sensor_msgs::PointField* field, std::uint8_t datatype, std::uint32_t point_step)
{
  return field && field->datatype == datatype && field->count == 1 &&
         static_cast<std::uint64_t>(field->offset) + 4 <= point_step;
}
}  // namespace

Cloud cloudFromMsg(const sensor_msgs::PointCloud2& msg)
{
  using sensor_msgs::PointField;
  const std::size_t points = static_cast<std::size_t>(msg.width) * msg.height;
  if (points > kMaxCloudPoints)
    throw InputError("cloud of " + std::to_string(msg.width) + "x" + std::to_string(msg.height) +
                     " points is larger than the limit of " + std::to_string(kMaxCloudPoints));
  if (msg.is_bigendian)
    throw InputError("big-endian cloud: only little-endian point data is converted");
  if (msg.row_step < static_cast<std::size_t>(msg.width) * msg.point_step ||
      msg.data.size() != static_cast<std::size_t>(msg.row_step) * msg.height)
    throw InputError("corrupt cloud: " + std::to_string(msg.data.size()) + " bytes of data for " + std::to_string(msg.width) +
                     "x" + std::to_string(msg.height) + " points of " + std::to_string(msg.point_step) + " bytes (row_step " +
                     std::to_string(msg.row_step) + ")");
  std::array<std::uint32_t, 3> xyz_offsets{};
  for (int k = 0; k < 3; ++k)
  {
    const std::string name(1, "xyz"[k]);
    const PointField* field = findField(msg.fields, name);
    if (!holdsOne(field, PointField::FLOAT32, msg.point_step))
      throw InputError("cloud has no float32 '" + name + "' field (count 1) inside its points (fields: " + fieldNames(msg) + ")");
    xyz_offsets[k] = field->offset;
  }
  // PCL's rules for PointXYZRGB: rgb as float32 or uint32, else rgba as uint32.
  const PointField* rgb = findField(msg.fields, "rgb");
  const PointField* colour = rgb ? rgb : findField(msg.fields, "rgba");
  const bool colour_ok = rgb ? holdsOne(rgb, PointField::FLOAT32, msg.point_step) ||
                                   holdsOne(rgb, PointField::UINT32, msg.point_step)
                             : holdsOne(colour, PointField::UINT32, msg.point_step);
  if (!colour_ok)
    throw InputError("cloud has no rgb (float32 or uint32) or rgba (uint32) field inside its points: objects cannot be "
                     "recognised by colour (fields: " + fieldNames(msg) + ")");

  // Copied here rather than by pcl::fromROSMsg: it copies the whole blob once more first.
  Cloud cloud;
  pcl_conversions::toPCL(msg.header, cloud.header);
  cloud.resize(msg.width, msg.height);
  cloud.is_dense = msg.is_dense;
  for (std::uint32_t v = 0; v < msg.height; ++v)
  {
    const std::uint8_t* row = msg.data.data() + static_cast<std::size_t>(v) * msg.row_step;
    for (std::uint32_t u = 0; u < msg.width; ++u)
    {
      const std::uint8_t* in = row + static_cast<std::size_t>(u) * msg.point_step;
      PointT& p = cloud[static_cast<std::size_t>(v) * msg.width + u];
      std::memcpy(&p.x, in + xyz_offsets[0], 4);
      std::memcpy(&p.y, in + xyz_offsets[1], 4);
      std::memcpy(&p.z, in + xyz_offsets[2], 4);
      std::memcpy(&p.rgba, in + colour->offset, 4);
    }
  }
  return cloud;
}

Cloud::Ptr colouredPoints(const Cloud& cloud, const std::vector<const std::vector<int>*>& sets)
{
  Cloud::Ptr out(new Cloud);
  for (std::size_t k = 0; k < sets.size(); ++k)
  {
    // Well-separated colours from the golden angle in hue.
    const float hue = std::fmod(static_cast<float>(k) * 137.508f, 360.f) / 60.f;
    const float x = 1.f - std::abs(std::fmod(hue, 2.f) - 1.f);
    const float rgb[6][3] = { { 1, x, 0 }, { x, 1, 0 }, { 0, 1, x }, { 0, x, 1 }, { x, 0, 1 }, { 1, 0, x } };
    const float* c = rgb[static_cast<int>(hue) % 6];
    for (int i : *sets[k])
    {
      PointT p = cloud[i];
      p.r = static_cast<std::uint8_t>(255 * c[0]);
      p.g = static_cast<std::uint8_t>(255 * c[1]);
      p.b = static_cast<std::uint8_t>(255 * c[2]);
      out->push_back(p);
    }
  }
  out->header = cloud.header;
  return out;
}

}  // namespace kitchen_perception
