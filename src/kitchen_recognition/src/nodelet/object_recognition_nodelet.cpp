// ObjectRecognition nodelet: the thin ROS wrapper around Recogniser (thesis
// §10.6, Table 10.9). ~cloud (organized PointCloud2) and ~objects
// (ObjectArray with indices into it) are paired by exact stamp; ~output is
// the same ObjectArray with label, label_confidence, shape and
// shape_confidence filled. Frames that cannot be recognised (an empty or
// unorganized cloud, no transform, a repeated stamp) are dropped, objects that
// cannot (indices outside the cloud, too few finite points) are marked unknown;
// both are reported in /diagnostics ("<nodelet>: input").
#include "kitchen_recognition/recogniser.h"
#include "kitchen_recognition/temporal_smoothing.h"

#include <kitchen_msgs/ObjectArray.h>
#include <kitchen_perception/ros/parameter_check.h>
#include <kitchen_recognition/ObjectRecognitionConfig.h>

#include <dynamic_reconfigure/server.h>
#include <kitchen_diagnostics/input_health.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <nodelet/nodelet.h>
#include <pcl_conversions/pcl_conversions.h>
#include <pcl_ros/point_cloud.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/package.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>

#include <memory>
#include <mutex>

namespace kitchen_recognition
{
class ObjectRecognitionNodelet : public nodelet::Nodelet
{
public:
  ~ObjectRecognitionNodelet() override
  {
    sync_.reset();  // the synchronizer goes before the subscribers it listens to
  }

private:
  using Config = kitchen_recognition::ObjectRecognitionConfig;
  // The cloud arrives as PCL's type: inside the camera's manager the calibration's cloud is
  // then passed by pointer, not serialized and converted again (7 MB a frame).
  using Policy = message_filters::sync_policies::ExactTime<Cloud, kitchen_msgs::ObjectArray>;

  void onInit() override
  {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    XmlRpc::XmlRpcValue params;
    const std::string problem = pnh.getParam("", params) ?
                                    kitchen_perception::parameterProblem<Config>(params, { "queue_size" }, pnh.getNamespace()) :
                                    "";
    if (!problem.empty())
    {
      NODELET_FATAL("%s: not started: %s", getName().c_str(), problem.c_str());
      return;
    }
    queue_size_ = pnh.param("queue_size", 5);
    health_ = std::make_unique<kitchen_diagnostics::InputHealth>(getNodeHandle(), pnh, getName(), "input");

    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, getNodeHandle());

    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<Config>>(reconfigure_mutex_, pnh);
    reconfigure_->setCallback([this](Config& config, uint32_t) { configure(config); });
    if (!recogniser_)
    {
      NODELET_FATAL("%s: not started: %s", getName().c_str(), model_error_.c_str());
      reconfigure_.reset();  // nothing left that looks like a running stage
      return;
    }

    Policy policy(queue_size_);
    policy.setReset(true);  // a bag that loops sends the clock back: start pairing afresh, do not stall
    sync_ = std::make_unique<message_filters::Synchronizer<Policy>>(static_cast<const Policy&>(policy), cloud_sub_, objects_sub_);
    sync_->registerCallback(&ObjectRecognitionNodelet::onFrame, this);

    // Subscribe only while someone listens to the output.
    std::lock_guard<std::mutex> lock(connect_mutex_);
    ros::SubscriberStatusCallback connect = [this](const ros::SingleSubscriberPublisher&) { onConnection(); };
    publisher_ = pnh.advertise<kitchen_msgs::ObjectArray>("output", 1, connect, connect);
  }

  void onConnection()
  {
    std::lock_guard<std::mutex> lock(connect_mutex_);
    if (publisher_.getNumSubscribers() == 0)
    {
      cloud_sub_.unsubscribe();
      objects_sub_.unsubscribe();
    }
    else if (!cloud_sub_.getSubscriber())
    {
      ros::NodeHandle& pnh = getPrivateNodeHandle();
      cloud_sub_.subscribe(pnh, "cloud", queue_size_);
      objects_sub_.subscribe(pnh, "objects", queue_size_);
    }
  }

  void configure(const Config& config)
  {
    std::lock_guard<std::mutex> lock(process_mutex_);
    const std::string dir =
        (config.model_dir.empty() ? ros::package::getPath("kitchen_recognition") + "/models" : config.model_dir) +
        "/" + config.method;
    if (dir != model_path_)
    {
      try
      {
        recogniser_ = std::make_unique<Recogniser>(Recogniser::load(dir));
        model_path_ = dir;
        smoother_.reset();
        NODELET_INFO("loaded the %s recogniser from %s (%zu classes)", recogniser_->method().c_str(), dir.c_str(),
                     recogniser_->labels().size());
      }
      catch (const ModelError& e)
      {
        model_error_ = e.what();
        if (recogniser_)
          NODELET_ERROR("%s; keeping the previous model", e.what());
      }
    }
    if (recogniser_)
      recogniser_->setUnknownThreshold(float(config.unknown_threshold));
    TemporalSmoothingParams smoothing;
    smoothing.weight = float(config.smoothing_weight);
    smoothing.max_distance = float(config.track_distance);
    smoother_.setParams(smoothing);
    config_ = config;
  }

  /// Up vector and camera position in the cloud's frame; false, with the reason in `problem`, when tf has none.
  bool geometry(const std_msgs::Header& header, Eigen::Vector3f& up, Eigen::Vector3f& viewpoint, std::string& problem)
  {
    try
    {
      up = Eigen::Vector3f(float(config_.up_x), float(config_.up_y), float(config_.up_z));
      if (!config_.world_frame.empty())
      {
        const auto q = tf_buffer_->lookupTransform(header.frame_id, config_.world_frame, header.stamp,
                                                   ros::Duration(0.1))
                           .transform.rotation;
        up = (Eigen::Quaterniond(q.w, q.x, q.y, q.z) * Eigen::Vector3d::UnitZ()).cast<float>();
      }
      viewpoint = Eigen::Vector3f::Zero();
      if (!config_.camera_frame.empty())
      {
        const auto t = tf_buffer_->lookupTransform(header.frame_id, config_.camera_frame, header.stamp,
                                                   ros::Duration(0.1))
                           .transform.translation;
        viewpoint = Eigen::Vector3f(float(t.x), float(t.y), float(t.z));
      }
    }
    catch (const tf2::TransformException& e)
    {
      problem = "no transform for the cloud frame '" + header.frame_id + "', frame dropped: " + e.what();
      return false;
    }
    return true;
  }

  void onFrame(const boost::shared_ptr<const Cloud>& cloud_msg, const kitchen_msgs::ObjectArrayConstPtr& objects_msg)
  {
    // Frames are processed one at a time: the smoother's tracks need them in order.
    std::lock_guard<std::mutex> lock(process_mutex_);
    if (!recogniser_)
    {
      health_->rejected("no recognition model loaded (see model_dir and method), frame dropped");
      return;
    }
    if (cloud_msg->empty())
    {
      health_->rejected("the cloud is empty, frame dropped");
      return;
    }
    if (cloud_msg->height < 2)
    {
      health_->rejected("the cloud is not organized (" + std::to_string(cloud_msg->width) + " x " +
                        std::to_string(cloud_msg->height) + "), frame dropped");
      return;
    }
    const std_msgs::Header header = pcl_conversions::fromPCL(cloud_msg->header);
    if (header.stamp == last_stamp_)
    {
      // A repeated frame would count twice in the smoother's tracks.
      health_->rejected("stamp " + std::to_string(header.stamp.toSec()) + " repeats the last frame's, frame dropped");
      return;
    }
    if (header.stamp + ros::Duration(1.0) < last_stamp_)
    {
      // A looping bag or a restarted simulation: the tracks kept are of the future. tf2_ros
      // clears the transforms itself when the clock goes back.
      NODELET_WARN("frame stamps went back %.1f s (input restarted?): object tracks cleared",
                   (last_stamp_ - header.stamp).toSec());
      smoother_.reset();
    }
    last_stamp_ = header.stamp;
    Eigen::Vector3f up, viewpoint;
    std::string problems;
    if (!geometry(header, up, viewpoint, problems))
    {
      health_->rejected(problems);
      return;
    }
    const Cloud& cloud = *cloud_msg;

    kitchen_msgs::ObjectArray::Ptr output(new kitchen_msgs::ObjectArray(*objects_msg));
    std::vector<std::size_t> recognised;
    std::vector<Eigen::Vector3f> centroids;
    std::vector<Recognition> results;
    for (std::size_t i = 0; i < output->objects.size(); ++i)
    {
      kitchen_msgs::Object& object = output->objects[i];
      try
      {
        const std::vector<int> indices(object.indices.begin(), object.indices.end());
        const ObjectView view(cloud, indices, up, viewpoint, recogniser_->viewParams());
        results.push_back(recogniser_->recognise(view));
        centroids.push_back(view.centroid());
        recognised.push_back(i);
      }
      catch (const InputError& e)
      {
        problems += (problems.empty() ? "object " : "; object ") + std::to_string(i) + " not recognised: " + e.what();
        object.label = kUnknownLabel;
        object.label_confidence = 0.f;
        object.shape = kitchen_msgs::Object::SHAPE_UNKNOWN;
        object.shape_confidence = 0.f;
      }
    }
    if (config_.smoothing_weight < 1.0)
      results = smoother_.update(centroids, results, *recogniser_);
    for (std::size_t k = 0; k < recognised.size(); ++k)
    {
      kitchen_msgs::Object& object = output->objects[recognised[k]];
      object.label = results[k].label;
      object.label_confidence = results[k].label_confidence;
      object.shape = static_cast<uint8_t>(results[k].shape);
      object.shape_confidence = results[k].shape_confidence;
    }
    publisher_.publish(output);
    if (problems.empty())
      health_->accepted();
    else
      health_->rejected(problems);
  }

  int queue_size_ = 5;
  std::unique_ptr<kitchen_diagnostics::InputHealth> health_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  ros::Time last_stamp_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<Config>> reconfigure_;

  std::mutex connect_mutex_;
  message_filters::Subscriber<Cloud> cloud_sub_;
  message_filters::Subscriber<kitchen_msgs::ObjectArray> objects_sub_;
  std::unique_ptr<message_filters::Synchronizer<Policy>> sync_;
  ros::Publisher publisher_;  ///< destroyed first: its connection callback uses the subscribers

  std::mutex process_mutex_;  ///< guards everything below
  Config config_;
  std::string model_path_;
  std::string model_error_;  ///< why the last model failed to load
  std::unique_ptr<Recogniser> recogniser_;
  TemporalSmoother smoother_;
};

}  // namespace kitchen_recognition

PLUGINLIB_EXPORT_CLASS(kitchen_recognition::ObjectRecognitionNodelet, nodelet::Nodelet)
