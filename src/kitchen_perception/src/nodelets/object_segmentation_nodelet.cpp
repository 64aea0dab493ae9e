// ObjectSegmentation nodelet (thesis §10.5, Table 10.7).
#include "kitchen_perception/ros/conversions.h"
#include "kitchen_perception/ros/stage_nodelet.h"

#include <kitchen_msgs/ObjectArray.h>
#include <kitchen_msgs/SurfaceArray.h>
#include <kitchen_perception/ObjectSegmentationConfig.h>

#include <pluginlib/class_list_macros.hpp>
#include <tf2_ros/transform_listener.h>

namespace kitchen_perception
{
/// In: ~input (the organized cut cloud) and ~surfaces (SurfaceArray of the
/// same frame). Out: ~objects (ObjectArray: boxes, point counts and indices
/// into the organized cloud), ~markers (one box per object), ~cloud (object
/// points, one colour per object; computed only when subscribed). The camera
/// position (~camera_frame in tf) orients the concavity tests.
class ObjectSegmentationNodelet : public StageNodelet<ObjectSegmentationConfig>
{
  void setup() override
  {
    pnh_.param<std::string>("camera", camera_, "");
    if (!pnh_.getParam("camera_frame", camera_frame_))
      NODELET_ERROR("~camera_frame (the camera's frame in tf, e.g. cam1_rgb_optical_frame_registered) is not set");
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
    objects_pub_ = pnh_.advertise<kitchen_msgs::ObjectArray>("objects", 1);
    markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1);
    cloud_pub_ = pnh_.advertise<CloudMsg>("cloud", 1);
    subscribeExact(std::string("input"), std::string("surfaces"), &ObjectSegmentationNodelet::callback);
  }

  std::vector<std::string> ownParameters() const override { return { "camera", "camera_frame" }; }

  void callback(const boost::shared_ptr<const CloudMsg>& cloud, const kitchen_msgs::SurfaceArray::ConstPtr& surfaces)
  {
    frame([&] {
      ObjectSegmentationParams params;
      fromConfig(config(), params);
      std::vector<Surface> supports;
      for (const kitchen_msgs::Surface& s : surfaces->surfaces)
        supports.push_back(fromMsg(s));
      const geometry_msgs::Vector3 camera =
          tf_buffer_.lookupTransform(surfaces->header.frame_id, camera_frame_, ros::Time(0), ros::Duration(0.1))
              .transform.translation;
      const std::vector<Object> objects = ObjectSegmentation(params).segment(
          *cloud, supports, Eigen::Vector3f(camera.x, camera.y, camera.z));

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
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher objects_pub_, markers_pub_, cloud_pub_;
};

}  // namespace kitchen_perception

PLUGINLIB_EXPORT_CLASS(kitchen_perception::ObjectSegmentationNodelet, nodelet::Nodelet)
