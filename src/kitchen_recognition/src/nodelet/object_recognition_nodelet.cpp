// ObjectRecognition nodelet: the thin ROS wrapper around Recogniser (thesis
// §10.6, Table 10.9). ~cloud (PointCloud2) and ~objects (ObjectArray with
// indices into it) are paired by exact stamp; ~output is the same ObjectArray
// with label, label_confidence, shape and shape_confidence filled. An
// unorganized cloud is recognised on the pixel grid the segmentation laid it
// out on (kitchen_perception's CameraModel, ~camera_info). Frames that cannot
// be recognised (an empty cloud, no transform, a repeated stamp) are dropped,
// objects that cannot (indices outside the cloud, too few finite points) are marked unknown;
// both are reported in /diagnostics ("<nodelet>: input").
//
// A new model (model_dir or method changed, or ~reload after a lab re-trained into the same
// directory) is loaded off the frame path and swapped in between two frames; one that does not
// load leaves the model in use and says why.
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
#include <ros/callback_queue.h>
#include <ros/package.h>
#include <ros/spinner.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <future>
#include <memory>
#include <mutex>

namespace kitchen_recognition
{
class ObjectRecognitionNodelet : public kitchen_diagnostics::StageNodelet<ObjectRecognitionConfig>
{
  void setup() override
  {
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
    camera_model_.subscribe(pnh_, "camera_info");
    publisher_ = advertise<kitchen_msgs::ObjectArray>("output");
    // A thread of its own: a reload must not wait for frames, nor hold one of the manager's
    // worker threads, which serve every stage of the camera, while it loads.
    ros::NodeHandle reload_nh(pnh_);
    reload_nh.setCallbackQueue(&reload_queue_);
    reload_service_ = reload_nh.advertiseService("reload", &ObjectRecognitionNodelet::onReload, this);
    reload_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &reload_queue_);
    reload_spinner_->start();
    // The cloud arrives as PCL's type: inside the camera's manager the calibration's cloud is
    // then passed by pointer, not serialized and converted again (7 MB a frame).
    pairedInputs(std::string("cloud"), std::string("objects"), &ObjectRecognitionNodelet::onFrame);
  }

  /// The first model is loaded here (a ModelError stops the stage); a later change of the
  /// model's directory loads it in the background while the frames keep the model in use.
  void configure(const ObjectRecognitionConfig& config) override
  {
    const std::string dir = modelPath(config.model_dir, config.method);
    bool first, changed;
    {
      std::lock_guard<std::mutex> lock(model_mutex_);
      first = !recogniser_;
      changed = dir != wanted_model_path_;
      wanted_model_path_ = dir;
      unknown_threshold_ = float(config.unknown_threshold);
      if (!first)
        recogniser_->setUnknownThreshold(unknown_threshold_);
      TemporalSmoothingParams smoothing;
      smoothing.weight = float(config.smoothing_weight);
      smoothing.max_distance = float(config.track_distance);
      smoother_.setParams(smoothing);
    }
    if (first)
    {
      const ModelSwap swap = swapModel(dir, std::chrono::steady_clock::now());
      if (!swap.loaded)
        throw ModelError(swap.message);
    }
    else if (changed)
    {
      // Waits for a load still running only when the directory changed again within one load.
      background_load_ = std::async(std::launch::async,
                                    [this, dir, asked = std::chrono::steady_clock::now()] { swapModel(dir, asked); });
    }
    config_ = config;
  }

  struct ModelSwap
  {
    bool loaded = false;
    std::string message;  ///< what was loaded, or why nothing was
  };

  /// Loads the model in `dir` and swaps it in between two frames; a model that does not load
  /// leaves the one in use. Logs and returns the outcome in one line. A load of `dir` that
  /// started after `asked` (a reconfigure and a ~reload at once) read files as new: its outcome
  /// is returned without loading again, which would take the frames' CPU a second time.
  ModelSwap swapModel(const std::string& dir, std::chrono::steady_clock::time_point asked)
  {
    std::lock_guard<std::mutex> one_load_at_a_time(load_mutex_);
    if (last_load_.dir == dir && last_load_.started >= asked)
      return last_load_.swap;
    const auto started = std::chrono::steady_clock::now();
    last_load_ = Load{ dir, started, loadAndSwap(dir) };
    return last_load_.swap;
  }

  /// swapModel()'s load, with load_mutex_ held.
  ModelSwap loadAndSwap(const std::string& dir)
  {
    std::unique_ptr<Recogniser> recogniser;
    try
    {
      recogniser = std::make_unique<Recogniser>(loadBesideFrames(dir));
    }
    catch (const std::exception& e)
    {
      std::lock_guard<std::mutex> lock(model_mutex_);
      const ModelSwap kept{ false, "the model in " + dir + " did not load" +
                                       (recogniser_ ? ", the one from " + model_path_ + " is kept" : "") + ": " +
                                       e.what() };
      NODELET_ERROR("%s", kept.message.c_str());
      return kept;
    }
    const ModelSwap loaded{ true, "loaded the " + recogniser->method() + " recogniser from " + dir + " (" +
                                      std::to_string(recogniser->labels().size()) + " classes)" };
    {
      std::lock_guard<std::mutex> lock(model_mutex_);
      recogniser->setUnknownThreshold(unknown_threshold_);
      recogniser_ = std::move(recogniser);
      model_path_ = dir;
      smoother_.reset();  // the tracks hold the old model's class probabilities
    }
    NODELET_INFO("%s", loaded.message.c_str());
    return loaded;
  }

  /// Recogniser::load(dir) in a thread of the lowest CPU priority: parsing a model takes a core
  /// for ~0.5 s, which a busy machine would otherwise take from the camera's frames.
  static Recogniser loadBesideFrames(const std::string& dir)
  {
    return std::async(std::launch::async, [dir] {
             setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19);  // Linux: this thread only
             return Recogniser::load(dir);
           })
        .get();
  }

  static std::string modelPath(const std::string& model_dir, const std::string& method)
  {
    return (model_dir.empty() ? ros::package::getPath("kitchen_recognition") + "/models" : model_dir) + "/" + method;
  }

  /// ~reload: the model ~model_dir and ~method name (dynamic_reconfigure keeps them on the
  /// parameter server before the next frame would see them).
  bool onReload(std_srvs::Trigger::Request& /*request*/, std_srvs::Trigger::Response& response)
  {
    const auto asked = std::chrono::steady_clock::now();
    std::string model_dir, method, dir;
    const bool named = pnh_.getParam("model_dir", model_dir) && pnh_.getParam("method", method);
    {
      std::lock_guard<std::mutex> lock(model_mutex_);
      if (named)
        wanted_model_path_ = modelPath(model_dir, method);  // the next configure() loads it no second time
      dir = wanted_model_path_;
    }
    const ModelSwap swap = swapModel(dir, asked);
    response.success = swap.loaded;
    response.message = swap.message;
    return true;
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
    std::string problems;
    {
      std::lock_guard<std::mutex> lock(model_mutex_);
      problems = label(grid, up, camera_pose.translation(), output->objects);
    }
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
      std::lock_guard<std::mutex> lock(model_mutex_);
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
  /// recognised), smoothed over the frames; returns why objects were not recognised. Called with
  /// model_mutex_ held.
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
  ObjectRecognitionConfig config_;  ///< frames and configure() only
  ros::Time last_stamp_;
  kitchen_perception::CameraModel camera_model_;

  std::mutex load_mutex_;  ///< one model load at a time: the last one asked for wins
  struct Load
  {
    std::string dir;
    std::chrono::steady_clock::time_point started;
    ModelSwap swap;
  };
  Load last_load_;  ///< guarded by load_mutex_
  std::mutex model_mutex_;  ///< guards the fields below (frames, reloads, configure())
  std::string wanted_model_path_;  ///< the model directory the parameters name
  std::string model_path_;         ///< the model directory in use
  float unknown_threshold_ = 0.3f;
  std::unique_ptr<Recogniser> recogniser_;
  TemporalSmoother smoother_;

  // Declared last, destroyed first: a reload or a load that still runs finishes while the
  // fields above it uses are there.
  ros::CallbackQueue reload_queue_;
  ros::ServiceServer reload_service_;
  std::unique_ptr<ros::AsyncSpinner> reload_spinner_;  ///< stopped before the service goes
  std::future<void> background_load_;
};

}  // namespace kitchen_recognition

PLUGINLIB_EXPORT_CLASS(kitchen_recognition::ObjectRecognitionNodelet, nodelet::Nodelet)
