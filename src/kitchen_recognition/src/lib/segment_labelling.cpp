#include "kitchen_recognition/segment_labelling.h"

#include <cmath>
#include <limits>

namespace kitchen_recognition
{
Cloud::Ptr cloudFromRgbd(const cv::Mat& depth_mm, const cv::Mat& bgr, const Intrinsics& k)
{
  if (depth_mm.empty() || bgr.empty())
    throw InputError("cloudFromRgbd: empty image");
  if (depth_mm.type() != CV_16UC1 || bgr.type() != CV_8UC3)
    throw InputError("cloudFromRgbd: expected 16UC1 depth and bgr8 colour");
  if (depth_mm.size() != bgr.size())
    throw InputError("cloudFromRgbd: depth and colour images differ in size");
  if (!(k.fx > 0) || !(k.fy > 0))
    throw InputError("cloudFromRgbd: focal lengths must be positive");
  auto cloud = Cloud::Ptr(new Cloud(std::uint32_t(depth_mm.cols), std::uint32_t(depth_mm.rows)));
  cloud->is_dense = false;
  const float bad = std::numeric_limits<float>::quiet_NaN();
  // As depth_image_proc: unit scaling folded into 1 / f, centre subtracted per pixel.
  const double scale_x = 0.001 / k.fx, scale_y = 0.001 / k.fy;
  for (int v = 0; v < depth_mm.rows; ++v)
  {
    const auto* d = depth_mm.ptr<std::uint16_t>(v);
    const auto* c = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < depth_mm.cols; ++u)
    {
      PointT& p = (*cloud)(std::uint32_t(u), std::uint32_t(v));
      if (d[u] == 0)
        p.x = p.y = p.z = bad;
      else
      {
        p.x = float((u - k.cx) * d[u] * scale_x);
        p.y = float((v - k.cy) * d[u] * scale_y);
        p.z = float(d[u] * 0.001);
      }
      p.b = c[u][0];
      p.g = c[u][1];
      p.r = c[u][2];
    }
  }
  return cloud;
}

SegmentTruth labelSegment(const Cloud& world_cloud, const std::vector<int>& indices,
                          const std::vector<GroundTruthBox>& boxes, const SegmentLabellingParams& params)
{
  std::vector<int> inside(boxes.size(), 0);
  std::vector<Eigen::Isometry3f> box_from_world;
  std::vector<Eigen::Vector3f> half;
  for (const auto& b : boxes)
  {
    box_from_world.push_back(b.world_from_box.inverse());
    half.push_back(b.dimensions / 2 + Eigen::Vector3f::Constant(params.margin));
  }
  SegmentTruth truth;
  for (int i : indices)
  {
    if (i < 0 || std::size_t(i) >= world_cloud.size())
      throw InputError("labelSegment: index outside the cloud");
    const PointT& p = world_cloud[std::size_t(i)];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      continue;
    ++truth.points;
    const Eigen::Vector3f q(p.x, p.y, p.z);
    for (std::size_t b = 0; b < boxes.size(); ++b)
      if (((box_from_world[b] * q).cwiseAbs() - half[b]).maxCoeff() <= 0)
        ++inside[b];
  }
  int best = -1;
  for (std::size_t b = 0; b < boxes.size(); ++b)
    if (inside[b] > 0 && (best < 0 || inside[b] > inside[std::size_t(best)]))
      best = int(b);
  truth.label = kBackgroundLabel;
  if (best >= 0 && truth.points > 0)
  {
    truth.overlap = boxes[std::size_t(best)].label;
    truth.fraction = float(inside[std::size_t(best)]) / float(truth.points);
    if (truth.fraction >= params.min_fraction)
    {
      truth.label = truth.overlap;
      truth.shape = boxes[std::size_t(best)].shape;
    }
  }
  return truth;
}

}  // namespace kitchen_recognition
