// Calibration nodelet (thesis §10.2, Table 10.1): registers the camera in the
// world (Registrar: ICP against a ground-truth cloud for the first frames),
// cuts the cloud to the volume of interest and subsamples it (Preprocessor).
#include "kitchen_perception/pcd_file.h"
#include "kitchen_perception/preprocessor.h"
#include "kitchen_perception/registrar.h"
#include "kitchen_perception/ros/config_mapping.h"
#include "kitchen_perception/ros/conversions.h"

#include <kitchen_diagnostics/stage_nodelet.h>
#include <kitchen_perception/CalibrationConfig.h>

#include <pluginlib/class_list_macros.hpp>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <optional>

namespace kitchen_perception
{
/// In: ~input (camera cloud, organized or not, checked before conversion: a corrupt or
/// incomplete message is dropped with the reason). Out: ~cut (world frame, NaN outside the
/// volume of interest, the input's points in the input's order and layout), ~subsampled
/// (VoxelGrid of ~cut), and the static tf world -> ~registered_frame (the refined
/// camera pose, sent when it changes; the nominal pose comes from tf or ~initial_pose).
class CalibrationNodelet : public kitchen_diagnostics::StageNodelet<CalibrationConfig>
{
  void setup() override
  {
    pnh_.param<std::string>("world_frame", world_frame_, "world");
    pnh_.param<std::string>("registered_frame", registered_frame_, "");
    pnh_.param("publish_tf", publish_tf_, true);
    pnh_.getParam("initial_pose", initial_pose_);
    std::string ground_truth;
    if (pnh_.getParam("ground_truth", ground_truth) && !ground_truth.empty())
    {
      const Cloud::Ptr cloud = loadPcd(ground_truth);  // a bad file stops the stage
      try
      {
        registrar_.setGroundTruth(*cloud);
      }
      catch (const InputError& e)
      {
        throw InputError(ground_truth + ": " + e.what());
      }
    }
    else
    {
      NODELET_WARN("no ~ground_truth cloud: the nominal camera pose is kept");
    }
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
    // Subscribed lazily like every stage: the refined pose on tf serves the consumers of these
    // clouds (segmentation, recognition), so it is not needed while nobody takes them.
    cut_pub_ = advertise<CloudMsg>("cut");
    subsampled_pub_ = advertise<CloudMsg>("subsampled");
    input(std::string("input"), &CalibrationNodelet::callback);
  }

  std::vector<std::string> ownParameters() const override
  {
    return { "world_frame", "registered_frame", "publish_tf", "initial_pose", "ground_truth" };
  }

  void configure(const CalibrationConfig& config) override
  {
    registrar_.setParams(paramsFrom<RegistrarParams>(config));
    preprocessor_.setParams(paramsFrom<PreprocessorParams>(config));
    initialised_ = false;  // any change restarts the refinement, so new ICP settings take effect
  }

  void callback(const sensor_msgs::PointCloud2::ConstPtr& msg)
  {
    frame([&] {
      const Cloud::Ptr cloud = std::make_shared<Cloud>(cloudFromMsg(*msg));
      if (!initialised_ || msg->header.frame_id != camera_frame_)
      {
        // A cloud in another frame is never registered with this camera's pose.
        registrar_.setInitialTransform(nominalPose(msg->header.frame_id));
        camera_frame_ = msg->header.frame_id;
        initialised_ = true;
        sent_pose_.reset();
      }
      const Eigen::Isometry3f world_from_camera = registrar_.registerCloud(*cloud);
      const PreprocessedClouds clouds = preprocessor_.process(cloud, world_from_camera, world_frame_);

      if (publish_tf_ && !(sent_pose_ && sent_pose_->matrix() == world_from_camera.matrix()))
      {
        sendTransform(msg->header, world_from_camera);
        sent_pose_ = world_from_camera;
      }
      cut_pub_.publish(pcl::ros_ptr(clouds.cut));
      subsampled_pub_.publish(pcl::ros_ptr(clouds.subsampled));
    });
  }

  /// world <- camera from ~initial_pose [x, y, z, roll, pitch, yaw], else from tf.
  Eigen::Isometry3f nominalPose(const std::string& camera_frame) const
  {
    if (initial_pose_.size() == 6)
    {
      Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
      pose.translation() = Eigen::Vector3f(initial_pose_[0], initial_pose_[1], initial_pose_[2]);
      pose.linear() = (Eigen::AngleAxisf(initial_pose_[5], Eigen::Vector3f::UnitZ()) *
                       Eigen::AngleAxisf(initial_pose_[4], Eigen::Vector3f::UnitY()) *
                       Eigen::AngleAxisf(initial_pose_[3], Eigen::Vector3f::UnitX()))
                          .toRotationMatrix();
      return pose;
    }
    if (!initial_pose_.empty())
      throw std::runtime_error("~initial_pose needs 6 numbers: x y z roll pitch yaw");
    // Throws tf2::TransformException until the camera's tf is there.
    return tf2::transformToEigen(
               tf_buffer_.lookupTransform(world_frame_, camera_frame, ros::Time(0), ros::Duration(0.5)))
        .cast<float>();
  }

  void sendTransform(const std_msgs::Header& header, const Eigen::Isometry3f& world_from_camera)
  {
    geometry_msgs::TransformStamped t = tf2::eigenToTransform(world_from_camera.cast<double>());
    t.header.stamp = header.stamp;
    t.header.frame_id = world_frame_;
    t.child_frame_id = registered_frame_.empty() ? header.frame_id + "_registered" : registered_frame_;
    broadcaster_.sendTransform(t);
  }

  std::string world_frame_, registered_frame_, camera_frame_;
  bool publish_tf_ = true;
  std::vector<double> initial_pose_;
  Registrar registrar_;
  Preprocessor preprocessor_;
  std::optional<Eigen::Isometry3f> sent_pose_;  ///< last pose on tf
  bool initialised_ = false;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  // Static: the camera does not move (ICP refines its pose on the first frames only). Sent
  // with each frame's stamp, the last frame's pose of a looping bag reached listeners after
  // tf2_ros had cleared them for the clock going back, and they refused the new run's as old
  // (TF_OLD_DATA) for the length of the bag. A static pose holds at any stamp and survives clears.
  tf2_ros::StaticTransformBroadcaster broadcaster_;
  ros::Publisher cut_pub_, subsampled_pub_;
};

}  // namespace kitchen_perception

PLUGINLIB_EXPORT_CLASS(kitchen_perception::CalibrationNodelet, nodelet::Nodelet)
