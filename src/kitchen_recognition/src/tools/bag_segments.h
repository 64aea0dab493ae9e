// BagSegments: replays a kitchen_sim bag (compressed depth and colour,
// camera_info, tf_static, ground-truth objects) through kitchen_perception's
// segmentation, camera by camera, and labels every segment from the
// ground truth: the recogniser's input exactly as the camera pipeline
// (kitchen_bringup/camera_pipeline.launch) gives it, with the truth beside it.
#pragma once

#include "kitchen_recognition/segment_labelling.h"

#include <kitchen_perception/pipeline.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace kitchen_recognition
{
namespace tools
{
struct BagSegmentsOptions
{
  /// YAML of kitchen_perception's stage parameters ("" = its config/default.yaml).
  std::string perception_params;
  /// Directory with <camera>.pcd reference clouds for the ICP refinement
  /// ("" = kitchen_bringup's config/ground_truth; "none" keeps the bag's
  /// tf; "true" takes the simulator's true camera pose, world ->
  /// <camera>_true_link, and runs no ICP: a ground truth for training, not
  /// what the camera pipeline does).
  std::string reference_dir;
  std::string world_frame = "world";
  SegmentLabellingParams labelling;
};

struct Segment
{
  std::vector<int> indices;  ///< into CameraFrame::cloud
  SegmentTruth truth;
};

/// One camera's frame after segmentation.
struct CameraFrame
{
  std::string bag;
  std::string camera;      ///< "cam1"...
  double time = 0;         ///< seconds since the bag's first frame
  int frame = 0;           ///< index of the frame in this camera's sequence
  kitchen_perception::Cloud::ConstPtr cloud;  ///< world frame, cut, organized like the image
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  ///< registered camera position (world)
  Eigen::Isometry3f world_from_camera = Eigen::Isometry3f::Identity();  ///< the registration
  std::vector<Segment> segments;
  std::vector<std::string> ground_truth_labels;  ///< every object of the ground truth, in its order
  bool icp_frame = false;  ///< the registration ran ICP on this frame
  double decode_cpu_ms = 0;        ///< image decoding and cloud building
  double segmentation_cpu_ms = 0;  ///< all kitchen_perception stages
};

/// Calls `visit` for every camera frame of `bag`, in time order. Throws
/// std::runtime_error for an unreadable bag, missing transforms or reference
/// clouds, undecodable images.
void forEachCameraFrame(const std::string& bag, const BagSegmentsOptions& options,
                        const std::function<void(const CameraFrame&)>& visit);

/// CPU time of this thread in milliseconds (the figures are one-core figures
/// on a shared machine).
double cpuMs();

}  // namespace tools
}  // namespace kitchen_recognition
