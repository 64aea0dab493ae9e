// ObjectSegmentation nodelet (thesis §10.5, Table 10.7).
#include "kitchen_perception/ros/camera_model.h"
#include "kitchen_perception/ros/camera_position.h"
#include "kitchen_perception/ros/config_mapping.h"
#include "kitchen_perception/ros/conversions.h"

#include <kitchen_diagnostics/stage_nodelet.h>
#include <kitchen_msgs/ObjectArray.h>
#include <kitchen_msgs/SurfaceArray.h>
#include <kitchen_perception/ObjectSegmentationConfig.h>

#include <pluginlib/class_list_macros.hpp>
#include <tf2_ros/transform_listener.h>

namespace kitchen_perception
{
/// In: ~input (the cut cloud, organized or not) and ~surfaces (SurfaceArray of
/// the same frame); ~camera_info (optional, the camera's intrinsics). Out:
/// ~objects (ObjectArray: boxes, point counts and indices into ~input), ~markers
/// (one box per object), ~cloud (object points, one colour per object; computed
/// only when subscribed). The camera pose (~camera_frame in tf) orients the
/// concavity tests, and an unorganized cloud is laid out on its pixel grid
/// (CameraModel) first.
class ObjectSegmentationNodelet : public kitchen_diagnostics::StageNodelet<ObjectSegmentationConfig>
{
  void setup() override
  {
    pnh_.param<std::string>("camera", camera_, "");
    if (!pnh_.getParam("camera_frame", camera_frame_))
      NODELET_WARN("~camera_frame (the camera's frame in tf, e.g. cam1_rgb_optical_frame_registered) is not set: "
                   "the clouds are taken to be in the camera's frame");
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
    camera_model_.subscribe(pnh_, "camera_info");
    objects_pub_ = advertise<kitchen_msgs::ObjectArray>("objects");
    markers_pub_ = advertise<visualization_msgs::MarkerArray>("markers");
    cloud_pub_ = advertise<CloudMsg>("cloud");
    pairedInputs(std::string("input"), std::string("surfaces"), &ObjectSegmentationNodelet::callback);
  }

  std::vector<std::string> ownParameters() const override { return { "camera", "camera_frame" }; }

  void configure(const ObjectSegmentationConfig& config) override
  {
    segmentation_.setParams(paramsFrom<ObjectSegmentationParams>(config));
  }

  void callback(const boost::shared_ptr<const CloudMsg>& cloud, const kitchen_msgs::SurfaceArray::ConstPtr& surfaces)
  {
    frame([&] {
      const Eigen::Isometry3f camera_pose = cameraPose(tf_buffer_, surfaces->header, camera_frame_);
      const std::vector<Surface> on = fromMsg(*surfaces);
      const Eigen::Vector3f up = on.empty() ? Eigen::Vector3f::UnitZ() : on.front().normal();
      const std::vector<Object> objects =
          cloud->height > 1 ? segmentation_.segment(*cloud, on, camera_pose.translation()) :
                              segmentation_.segment(*cloud, on, camera_model_.camera(*cloud, camera_pose, up));

      kitchen_msgs::ObjectArray::Ptr out(new kitchen_msgs::ObjectArray);
      out->header = surfaces->header;
      std::vector<OrientedBox> boxes;
      std::vector<const std::vector<int>*> sets;
      for (const Object& o : objects)
      {
        out->objects.push_back(toMsg(o, camera_));
        boxes.push_back(o.box);
        sets.push_back(&o.indices);
      }
      objects_pub_.publish(out);
      if (markers_pub_.getNumSubscribers() > 0)
        markers_pub_.publish(boxMarkers(out->header, boxes, "objects", 1.f, 0.5f, 0.1f));
      if (cloud_pub_.getNumSubscribers() > 0)
        cloud_pub_.publish(pcl::ros_ptr(colouredPoints(*cloud, sets)));
    });
  }

  std::string camera_, camera_frame_;
  ObjectSegmentation segmentation_;
  CameraModel camera_model_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher objects_pub_, markers_pub_, cloud_pub_;
};

}  // namespace kitchen_perception

PLUGINLIB_EXPORT_CLASS(kitchen_perception::ObjectSegmentationNodelet, nodelet::Nodelet)
