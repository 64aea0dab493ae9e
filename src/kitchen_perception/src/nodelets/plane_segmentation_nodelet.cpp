// PlaneSegmentation nodelet (thesis §10.3, Table 10.3).
#include "kitchen_perception/ros/camera_position.h"
#include "kitchen_perception/ros/config_mapping.h"
#include "kitchen_perception/ros/conversions.h"

#include <kitchen_diagnostics/stage_nodelet.h>
#include <kitchen_msgs/PlaneArray.h>
#include <kitchen_perception/PlaneSegmentationConfig.h>

#include <pluginlib/class_list_macros.hpp>
#include <tf2_ros/transform_listener.h>

namespace kitchen_perception
{
/// In: ~input (subsampled cloud). Out: ~planes (PlaneArray), ~cloud (the
/// inliers, one colour per plane, for rviz; computed only when subscribed). The camera
/// position (~camera_frame in tf) orients a plane found without an up axis, as in Pipeline.
class PlaneSegmentationNodelet : public kitchen_diagnostics::StageNodelet<PlaneSegmentationConfig>
{
  void setup() override
  {
    pnh_.param<std::string>("camera_frame", camera_frame_, "");
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
    planes_pub_ = advertise<kitchen_msgs::PlaneArray>("planes");
    cloud_pub_ = advertise<CloudMsg>("cloud");
    input(std::string("input"), &PlaneSegmentationNodelet::callback);
  }

  std::vector<std::string> ownParameters() const override { return { "camera_frame" }; }

  void configure(const PlaneSegmentationConfig& config) override
  {
    segmentation_.setParams(paramsFrom<PlaneSegmentationParams>(config));
  }

  void callback(const boost::shared_ptr<const CloudMsg>& msg)
  {
    frame([&] {
      kitchen_msgs::PlaneArray::Ptr out(new kitchen_msgs::PlaneArray);
      out->header = pcl_conversions::fromPCL(msg->header);
      const Eigen::Vector3f viewpoint = cameraPosition(tf_buffer_, out->header, camera_frame_);
      const std::vector<Plane> planes = segmentation_.segment(pcl::pcl_ptr(msg), viewpoint);
      for (const Plane& p : planes)
        out->planes.push_back(toMsg(p));
      planes_pub_.publish(out);
      if (cloud_pub_.getNumSubscribers() > 0)
      {
        std::vector<const std::vector<int>*> sets;
        for (const Plane& p : planes)
          sets.push_back(&p.indices);
        cloud_pub_.publish(pcl::ros_ptr(colouredPoints(*msg, sets)));
      }
    });
  }

  std::string camera_frame_;
  PlaneSegmentation segmentation_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher planes_pub_, cloud_pub_;
};

}  // namespace kitchen_perception

PLUGINLIB_EXPORT_CLASS(kitchen_perception::PlaneSegmentationNodelet, nodelet::Nodelet)
