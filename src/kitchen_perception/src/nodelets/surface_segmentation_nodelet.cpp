// SurfaceSegmentation nodelet (thesis §10.4, Table 10.5).
#include "kitchen_perception/ros/config_mapping.h"
#include "kitchen_perception/ros/conversions.h"

#include <kitchen_diagnostics/stage_nodelet.h>
#include <kitchen_msgs/PlaneArray.h>
#include <kitchen_msgs/SurfaceArray.h>
#include <kitchen_perception/SurfaceSegmentationConfig.h>

#include <pluginlib/class_list_macros.hpp>

namespace kitchen_perception
{
/// In: ~input (subsampled cloud) and ~planes (PlaneArray of the same frame).
/// Out: ~surfaces (SurfaceArray), ~markers (one box per surface).
class SurfaceSegmentationNodelet : public kitchen_diagnostics::StageNodelet<SurfaceSegmentationConfig>
{
  void setup() override
  {
    surfaces_pub_ = advertise<kitchen_msgs::SurfaceArray>("surfaces");
    markers_pub_ = advertise<visualization_msgs::MarkerArray>("markers");
    pairedInputs(std::string("input"), std::string("planes"), &SurfaceSegmentationNodelet::callback);
  }

  void configure(const SurfaceSegmentationConfig& config) override
  {
    segmentation_.setParams(paramsFrom<SurfaceSegmentationParams>(config));
  }

  void callback(const boost::shared_ptr<const CloudMsg>& cloud, const kitchen_msgs::PlaneArray::ConstPtr& planes)
  {
    frame([&] {
      std::vector<PlaneCoefficients> coefficients;
      for (const kitchen_msgs::Plane& p : planes->planes)
        coefficients.emplace_back(p.coefficients[0], p.coefficients[1], p.coefficients[2], p.coefficients[3]);
      const std::vector<Surface> surfaces = segmentation_.segment(pcl::pcl_ptr(cloud), coefficients);

      kitchen_msgs::SurfaceArray::Ptr out(new kitchen_msgs::SurfaceArray);
      out->header = planes->header;
      std::vector<OrientedBox> boxes;
      for (const Surface& s : surfaces)
      {
        out->surfaces.push_back(toMsg(s));
        boxes.push_back(s.box);
      }
      surfaces_pub_.publish(out);
      if (markers_pub_.getNumSubscribers() > 0)
        markers_pub_.publish(boxMarkers(out->header, boxes, "surfaces", 0.2f, 0.4f, 1.f));
    });
  }

  SurfaceSegmentation segmentation_;
  ros::Publisher surfaces_pub_, markers_pub_;
};

}  // namespace kitchen_perception

PLUGINLIB_EXPORT_CLASS(kitchen_perception::SurfaceSegmentationNodelet, nodelet::Nodelet)
