// capture_ground_truth: averages a few frames of a running camera looking at
// the empty scene and saves them, in the world frame, as the Calibration
// nodelet's ground-truth cloud. See kUsage.
#include "kitchen_perception/types.h"
#include "kitchen_perception/tool_util.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl_ros/point_cloud.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>

#include <deque>
#include <iostream>

namespace kp = kitchen_perception;

namespace
{
const char* kUsage =
    "usage: capture_ground_truth --input TOPIC --out FILE.pcd [--frames 10] [--world-frame world]\n"
    "                            [--camera-frame FRAME] [--voxel METRES]\n"
    "  Averages FRAMES organized clouds of TOPIC per pixel (pixels valid in at least half of\n"
    "  them), moves them into the world frame with the current tf (of FRAME instead of the\n"
    "  clouds' frame if given, e.g. a surveyed pose), optionally subsamples them to VOXEL and\n"
    "  writes a compressed binary PCD. Capture with the table empty and the camera's pose\n"
    "  known as well as you can.";

/// The clouds of one topic, one at a time.
class CloudQueue
{
public:
  CloudQueue(ros::NodeHandle& nh, const std::string& topic) : topic_(topic)
  {
    sub_ = nh.subscribe<kp::Cloud>(topic, 2,
                                   [this](const boost::shared_ptr<const kp::Cloud>& msg) { received_.push_back(msg); });
  }
  /// The next cloud; throws if none comes within 10 s of wall-clock time
  /// (simulated time may jump when a bag loops).
  boost::shared_ptr<const kp::Cloud> next()
  {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    while (received_.empty() && ros::ok() && ros::WallTime::now() < deadline)
    {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
    if (received_.empty())
      throw std::runtime_error("no cloud on " + topic_ + " within 10 s");
    const auto msg = received_.front();
    received_.pop_front();
    return msg;
  }

private:
  std::string topic_;
  ros::Subscriber sub_;
  std::deque<boost::shared_ptr<const kp::Cloud>> received_;
};

/// Per pixel, the sum of the finite points of several frames and their count.
struct FrameSum
{
  kp::Cloud sum;
  std::vector<int> count;
  std::string frame_id;
};

FrameSum sumFrames(CloudQueue& clouds, int frames)
{
  FrameSum total;
  for (int k = 0; k < frames; ++k)
  {
    const auto msg = clouds.next();
    if (k == 0)
    {
      total.sum = *msg;
      total.count.assign(total.sum.size(), 0);
      for (std::size_t i = 0; i < total.sum.size(); ++i)
      {
        total.count[i] = kp::isFinite(total.sum[i]);
        if (!total.count[i])
          total.sum[i].getVector3fMap().setZero();
      }
      total.frame_id = msg->header.frame_id;
      continue;
    }
    if (msg->size() != total.sum.size())
      throw std::runtime_error("the cloud size changed while capturing");
    for (std::size_t i = 0; i < total.sum.size(); ++i)
      if (kp::isFinite((*msg)[i]))
      {
        total.sum[i].getVector3fMap() += (*msg)[i].getVector3fMap();
        ++total.count[i];
      }
    std::cerr << "\rcapture_ground_truth: " << k + 1 << "/" << frames << " frames" << std::flush;
  }
  std::cerr << "\n";
  return total;
}

/// The mean of each pixel valid in at least half of the frames, moved into the
/// world frame; NaN elsewhere.
kp::Cloud::Ptr averageInWorld(FrameSum total, int frames, const Eigen::Isometry3f& world_from_camera,
                              const std::string& world_frame)
{
  for (std::size_t i = 0; i < total.sum.size(); ++i)
  {
    kp::PointT& p = total.sum[i];
    if (2 * total.count[i] >= frames)
      p.getVector3fMap() = world_from_camera * (p.getVector3fMap() / static_cast<float>(total.count[i]));
    else
      p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  }
  total.sum.is_dense = false;
  total.sum.header.frame_id = world_frame;
  return kp::Cloud::Ptr(new kp::Cloud(total.sum));
}

kp::Cloud::Ptr voxelized(const kp::Cloud::Ptr& cloud, float leaf)
{
  pcl::VoxelGrid<kp::PointT> grid;
  grid.setInputCloud(cloud);
  grid.setLeafSize(leaf, leaf, leaf);
  kp::Cloud::Ptr out(new kp::Cloud);
  grid.filter(*out);
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "capture_ground_truth", ros::init_options::AnonymousName);
  std::vector<std::string> plain;
  ros::removeROSArgs(argc, argv, plain);
  std::vector<char*> args_v;
  for (std::string& a : plain)
    args_v.push_back(a.data());
  try
  {
    const kp::tools::Args args(static_cast<int>(args_v.size()), args_v.data());
    if (!args.has("input") || !args.has("out"))
    {
      std::cerr << kUsage << "\n";
      return 2;
    }
    const int frames = std::stoi(args.get("frames", "10"));
    const std::string world_frame = args.get("world-frame", "world");
    ros::NodeHandle nh;
    tf2_ros::Buffer buffer;
    tf2_ros::TransformListener listener(buffer);
    CloudQueue clouds(nh, args.get("input"));
    FrameSum total = sumFrames(clouds, frames);
    const std::string camera_frame = args.get("camera-frame", total.frame_id);
    const Eigen::Isometry3f world_from_camera =
        tf2::transformToEigen(buffer.lookupTransform(world_frame, camera_frame, ros::Time(0), ros::Duration(5.0)))
            .cast<float>();
    kp::Cloud::Ptr out = averageInWorld(std::move(total), frames, world_from_camera, world_frame);
    if (args.has("voxel"))
      out = voxelized(out, std::stof(args.get("voxel")));
    if (pcl::io::savePCDFileBinaryCompressed(args.get("out"), *out) < 0)
      throw std::runtime_error(args.get("out") + ": cannot write");
    std::cerr << "capture_ground_truth: wrote " << kp::countFinite(*out) << " points to " << args.get("out") << "\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "capture_ground_truth: " << e.what() << "\n";
    return 1;
  }
}
