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

    std::deque<boost::shared_ptr<const kp::Cloud>> received;
    const ros::Subscriber sub = nh.subscribe<kp::Cloud>(
        args.get("input"), 2, [&](const boost::shared_ptr<const kp::Cloud>& msg) { received.push_back(msg); });
    // Wall-clock deadline: simulated time may jump when a bag loops.
    const auto next_cloud = [&] {
      const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
      while (received.empty() && ros::ok() && ros::WallTime::now() < deadline)
      {
        ros::spinOnce();
        ros::WallDuration(0.01).sleep();
      }
      if (received.empty())
        throw std::runtime_error("no cloud on " + args.get("input") + " within 10 s");
      const auto msg = received.front();
      received.pop_front();
      return msg;
    };

    kp::Cloud sum;
    std::vector<int> count;
    std::string frame_id;
    for (int k = 0; k < frames; ++k)
    {
      const auto msg = next_cloud();
      if (k == 0)
      {
        sum = *msg;
        count.assign(sum.size(), 0);
        for (std::size_t i = 0; i < sum.size(); ++i)
        {
          count[i] = kp::isFinite(sum[i]);
          if (!count[i])
            sum[i].getVector3fMap().setZero();
        }
        frame_id = msg->header.frame_id;
        continue;
      }
      if (msg->size() != sum.size())
        throw std::runtime_error("the cloud size changed while capturing");
      for (std::size_t i = 0; i < sum.size(); ++i)
        if (kp::isFinite((*msg)[i]))
        {
          sum[i].getVector3fMap() += (*msg)[i].getVector3fMap();
          ++count[i];
        }
      std::cerr << "\rcapture_ground_truth: " << k + 1 << "/" << frames << " frames" << std::flush;
    }
    std::cerr << "\n";
    const std::string camera_frame = args.get("camera-frame", frame_id);
    const Eigen::Isometry3f world_from_camera =
        tf2::transformToEigen(buffer.lookupTransform(world_frame, camera_frame, ros::Time(0), ros::Duration(5.0)))
            .cast<float>();
    for (std::size_t i = 0; i < sum.size(); ++i)
    {
      kp::PointT& p = sum[i];
      if (2 * count[i] >= frames)
        p.getVector3fMap() = world_from_camera * (p.getVector3fMap() / static_cast<float>(count[i]));
      else
        p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    }
    sum.is_dense = false;
    sum.header.frame_id = world_frame;
    kp::Cloud::Ptr out(new kp::Cloud(sum));
    if (args.has("voxel"))
    {
      const float leaf = std::stof(args.get("voxel"));
      pcl::VoxelGrid<kp::PointT> grid;
      grid.setInputCloud(out);
      grid.setLeafSize(leaf, leaf, leaf);
      out.reset(new kp::Cloud);
      grid.filter(*out);
    }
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
