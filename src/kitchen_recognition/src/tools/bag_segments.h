// BagSegments: replays a kitchen_sim bag (compressed depth and colour,
// camera_info, tf_static, ground-truth objects) through kitchen_perception's
// segmentation, camera by camera, and labels every segment from the
// ground truth: the recogniser's input exactly as the camera pipeline
// (kitchen_bringup/camera_pipeline.launch) gives it, with the truth beside it.
#pragma once

#include "kitchen_recognition/segment_labelling.h"

#include <kitchen_msgs/ObjectArray.h>
#include <kitchen_perception/pipeline.h>
#include <kitchen_perception/tool_util.h>
#include <sensor_msgs/CameraInfo.h>
#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

#include <functional>
#include <memory>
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

/// The bag options of the tools' --perception-params, --reference-dir and --min-fraction.
BagSegmentsOptions bagSegmentsOptions(const kitchen_perception::tools::Args& args, float default_min_fraction);
/// The options with their defaults filled in: kitchen_perception's config/default.yaml and
/// kitchen_bringup's reference clouds (config/ground_truth).
BagSegmentsOptions withDefaults(BagSegmentsOptions options);

/// Calls `visit` for every camera frame of `bag`, in time order. Throws
/// std::runtime_error for an unreadable bag, missing transforms or reference
/// clouds, undecodable images.
void forEachCameraFrame(const std::string& bag, const BagSegmentsOptions& options,
                        const std::function<void(const CameraFrame&)>& visit);

// The steps of forEachCameraFrame.

/// "cam1" of "/cam1/sd/image_depth/compressed"; "" for a topic of no camera.
std::string cameraOf(const std::string& topic);

/// The pinhole intrinsics of a camera_info's K.
Intrinsics intrinsicsOf(const sensor_msgs::CameraInfo& info);

/// The objects of a ground-truth message as boxes. Throws std::runtime_error naming
/// `where` when the message is not in `world_frame`.
std::vector<GroundTruthBox> groundTruthBoxes(const kitchen_msgs::ObjectArray& objects, const std::string& world_frame,
                                             const std::string& where);

/// A transform buffer holding the static transforms of /tf_static messages.
std::unique_ptr<tf2::BufferCore> staticTransforms(const std::vector<tf2_msgs::TFMessage>& messages);

/// target <- source from static transforms. Throws std::runtime_error "no static
/// transform <target> -> <source>: ..." when they do not connect.
Eigen::Isometry3d staticTransform(const tf2::BufferCore& transforms, const std::string& target,
                                  const std::string& source);

/// A camera's segmentation pipeline with the registration's start: the bag's
/// world <- `optical_frame`, or (reference_dir "true") the simulator's true pose,
/// and the ICP reference cloud <reference_dir>/<camera>.pcd unless the bag's tf
/// or the true pose are kept. Throws std::runtime_error or InputError.
std::unique_ptr<kitchen_perception::Pipeline> cameraPipeline(const kitchen_perception::PipelineParams& params,
                                                             const BagSegmentsOptions& options,
                                                             const tf2::BufferCore& transforms,
                                                             const std::string& camera,
                                                             const std::string& optical_frame);

}  // namespace tools
}  // namespace kitchen_recognition
