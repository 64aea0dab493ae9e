#include "bag_segments.h"

#include <kitchen_msgs/ObjectArray.h>
#include <kitchen_rgbd/image_codec.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <ros/package.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <tf2_msgs/TFMessage.h>

#include <kitchen_perception/pcd_file.h>

#include <ctime>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace kitchen_recognition
{
namespace tools
{
namespace
{
namespace kp = kitchen_perception;

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t)
{
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  e.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  e.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z).normalized().toRotationMatrix();
  return e;
}

Eigen::Isometry3f toEigen(const geometry_msgs::Pose& p)
{
  Eigen::Isometry3f e = Eigen::Isometry3f::Identity();
  e.translation() = Eigen::Vector3f(float(p.position.x), float(p.position.y), float(p.position.z));
  e.linear() = Eigen::Quaternionf(float(p.orientation.w), float(p.orientation.x), float(p.orientation.y),
                                  float(p.orientation.z))
                   .normalized()
                   .toRotationMatrix();
  return e;
}

/// The static transforms of a bag: parent <- child per child frame.
class StaticTree
{
public:
  void add(const tf2_msgs::TFMessage& msg)
  {
    for (const auto& t : msg.transforms)
      parents_[t.child_frame_id] = { t.header.frame_id, toEigen(t.transform) };
  }
  /// root <- frame. Throws std::runtime_error when `frame` does not lead to `root`.
  Eigen::Isometry3d lookup(const std::string& root, const std::string& frame) const
  {
    Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
    std::string f = frame;
    for (int depth = 0; f != root; ++depth)
    {
      const auto it = parents_.find(f);
      if (it == parents_.end() || depth > 32)
        throw std::runtime_error("no static transform " + root + " -> " + frame);
      result = it->second.second * result;
      f = it->second.first;
    }
    return result;
  }

private:
  std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> parents_;
};

/// One camera's segmentation state across frames (ICP on the first frames).
struct CameraState
{
  std::unique_ptr<kp::Pipeline> pipeline;
  int frames = 0;
  sensor_msgs::CameraInfo::ConstPtr info;
  sensor_msgs::CompressedImage::ConstPtr depth, colour;
};

std::string cameraOf(const std::string& topic)
{
  // "/cam1/sd/image_depth/compressed" -> "cam1"
  const std::size_t start = topic.find_first_not_of('/');
  const std::size_t end = topic.find("/sd/", start);
  return end == std::string::npos ? "" : topic.substr(start, end - start);
}

bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

double cpuMs()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

void forEachCameraFrame(const std::string& bag_path, const BagSegmentsOptions& options,
                        const std::function<void(const CameraFrame&)>& visit)
{
  kp::PipelineParams params;
  params.load(options.perception_params.empty() ?
                  ros::package::getPath("kitchen_perception") + "/config/default.yaml" :
                  options.perception_params);
  std::string reference_dir = options.reference_dir;
  if (reference_dir.empty())
    reference_dir = ros::package::getPath("kitchen_bringup") + "/config/ground_truth";

  rosbag::Bag bag;
  try
  {
    bag.open(bag_path, rosbag::bagmode::Read);
  }
  catch (const rosbag::BagException& e)
  {
    throw std::runtime_error(bag_path + ": " + e.what());
  }
  StaticTree tree;
  {
    rosbag::View statics(bag, rosbag::TopicQuery(std::vector<std::string>{ "/tf_static" }));
    for (const rosbag::MessageInstance& m : statics)
      if (auto msg = m.instantiate<tf2_msgs::TFMessage>())
        tree.add(*msg);
  }

  std::map<std::string, CameraState> cameras;
  std::vector<GroundTruthBox> boxes;
  ros::Time first, current;
  // Every message of one frame shares its stamp; a frame is complete when the
  // stamp changes or the bag ends.
  auto process = [&]() {
    for (auto& [name, state] : cameras)
    {
      if (!state.info || !state.depth || !state.colour)
        continue;
      CameraFrame frame;
      frame.bag = bag_path;
      frame.camera = name;
      frame.time = (current - first).toSec();
      frame.frame = state.frames;
      double start = cpuMs();
      const kitchen_rgbd::DecodedImage depth = kitchen_rgbd::decodeCompressed(state.depth->data, state.depth->format);
      const kitchen_rgbd::DecodedImage colour =
          kitchen_rgbd::decodeCompressed(state.colour->data, state.colour->format);
      Intrinsics k;
      k.fx = state.info->K[0];
      k.fy = state.info->K[4];
      k.cx = state.info->K[2];
      k.cy = state.info->K[5];
      const Cloud::Ptr camera_cloud = cloudFromRgbd(depth.image, colour.image, k);
      frame.decode_cpu_ms = cpuMs() - start;

      if (!state.pipeline)
      {
        state.pipeline = std::make_unique<kp::Pipeline>(params);
        const std::string& optical = state.depth->header.frame_id;
        if (options.reference_dir == "true")
          state.pipeline->registrar().setInitialTransform(
              (tree.lookup(options.world_frame, name + "_true_link") * tree.lookup(name + "_link", optical))
                  .cast<float>());
        else
          state.pipeline->registrar().setInitialTransform(tree.lookup(options.world_frame, optical).cast<float>());
        if (options.reference_dir != "none" && options.reference_dir != "true")
        {
          const std::string path = reference_dir + "/" + name + ".pcd";
          state.pipeline->registrar().setGroundTruth(*kp::loadPcd(path));
        }
      }
      frame.icp_frame = state.pipeline->registrar().refining();
      start = cpuMs();
      kp::PipelineResult result;
      try
      {
        result = state.pipeline->run(camera_cloud);
      }
      catch (const kp::InputError& e)
      {
        // As the nodelets: a frame the segmentation cannot process is dropped.
        std::cerr << bag_path << " " << name << " at " << frame.time << " s: frame dropped: " << e.what() << "\n";
        ++state.frames;
        state.depth.reset();
        state.colour.reset();
        continue;
      }
      frame.segmentation_cpu_ms = cpuMs() - start;
      frame.cloud = result.clouds.cut;
      frame.viewpoint = result.world_from_camera.translation();
      frame.world_from_camera = result.world_from_camera;
      for (const auto& b : boxes)
        frame.ground_truth_labels.push_back(b.label);
      for (auto& object : result.objects)
      {
        Segment s;
        s.truth = labelSegment(*frame.cloud, object.indices, boxes, options.labelling);
        s.indices = std::move(object.indices);
        frame.segments.push_back(std::move(s));
      }
      ++state.frames;
      visit(frame);
      state.depth.reset();
      state.colour.reset();
    }
  };

  rosbag::View view(bag);
  bool started = false;
  for (const rosbag::MessageInstance& m : view)
  {
    const std::string& topic = m.getTopic();
    if (topic == "/tf_static" || topic == "/tf")
      continue;
    if (!started)
    {
      first = current = m.getTime();
      started = true;
    }
    if (m.getTime() != current)
    {
      process();
      current = m.getTime();
    }
    if (topic == "/kitchen_sim/ground_truth/objects")
    {
      const auto msg = m.instantiate<kitchen_msgs::ObjectArray>();
      if (!msg)
        continue;
      if (msg->header.frame_id != options.world_frame)
        throw std::runtime_error(bag_path + ": ground truth in " + msg->header.frame_id + ", not " +
                                 options.world_frame);
      boxes.clear();
      for (const auto& o : msg->objects)
        boxes.push_back({ o.label, Shape(o.shape), toEigen(o.pose),
                          Eigen::Vector3f(float(o.dimensions.x), float(o.dimensions.y), float(o.dimensions.z)) });
      continue;
    }
    const std::string camera = cameraOf(topic);
    if (camera.empty())
      continue;
    CameraState& state = cameras[camera];
    if (endsWith(topic, "/camera_info"))
      state.info = m.instantiate<sensor_msgs::CameraInfo>();
    else if (endsWith(topic, "/image_depth/compressed"))
      state.depth = m.instantiate<sensor_msgs::CompressedImage>();
    else if (endsWith(topic, "/image_color_rect/compressed"))
      state.colour = m.instantiate<sensor_msgs::CompressedImage>();
  }
  if (started)
    process();
  if (cameras.empty())
    throw std::runtime_error(bag_path + ": no /camN/sd/ images");
}

}  // namespace tools
}  // namespace kitchen_recognition
