// ObjectRecognition nodelet: the thin ROS wrapper around Recogniser (thesis
// §10.6, Table 10.9). ~cloud (PointCloud2) and ~objects (ObjectArray with
// indices into it) are paired by exact stamp; ~output is the same ObjectArray
// with label, label_confidence, shape and shape_confidence filled. An
// unorganized cloud is recognised on the pixel grid the segmentation laid it
// out on (kitchen_perception's CameraModel, ~camera_info). Frames that cannot
// be recognised (an empty cloud, no transform, a repeated stamp) are dropped,
// objects that cannot (indices outside the cloud, too few finite points) are marked unknown;
// both are reported in /diagnostics ("<nodelet>: input").
#include "kitchen_recognition/recogniser.h"
#include "kitchen_recognition/temporal_smoothing.h"

#include <kitchen_diagnostics/stage_nodelet.h>
#include <kitchen_msgs/ObjectArray.h>
#include <kitchen_perception/ros/camera_model.h>
#include <kitchen_perception/ros/camera_position.h>
#include <kitchen_recognition/ObjectRecognitionConfig.h>

#include <pcl_conversions/pcl_conversions.h>
#include <pcl_ros/point_cloud.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/package.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>

#include <memory>

namespace kitchen_recognition
{
class ObjectRecognitionNodelet : public kitchen_diagnostics::StageNodelet<ObjectRecognitionConfig>
{
  void setup() override
  {
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
    camera_model_.subscribe(pnh_, "camera_info");
    publisher_ = advertise<kitchen_msgs::ObjectArray>("output");
    // The cloud arrives as PCL's type: inside the camera's manager the calibration's cloud is
    // then passed by pointer, not serialized and converted again (7 MB a frame).
    pairedInputs(std::string("cloud"), std::string("objects"), &ObjectRecognitionNodelet::onFrame);
  }

  /// Loads the model when its directory changed: a ModelError stops the stage at start and
  /// keeps the previous model (and parameters) later.
  void configure(const ObjectRecognitionConfig& config) override
  {
    const std::string dir =
        (config.model_dir.empty() ? ros::package::getPath("kitchen_recognition") + "/models" : config.model_dir) +
        "/" + config.method;
    if (dir != model_path_)
    {
      auto recogniser = std::make_unique<Recogniser>(Recogniser::load(dir));
      NODELET_INFO("loaded the %s recogniser from %s (%zu classes)", recogniser->method().c_str(), dir.c_str(),
                   recogniser->labels().size());
      recogniser_ = std::move(recogniser);
      model_path_ = dir;
      smoother_.reset();
    }
    recogniser_->setUnknownThreshold(float(config.unknown_threshold));
    TemporalSmoothingParams smoothing;
    smoothing.weight = float(config.smoothing_weight);
    smoothing.max_distance = float(config.track_distance);
    smoother_.setParams(smoothing);
    config_ = config;
  }

  void onFrame(const boost::shared_ptr<const Cloud>& cloud, const kitchen_msgs::ObjectArrayConstPtr& objects)
  {
    frame([&] { return recognise(*cloud, *objects); });
  }

  /// Publishes `objects` named; returns why some were not recognised ("" when all were).
  /// Throws InputError for a frame that cannot be recognised.
  std::string recognise(const Cloud& cloud, const kitchen_msgs::ObjectArray& objects)
  {
    const std_msgs::Header header = pcl_conversions::fromPCL(cloud.header);
    checkFrame(cloud, header.stamp);
    Eigen::Vector3f up;
    Eigen::Isometry3f camera_pose;
    geometry(header, up, camera_pose);
    // ObjectView works on the pixel grid: an unorganized cloud on the segmentation's.
    using kitchen_perception::PixelGrid;
    const PixelGrid grid =
        cloud.height > 1 ? PixelGrid(cloud) : PixelGrid(cloud, camera_model_.camera(cloud, camera_pose, up));
    kitchen_msgs::ObjectArray::Ptr output(new kitchen_msgs::ObjectArray(objects));
    const std::string problems = label(grid, up, camera_pose.translation(), output->objects);
    publisher_.publish(output);
    return problems;
  }

  /// Throws InputError for a cloud that is empty and for a repeated stamp;
  /// clears the object tracks when the stamps went back.
  void checkFrame(const Cloud& cloud, const ros::Time& stamp)
  {
    if (cloud.empty())
      throw InputError("the cloud is empty, frame dropped");
    // A repeated frame would count twice in the smoother's tracks.
    if (stamp == last_stamp_)
      throw InputError("stamp " + std::to_string(stamp.toSec()) + " repeats the last frame's, frame dropped");
    if (stamp + ros::Duration(1.0) < last_stamp_)
    {
      // A looping bag or a restarted simulation: the tracks kept are of the future. tf2_ros
      // clears the transforms itself when the clock goes back.
      NODELET_WARN("frame stamps went back %.1f s (input restarted?): object tracks cleared",
                   (last_stamp_ - stamp).toSec());
      smoother_.reset();
    }
    last_stamp_ = stamp;
  }

  /// Up vector and camera pose in the cloud's frame. Throws InputError when tf has none.
  void geometry(const std_msgs::Header& header, Eigen::Vector3f& up, Eigen::Isometry3f& camera_pose) const
  {
    try
    {
      up = Eigen::Vector3f(float(config_.up_x), float(config_.up_y), float(config_.up_z));
      if (!config_.world_frame.empty())
      {
        const auto q =
            tf_buffer_.lookupTransform(header.frame_id, config_.world_frame, header.stamp, ros::Duration(0.1))
                .transform.rotation;
        up = (Eigen::Quaterniond(q.w, q.x, q.y, q.z) * Eigen::Vector3d::UnitZ()).cast<float>();
      }
      camera_pose = kitchen_perception::cameraPose(tf_buffer_, header, config_.camera_frame);
    }
    catch (const tf2::TransformException& e)
    {
      throw InputError("no transform for the cloud frame '" + header.frame_id + "', frame dropped: " + e.what());
    }
  }

  /// Fills label, shape and their confidences of each object (unknown for one that cannot be
  /// recognised), smoothed over the frames; returns why objects were not recognised.
  std::string label(const kitchen_perception::PixelGrid& grid, const Eigen::Vector3f& up,
                    const Eigen::Vector3f& viewpoint, std::vector<kitchen_msgs::Object>& objects)
  {
    std::string problems;
    std::vector<std::size_t> recognised;
    std::vector<Eigen::Vector3f> centroids;
    std::vector<Recognition> results;
    for (std::size_t i = 0; i < objects.size(); ++i)
    {
      try
      {
        const std::vector<int> indices(objects[i].indices.begin(), objects[i].indices.end());
        const ObjectView view(grid.grid(), grid.pixelsOf(indices), up, viewpoint, recogniser_->viewParams());
        results.push_back(recogniser_->recognise(view));
        centroids.push_back(view.centroid());
        recognised.push_back(i);
      }
      catch (const InputError& e)
      {
        problems += (problems.empty() ? "object " : "; object ") + std::to_string(i) + " not recognised: " + e.what();
        setResult(objects[i], Recognition{ kUnknownLabel });
      }
    }
    if (config_.smoothing_weight < 1.0)
      results = smoother_.update(centroids, results, *recogniser_);
    for (std::size_t k = 0; k < recognised.size(); ++k)
      setResult(objects[recognised[k]], results[k]);
    return problems;
  }

  static void setResult(kitchen_msgs::Object& object, const Recognition& result)
  {
    object.label = result.label;
    object.label_confidence = result.label_confidence;
    object.shape = static_cast<uint8_t>(result.shape);
    object.shape_confidence = result.shape_confidence;
  }

  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher publisher_;
  ObjectRecognitionConfig config_;
  std::string model_path_;
  std::unique_ptr<Recogniser> recogniser_;
  TemporalSmoother smoother_;
  kitchen_perception::CameraModel camera_model_;
  ros::Time last_stamp_;
};

}  // namespace kitchen_recognition

PLUGINLIB_EXPORT_CLASS(kitchen_recognition::ObjectRecognitionNodelet, nodelet::Nodelet)
