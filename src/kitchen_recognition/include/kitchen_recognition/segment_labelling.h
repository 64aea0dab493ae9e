// Ground truth for recognition on real segments: the organized cloud a bag's
// depth and colour images stand for, and the label of each segmented cluster
// from the simulator's world-frame object boxes (bags carry no per-pixel
// labels). ROS-free; the bag tools feed it from rosbag.
#pragma once

#include "kitchen_recognition/recogniser.h"

#include <opencv2/core.hpp>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace kitchen_recognition
{
// A segment that is none of the objects (arm, hand...) is kBackgroundLabel.

/// Pinhole intrinsics of sensor_msgs/CameraInfo's K (no distortion: the
/// images are rectified).
struct Intrinsics
{
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

/// The organized XYZRGB cloud exactly as depth_image_proc's
/// point_cloud_xyzrgb builds it: 16UC1 depth in millimetres (0 = no return,
/// NaN point), x = (u - cx) z / fx, y = (v - cy) z / fy, colour from the
/// registered bgr8 image. Throws InputError for empty images, images of
/// different sizes or types other than CV_16UC1 / CV_8UC3, or fx, fy <= 0.
Cloud::Ptr cloudFromRgbd(const cv::Mat& depth_mm, const cv::Mat& bgr, const Intrinsics& k);

/// A ground-truth object: box centre and axes (world <- box) and edge lengths.
struct GroundTruthBox
{
  std::string label;
  Shape shape = Shape::kUnknown;
  Eigen::Isometry3f world_from_box = Eigen::Isometry3f::Identity();
  Eigen::Vector3f dimensions = Eigen::Vector3f::Zero();
};

struct SegmentLabellingParams
{
  float margin = 0.02f;        ///< m added to every side of a box (calibration, noise, flying pixels)
  float min_fraction = 0.5f;   ///< a segment is an object when this fraction of its points lie in its box
};

/// The truth of one segment.
struct SegmentTruth
{
  std::string label;           ///< the object's label, or kBackgroundLabel
  Shape shape = Shape::kUnknown;  ///< the object's shape (kUnknown for background)
  std::string overlap;         ///< the object holding most of its points ("" if none), also for background
  float fraction = 0;          ///< fraction of the segment's finite points in that object's box
  int points = 0;              ///< finite points of the segment
};

/// Labels a segment of an organized cloud in the world frame (indices row *
/// width + column) by the box holding most of its points. Points in several
/// boxes count for each.
SegmentTruth labelSegment(const Cloud& world_cloud, const std::vector<int>& indices,
                          const std::vector<GroundTruthBox>& boxes,
                          const SegmentLabellingParams& params = SegmentLabellingParams());

}  // namespace kitchen_recognition
