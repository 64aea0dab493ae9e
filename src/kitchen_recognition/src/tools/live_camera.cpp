#include "live_camera.h"

#include <pcl_conversions/pcl_conversions.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <stdexcept>

namespace kitchen_recognition
{
namespace tools
{
namespace
{
namespace kp = kitchen_perception;
constexpr double kSilenceS = 10;  // a camera that sends nothing this long is not running
}  // namespace

void forEachLiveFrame(int argc, char** argv, const std::string& camera, const BagSegmentsOptions& options,
                      int max_frames, const std::function<void(const CameraFrame&)>& visit)
{
  const BagSegmentsOptions filled = withDefaults(options);
  kp::PipelineParams params;
  params.load(filled.perception_params);
  ros::init(argc, argv, "capture_object", ros::init_options::AnonymousName);
  ros::NodeHandle nh;
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer);
  const std::string topic = "/" + camera + "/sd/points";
  std::unique_ptr<kp::Pipeline> pipeline;
  int frames = 0;
  ros::WallTime last_cloud = ros::WallTime::now();
  ros::Time first;
  auto on_cloud = [&](const sensor_msgs::PointCloud2ConstPtr& msg) {
    last_cloud = ros::WallTime::now();
    if (!pipeline)
    {
      // The camera's mounting is static: the latest transform, once it has come.
      tf_buffer.canTransform(filled.world_frame, msg->header.frame_id, ros::Time(0), ros::Duration(2.0));
      pipeline = cameraPipeline(params, filled, tf_buffer, camera, msg->header.frame_id);
      first = msg->header.stamp;
    }
    auto cloud = std::make_shared<kp::Cloud>();
    pcl::fromROSMsg(*msg, *cloud);
    CameraFrame frame;
    frame.bag = topic;
    frame.camera = camera;
    frame.time = (msg->header.stamp - first).toSec();
    frame.frame = frames++;
    frame.icp_frame = pipeline->registrar().refining();
    kp::PipelineResult result;
    try
    {
      result = pipeline->run(cloud);
    }
    catch (const kp::InputError& e)
    {
      ROS_ERROR_THROTTLE(5, "%s: frame dropped: %s", topic.c_str(), e.what());
      return;
    }
    frame.cloud = result.clouds.cut;
    frame.world_from_camera = result.world_from_camera;
    frame.viewpoint = result.world_from_camera.translation();
    for (auto& object : result.objects)
      frame.segments.push_back({ std::move(object.indices), {} });
    visit(frame);
  };
  std::string failure;
  const ros::Subscriber sub = nh.subscribe<sensor_msgs::PointCloud2>(
      topic, 2, [&](const sensor_msgs::PointCloud2ConstPtr& msg) {
        try
        {
          on_cloud(msg);
        }
        catch (const std::exception& e)  // no transform, a reference cloud that does not load
        {
          failure = topic + ": " + e.what();
        }
        last_cloud = ros::WallTime::now();  // silence counts from the end of the work (ICP takes seconds)
      });
  ros::WallRate rate(100);
  while (ros::ok() && frames < max_frames && failure.empty())
  {
    ros::spinOnce();
    if ((ros::WallTime::now() - last_cloud).toSec() > kSilenceS)
      failure = "no cloud on " + topic + " for " + std::to_string(int(kSilenceS)) + " s";
    rate.sleep();
  }
  if (!failure.empty())
    throw std::runtime_error(failure);
}

}  // namespace tools
}  // namespace kitchen_recognition
