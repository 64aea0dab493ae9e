#include "live_camera.h"

#include <kitchen_perception/pcd_file.h>
#include <pcl_conversions/pcl_conversions.h>
#include <ros/package.h>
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

Eigen::Isometry3f toEigen(const geometry_msgs::Transform& t)
{
  Eigen::Isometry3f e = Eigen::Isometry3f::Identity();
  e.translation() = Eigen::Vector3f(float(t.translation.x), float(t.translation.y), float(t.translation.z));
  e.linear() = Eigen::Quaternionf(float(t.rotation.w), float(t.rotation.x), float(t.rotation.y), float(t.rotation.z))
                   .normalized()
                   .toRotationMatrix();
  return e;
}

std::unique_ptr<kp::Pipeline> cameraPipeline(const BagSegmentsOptions& options, const std::string& camera,
                                             const Eigen::Isometry3f& world_from_optical)
{
  kp::PipelineParams params;
  params.load(options.perception_params.empty() ?
                  ros::package::getPath("kitchen_perception") + "/config/default.yaml" :
                  options.perception_params);
  auto pipeline = std::make_unique<kp::Pipeline>(params);
  pipeline->registrar().setInitialTransform(world_from_optical);
  if (options.reference_dir != "none")
  {
    const std::string dir = options.reference_dir.empty() ?
                                ros::package::getPath("kitchen_bringup") + "/config/ground_truth" :
                                options.reference_dir;
    pipeline->registrar().setGroundTruth(*kp::loadPcd(dir + "/" + camera + ".pcd"));
  }
  return pipeline;
}
}  // namespace

void forEachLiveFrame(int argc, char** argv, const std::string& camera, const BagSegmentsOptions& options,
                      int max_frames, const std::function<void(const CameraFrame&)>& visit)
{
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
      const auto t = tf_buffer.lookupTransform(options.world_frame, msg->header.frame_id, msg->header.stamp,
                                               ros::Duration(2.0));
      pipeline = cameraPipeline(options, camera, toEigen(t.transform));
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
        catch (const tf2::TransformException& e)
        {
          failure = topic + ": no transform " + options.world_frame + " -> " + msg->header.frame_id + ": " + e.what();
        }
        catch (const std::exception& e)  // a reference cloud or parameter file that does not load
        {
          failure = e.what();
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
