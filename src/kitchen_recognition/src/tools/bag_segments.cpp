#include "bag_segments.h"
#include "tool_common.h"

#include <kitchen_perception/pcd_file.h>
#include <kitchen_rgbd/image_codec.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <ros/package.h>
#include <sensor_msgs/CompressedImage.h>
#include <tf2/exceptions.h>
#include <tf2_eigen/tf2_eigen.h>

#include <iostream>
#include <map>
#include <stdexcept>

namespace kitchen_recognition
{
namespace tools
{
namespace kp = kitchen_perception;

BagSegmentsOptions bagSegmentsOptions(const kp::tools::Args& args, float default_min_fraction)
{
  BagSegmentsOptions options;
  options.perception_params = args.get("perception-params", "");
  options.reference_dir = args.get("reference-dir", "");
  options.labelling.min_fraction = float(args.number("min-fraction", default_min_fraction));
  return options;
}

BagSegmentsOptions withDefaults(BagSegmentsOptions options)
{
  if (options.perception_params.empty())
    options.perception_params = ros::package::getPath("kitchen_perception") + "/config/default.yaml";
  if (options.reference_dir.empty())
    options.reference_dir = ros::package::getPath("kitchen_bringup") + "/config/ground_truth";
  return options;
}

std::string cameraOf(const std::string& topic)
{
  const std::size_t start = topic.find_first_not_of('/');
  const std::size_t end = topic.find("/sd/", start);
  return start == std::string::npos || end == std::string::npos ? "" : topic.substr(start, end - start);
}

Intrinsics intrinsicsOf(const sensor_msgs::CameraInfo& info)
{
  Intrinsics k;
  k.fx = info.K[0];
  k.fy = info.K[4];
  k.cx = info.K[2];
  k.cy = info.K[5];
  return k;
}

std::vector<GroundTruthBox> groundTruthBoxes(const kitchen_msgs::ObjectArray& objects, const std::string& world_frame,
                                             const std::string& where)
{
  if (objects.header.frame_id != world_frame)
    throw std::runtime_error(where + ": ground truth in " + objects.header.frame_id + ", not " + world_frame);
  std::vector<GroundTruthBox> boxes;
  for (const auto& o : objects.objects)
  {
    Eigen::Isometry3d world_from_box;
    tf2::fromMsg(o.pose, world_from_box);
    boxes.push_back({ o.label, Shape(o.shape), world_from_box.cast<float>(),
                      Eigen::Vector3d(o.dimensions.x, o.dimensions.y, o.dimensions.z).cast<float>() });
  }
  return boxes;
}

std::unique_ptr<tf2::BufferCore> staticTransforms(const std::vector<tf2_msgs::TFMessage>& messages)
{
  auto transforms = std::make_unique<tf2::BufferCore>();
  for (const auto& message : messages)
    for (const auto& t : message.transforms)
      transforms->setTransform(t, "bag", true);
  return transforms;
}

Eigen::Isometry3d staticTransform(const tf2::BufferCore& transforms, const std::string& target,
                                  const std::string& source)
{
  try
  {
    return tf2::transformToEigen(transforms.lookupTransform(target, source, ros::Time(0)));
  }
  catch (const tf2::TransformException& e)
  {
    throw std::runtime_error("no static transform " + target + " -> " + source + ": " + e.what());
  }
}

std::unique_ptr<kp::Pipeline> cameraPipeline(const kp::PipelineParams& params, const BagSegmentsOptions& options,
                                             const tf2::BufferCore& transforms, const std::string& camera,
                                             const std::string& optical_frame)
{
  auto pipeline = std::make_unique<kp::Pipeline>(params);
  const std::string& world = options.world_frame;
  if (options.reference_dir == "true")
    pipeline->registrar().setInitialTransform((staticTransform(transforms, world, camera + "_true_link") *
                                               staticTransform(transforms, camera + "_link", optical_frame))
                                                  .cast<float>());
  else
    pipeline->registrar().setInitialTransform(staticTransform(transforms, world, optical_frame).cast<float>());
  if (options.reference_dir != "none" && options.reference_dir != "true")
    pipeline->registrar().setGroundTruth(*kp::loadPcd(options.reference_dir + "/" + camera + ".pcd"));
  return pipeline;
}

namespace
{
bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// One camera's segmentation state across frames (ICP on the first frames) and the
/// messages of its current frame.
struct CameraState
{
  std::unique_ptr<kp::Pipeline> pipeline;
  int frames = 0;
  sensor_msgs::CameraInfo::ConstPtr info;
  sensor_msgs::CompressedImage::ConstPtr depth, colour;
};

/// Replays one bag. Every message of one frame shares its stamp; a frame is complete
/// when the stamp changes or the bag ends.
class BagReplay
{
public:
  BagReplay(const std::string& path, const BagSegmentsOptions& options,
            const std::function<void(const CameraFrame&)>& visit)
    : path_(path), options_(withDefaults(options)), visit_(visit)
  {
    params_.load(options_.perception_params);
    try
    {
      bag_.open(path, rosbag::bagmode::Read);
    }
    catch (const rosbag::BagException& e)
    {
      throw std::runtime_error(path + ": " + e.what());
    }
    std::vector<tf2_msgs::TFMessage> statics;
    for (const rosbag::MessageInstance& m : rosbag::View(bag_, rosbag::TopicQuery("/tf_static")))
      if (auto msg = m.instantiate<tf2_msgs::TFMessage>())
        statics.push_back(*msg);
    transforms_ = staticTransforms(statics);
  }

  void run()
  {
    bool started = false;
    for (const rosbag::MessageInstance& m : rosbag::View(bag_))
    {
      if (m.getTopic() == "/tf_static" || m.getTopic() == "/tf")
        continue;
      if (!started)
        first_ = current_ = m.getTime();
      started = true;
      if (m.getTime() != current_)
      {
        processFrame();
        current_ = m.getTime();
      }
      route(m);
    }
    if (started)
      processFrame();
    if (cameras_.empty())
      throw std::runtime_error(path_ + ": no /camN/sd/ images");
  }

private:
  /// Keeps a message for the frame being collected.
  void route(const rosbag::MessageInstance& m)
  {
    const std::string& topic = m.getTopic();
    if (topic == "/kitchen_sim/ground_truth/objects")
    {
      if (const auto msg = m.instantiate<kitchen_msgs::ObjectArray>())
        boxes_ = groundTruthBoxes(*msg, options_.world_frame, path_);
      return;
    }
    const std::string camera = cameraOf(topic);
    if (camera.empty())
      return;
    CameraState& state = cameras_[camera];
    if (endsWith(topic, "/camera_info"))
      state.info = m.instantiate<sensor_msgs::CameraInfo>();
    else if (endsWith(topic, "/image_depth/compressed"))
      state.depth = m.instantiate<sensor_msgs::CompressedImage>();
    else if (endsWith(topic, "/image_color_rect/compressed"))
      state.colour = m.instantiate<sensor_msgs::CompressedImage>();
  }

  void processFrame()
  {
    for (auto& [name, state] : cameras_)
    {
      if (!state.info || !state.depth || !state.colour)
        continue;
      CameraFrame frame;
      if (segment(name, state, frame))
        visit_(frame);
      ++state.frames;
      state.depth.reset();
      state.colour.reset();
    }
  }

  /// Decodes and segments one camera's images into `frame`; false for a frame the
  /// segmentation drops, as the nodelets do.
  bool segment(const std::string& name, CameraState& state, CameraFrame& frame)
  {
    frame.bag = path_;
    frame.camera = name;
    frame.time = (current_ - first_).toSec();
    frame.frame = state.frames;
    double start = cpuMs();
    const kitchen_rgbd::DecodedImage depth = kitchen_rgbd::decodeCompressed(state.depth->data, state.depth->format);
    const kitchen_rgbd::DecodedImage colour = kitchen_rgbd::decodeCompressed(state.colour->data, state.colour->format);
    const Cloud::Ptr camera_cloud = cloudFromRgbd(depth.image, colour.image, intrinsicsOf(*state.info));
    frame.decode_cpu_ms = cpuMs() - start;
    if (!state.pipeline)
      state.pipeline = cameraPipeline(params_, options_, *transforms_, name, state.depth->header.frame_id);
    frame.icp_frame = state.pipeline->registrar().refining();
    start = cpuMs();
    kp::PipelineResult result;
    try
    {
      result = state.pipeline->run(camera_cloud);
    }
    catch (const kp::InputError& e)
    {
      std::cerr << path_ << " " << name << " at " << frame.time << " s: frame dropped: " << e.what() << "\n";
      return false;
    }
    frame.segmentation_cpu_ms = cpuMs() - start;
    frame.cloud = result.clouds.cut;
    frame.viewpoint = result.world_from_camera.translation();
    frame.world_from_camera = result.world_from_camera;
    for (const auto& b : boxes_)
      frame.ground_truth_labels.push_back(b.label);
    for (auto& object : result.objects)
    {
      const SegmentTruth truth = labelSegment(*frame.cloud, object.indices, boxes_, options_.labelling);
      frame.segments.push_back({ std::move(object.indices), truth });
    }
    return true;
  }

  std::string path_;
  BagSegmentsOptions options_;
  std::function<void(const CameraFrame&)> visit_;
  kp::PipelineParams params_;
  rosbag::Bag bag_;
  std::unique_ptr<tf2::BufferCore> transforms_;
  std::map<std::string, CameraState> cameras_;
  std::vector<GroundTruthBox> boxes_;
  ros::Time first_, current_;
};
}  // namespace

void forEachCameraFrame(const std::string& bag_path, const BagSegmentsOptions& options,
                        const std::function<void(const CameraFrame&)>& visit)
{
  BagReplay(bag_path, options, visit).run();
}

}  // namespace tools
}  // namespace kitchen_recognition
