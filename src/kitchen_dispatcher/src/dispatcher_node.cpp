// kitchen_dispatcher node: pairs the object arrays of 1-4 camera pipelines with
// message_filters ApproximateTime, fuses them in the world frame and publishes
// /kitchen/objects, box and name markers, the table occupancy and (while subscribed)
// every live camera's object points as one cloud. Bad input (too many objects, non-finite
// poses or sizes, frames without a transform, unusable object points) is left out and
// reported in /diagnostics ("<node>: input"). A camera that
// stops for longer than ~camera_timeout is dropped from the synchronizer (and
// taken back when it returns), because ApproximateTime stalls on a silent input.
// Threading: one spinner thread runs every callback (subscriber status callbacks
// included), so no member needs a lock.

#include "kitchen_dispatcher/camera_watchdog.h"
#include "kitchen_dispatcher/cloud_merge.h"
#include "kitchen_dispatcher/input_check.h"
#include "kitchen_dispatcher/object_fusion.h"
#include "kitchen_dispatcher/table_occupancy.h"

#include <kitchen_diagnostics/input_health.h>
#include <kitchen_msgs/ObjectArray.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/synchronizer.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <boost/function.hpp>
#include <functional>
#include <memory>
#include <sstream>

namespace kitchen_dispatcher
{
namespace
{
using ObjectArray = kitchen_msgs::ObjectArray;
using ObjectSubscriber = message_filters::Subscriber<ObjectArray>;
using FramesCallback = std::function<void(const std::vector<ObjectArray::ConstPtr>&)>;
namespace policies = message_filters::sync_policies;

// Owns whatever pairs the live cameras' messages; destroying it disconnects from the subscribers.
// message_filters only binds member functions of fixed arity, hence one forwarder per arity.
struct Pairing
{
  explicit Pairing(FramesCallback callback) : callback_(std::move(callback)) {}
  virtual ~Pairing() = default;

  using P = ObjectArray::ConstPtr;
  void on1(const P& a) { callback_({ a }); }
  void on2(const P& a, const P& b) { callback_({ a, b }); }
  void on3(const P& a, const P& b, const P& c) { callback_({ a, b, c }); }
  void on4(const P& a, const P& b, const P& c, const P& d) { callback_({ a, b, c, d }); }

private:
  FramesCallback callback_;
};

struct SingleCamera : Pairing
{
  SingleCamera(ObjectSubscriber& input, FramesCallback callback) : Pairing(std::move(callback))
  {
    connection_ = input.registerCallback(&Pairing::on1, static_cast<Pairing*>(this));
  }
  ~SingleCamera() override { connection_.disconnect(); }

private:
  message_filters::Connection connection_;
};

template <class Policy>
struct Synchronized : Pairing
{
  template <class Forward, class... Inputs>
  Synchronized(int queue_size, double slop, FramesCallback callback, Forward forward, Inputs&... inputs) : Pairing(std::move(callback))
  {
    Policy policy(queue_size);  // passed as const so the policy overload, not a filter one, is chosen
    policy.setMaxIntervalDuration(ros::Duration(slop));
    policy.setReset(true);  // a bag that loops sends the clock back: start pairing afresh, do not stall
    sync_ = std::make_unique<message_filters::Synchronizer<Policy>>(static_cast<const Policy&>(policy), inputs...);
    sync_->registerCallback(forward, static_cast<Pairing*>(this));
  }

private:
  std::unique_ptr<message_filters::Synchronizer<Policy>> sync_;
};

std::unique_ptr<Pairing> makePairing(const std::vector<ObjectSubscriber*>& in, int queue_size, double slop, const FramesCallback& callback)
{
  using M = ObjectArray;
  switch (in.size())
  {
    case 1:
      return std::make_unique<SingleCamera>(*in[0], callback);
    case 2:
      return std::make_unique<Synchronized<policies::ApproximateTime<M, M>>>(queue_size, slop, callback, &Pairing::on2, *in[0], *in[1]);
    case 3:
      return std::make_unique<Synchronized<policies::ApproximateTime<M, M, M>>>(queue_size, slop, callback, &Pairing::on3, *in[0], *in[1],
                                                                                 *in[2]);
    case 4:
      return std::make_unique<Synchronized<policies::ApproximateTime<M, M, M, M>>>(queue_size, slop, callback, &Pairing::on4, *in[0],
                                                                                    *in[1], *in[2], *in[3]);
    default:
      return nullptr;
  }
}

/// The object as received, in its camera's frame (checked before it is moved to the world).
ObjectObservation toObservation(const kitchen_msgs::Object& object, const std::string& camera)
{
  ObjectObservation observation;
  observation.label = object.label;
  observation.label_confidence = object.label_confidence;
  observation.shape = object.shape;
  observation.shape_confidence = object.shape_confidence;
  tf2::fromMsg(object.pose.position, observation.centre);
  tf2::fromMsg(object.pose.orientation, observation.orientation);
  observation.dimensions = Eigen::Vector3d(object.dimensions.x, object.dimensions.y, object.dimensions.z);
  observation.point_count = object.point_count;
  observation.cameras = object.cameras.empty() ? std::vector<std::string>{ camera } : object.cameras;
  return observation;
}

void moveToWorld(ObjectObservation& observation, const Eigen::Isometry3d& to_world)
{
  observation.centre = to_world * observation.centre;
  observation.orientation = Eigen::Quaterniond(to_world.rotation()) * observation.orientation.normalized();
}

kitchen_msgs::Object toMessage(const ObjectObservation& observation)
{
  kitchen_msgs::Object object;
  object.label = observation.label;
  object.label_confidence = observation.label_confidence;
  object.shape = observation.shape;
  object.shape_confidence = observation.shape_confidence;
  object.pose.position = tf2::toMsg(observation.centre);
  object.pose.orientation = tf2::toMsg(observation.orientation);
  object.dimensions.x = observation.dimensions.x();
  object.dimensions.y = observation.dimensions.y();
  object.dimensions.z = observation.dimensions.z();
  object.cameras = observation.cameras;
  object.point_count = observation.point_count;
  return object;
}

std_msgs::ColorRGBA labelColour(const std::string& label)
{
  // A stable colour per label so rviz shows the same object in the same colour.
  const std::size_t hash = std::hash<std::string>()(label);
  std_msgs::ColorRGBA colour;
  colour.r = 0.3f + 0.7f * static_cast<float>(hash % 256) / 255.0f;
  colour.g = 0.3f + 0.7f * static_cast<float>((hash / 256) % 256) / 255.0f;
  colour.b = 0.3f + 0.7f * static_cast<float>((hash / 65536) % 256) / 255.0f;
  colour.a = 0.6f;
  return colour;
}

double readDouble(const XmlRpc::XmlRpcValue& value, const std::string& what)
{
  if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    return static_cast<double>(value);
  if (value.getType() == XmlRpc::XmlRpcValue::TypeInt)
    return static_cast<int>(value);
  throw std::invalid_argument(what + " must be a number");
}

std::vector<FixedZone> readZones(const ros::NodeHandle& pnh)
{
  std::vector<FixedZone> zones;
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("occupancy/fixed_zones", list))
    return zones;
  if (list.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw std::invalid_argument("~occupancy/fixed_zones must be a list of {name, min_x, min_y, max_x, max_y}");
  for (int i = 0; i < list.size(); ++i)
  {
    XmlRpc::XmlRpcValue& entry = list[i];
    const std::string where = "~occupancy/fixed_zones[" + std::to_string(i) + "]";
    if (entry.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      throw std::invalid_argument(where + " must be a dictionary");
    FixedZone zone;
    zone.name = entry.hasMember("name") ? static_cast<std::string>(entry["name"]) : "zone" + std::to_string(i);
    for (const char* key : { "min_x", "min_y", "max_x", "max_y" })
      if (!entry.hasMember(key))
        throw std::invalid_argument(where + " lacks " + key);
    zone.min_x = readDouble(entry["min_x"], where + ".min_x");
    zone.min_y = readDouble(entry["min_y"], where + ".min_y");
    zone.max_x = readDouble(entry["max_x"], where + ".max_x");
    zone.max_y = readDouble(entry["max_y"], where + ".max_y");
    zones.push_back(zone);
  }
  return zones;
}
}  // namespace

class Dispatcher
{
public:
  Dispatcher(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), tf_listener_(tf_buffer_)
  {
    pnh.param<std::vector<std::string>>("cameras", cameras_, { "cam1", "cam2", "cam3" });
    if (cameras_.empty() || cameras_.size() > 4)
      throw std::invalid_argument("~cameras must name 1 to 4 cameras, got " + std::to_string(cameras_.size()));
    pnh.param<std::string>("world_frame", world_frame_, "world");
    pnh.param("queue_size", queue_size_, 10);
    pnh.param("slop", slop_, 0.05);
    pnh.param("max_objects", max_objects_, 100);
    camera_timeout_ = pnh.param("camera_timeout", 0.5);
    FusionParams fusion;
    pnh.param("fusion/min_iou", fusion.min_iou, fusion.min_iou);
    pnh.param("fusion/max_centre_distance", fusion.max_centre_distance, fusion.max_centre_distance);
    fusion_ = ObjectFusion(fusion);
    GridSpec grid;
    pnh.param("occupancy/origin_x", grid.origin_x, -1.0);
    pnh.param("occupancy/origin_y", grid.origin_y, -0.4);
    pnh.param("occupancy/resolution", grid.resolution, 0.02);
    pnh.param("occupancy/width", grid.width, 100);
    pnh.param("occupancy/height", grid.height, 40);
    pnh.param("occupancy/table_height", table_height_, 0.90);
    occupancy_ = std::make_unique<TableOccupancy>(grid, readZones(pnh), pnh.param("occupancy/margin", 0.01));
    health_ = std::make_unique<kitchen_diagnostics::InputHealth>(nh_, pnh, ros::this_node::getName(), "input");
    watchdog_ = std::make_unique<CameraWatchdog>(cameras_.size(), camera_timeout_, ros::Time::now().toSec());

    objects_pub_ = nh_.advertise<ObjectArray>("kitchen/objects", 10);
    boxes_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("kitchen/object_boxes", 2);
    names_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("kitchen/object_names", 2);
    occupancy_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("kitchen/occupancy", 2, true);
    occupancy_cells_pub_ = nh_.advertise<visualization_msgs::Marker>("kitchen/occupancy_cells", 2);
    // The cameras' object points are only subscribed to while someone wants the merged cloud.
    const ros::SubscriberStatusCallback points_wanted = [this](const ros::SingleSubscriberPublisher&) { subscribePoints(); };
    points_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("kitchen/object_points", 2, points_wanted, points_wanted);
    pnh.param<std::string>("points_topic", points_topic_, "object_segmentation/cloud");
    latest_points_.resize(cameras_.size());
    heard_.assign(cameras_.size(), false);

    for (std::size_t camera = 0; camera < cameras_.size(); ++camera)
    {
      auto subscriber = std::make_unique<ObjectSubscriber>(nh_, cameras_[camera] + "/objects", queue_size_);
      subscriber->registerCallback(boost::function<void(const ObjectArray::ConstPtr&)>(
          [this, camera](const ObjectArray::ConstPtr&) {
            watchdog_->seen(camera, ros::Time::now().toSec());
            heard_[camera] = true;
          }));
      subscribers_.push_back(std::move(subscriber));
    }
    live_ = watchdog_->alive(ros::Time::now().toSec());
    rebuildPairing();
    watchdog_timer_ = nh_.createTimer(ros::Duration(std::min(0.1, camera_timeout_ / 2.0)), &Dispatcher::checkCameras, this);
  }

  ~Dispatcher()
  {
    pairing_.reset();  // synchronizers go before the subscribers they are connected to
  }

private:
  void rebuildPairing()
  {
    pairing_.reset();
    std::vector<ObjectSubscriber*> inputs;
    for (std::size_t camera : live_)
      inputs.push_back(subscribers_[camera].get());
    if (!inputs.empty())
      pairing_ = makePairing(inputs, queue_size_, slop_, [this](const std::vector<ObjectArray::ConstPtr>& frames) { process(frames); });
  }

  void checkCameras(const ros::TimerEvent&)
  {
    const std::vector<std::size_t> alive = watchdog_->alive(ros::Time::now().toSec());
    if (alive == live_)
      return;
    std::string stopped, waiting, returned, fused;
    for (std::size_t camera = 0; camera < cameras_.size(); ++camera)
    {
      const bool was_live = std::count(live_.begin(), live_.end(), camera) > 0;
      const bool is_live = std::count(alive.begin(), alive.end(), camera) > 0;
      if (was_live && !is_live)
        (heard_[camera] ? stopped : waiting) += ' ' + cameras_[camera];
      if (!was_live && is_live)
        returned += ' ' + cameras_[camera];
      if (is_live)
        fused += ' ' + cameras_[camera];
    }
    if (fused.empty())
      fused = " none";
    if (!stopped.empty())
      ROS_WARN("no objects from%s for %.1f s: fusing%s", stopped.c_str(), camera_timeout_, fused.c_str());
    if (!waiting.empty())
      ROS_INFO("waiting for the first objects from%s", waiting.c_str());
    if (!returned.empty())
      ROS_INFO("objects from%s again: fusing%s", returned.c_str(), fused.c_str());
    live_ = alive;
    rebuildPairing();
  }

  /// False, with the reason in `problem`, when tf has no transform from the header's frame.
  bool toWorld(const std_msgs::Header& header, Eigen::Isometry3d& transform, std::string& problem)
  {
    if (header.frame_id.empty() || header.frame_id == world_frame_)
    {
      transform = Eigen::Isometry3d::Identity();
      return true;
    }
    try
    {
      transform = tf2::transformToEigen(tf_buffer_.lookupTransform(world_frame_, header.frame_id, header.stamp, ros::Duration(0.1)));
      return true;
    }
    catch (const tf2::TransformException& error)
    {
      problem = "frame '" + header.frame_id + "' has no transform to '" + world_frame_ + "' (" + error.what() + ")";
      return false;
    }
  }

  void process(const std::vector<ObjectArray::ConstPtr>& frames)
  {
    std::vector<std::vector<ObjectObservation>> per_camera;
    ros::Time newest;
    std::string problems;  // what was left out of this fused frame, for /diagnostics
    const auto leftOut = [&problems](const std::string& what) { problems += (problems.empty() ? "" : "; ") + what; };
    for (std::size_t i = 0; i < frames.size(); ++i)
    {
      const std::string& camera = cameras_[live_[i]];
      std::string problem = frameProblem(frames[i]->objects.size(), static_cast<std::size_t>(max_objects_));
      Eigen::Isometry3d to_world;
      if (!problem.empty() || !toWorld(frames[i]->header, to_world, problem))
      {
        leftOut("objects of " + camera + " dropped: " + problem);
        continue;
      }
      newest = std::max(newest, frames[i]->header.stamp);
      std::vector<ObjectObservation> observations;
      for (std::size_t k = 0; k < frames[i]->objects.size(); ++k)
      {
        ObjectObservation observation = toObservation(frames[i]->objects[k], camera);
        problem = observationProblem(observation);
        if (!problem.empty())
        {
          leftOut("object " + std::to_string(k) + " ('" + observation.label + "') of " + camera + " dropped: " + problem);
          continue;
        }
        moveToWorld(observation, to_world);
        observations.push_back(std::move(observation));
      }
      per_camera.push_back(std::move(observations));
    }
    if (!per_camera.empty())
      publish(per_camera, newest, leftOut);
    if (problems.empty())
      health_->accepted();
    else
      health_->rejected(problems);
  }

  template <class LeftOut>
  void publish(const std::vector<std::vector<ObjectObservation>>& per_camera, const ros::Time& stamp, const LeftOut& leftOut)
  {
    const std::vector<ObjectObservation> fused = fusion_.fuse(per_camera);

    auto output = boost::make_shared<ObjectArray>();
    output->header.stamp = stamp;
    output->header.frame_id = world_frame_;
    for (const ObjectObservation& object : fused)
      output->objects.push_back(toMessage(object));
    publishMarkers(*output);
    publishOccupancy(output->header, fused);
    publishPoints(output->header, leftOut);
    objects_pub_.publish(output);
  }

  void subscribePoints()
  {
    const bool wanted = points_pub_.getNumSubscribers() > 0;
    if (wanted == !points_subs_.empty())
      return;
    points_subs_.clear();
    for (auto& cloud : latest_points_)
      cloud.reset();
    if (!wanted)
      return;
    for (std::size_t camera = 0; camera < cameras_.size(); ++camera)
      points_subs_.push_back(nh_.subscribe<sensor_msgs::PointCloud2>(
          cameras_[camera] + "/" + points_topic_, 2, [this, camera](const sensor_msgs::PointCloud2::ConstPtr& cloud) {
            latest_points_[camera] = cloud;
          }));
  }

  /// Every live camera's latest object points, in the world frame, as one cloud.
  template <class LeftOut>
  void publishPoints(const std_msgs::Header& header, const LeftOut& leftOut)
  {
    if (points_subs_.empty())
      return;
    std::vector<const sensor_msgs::PointCloud2*> clouds;
    std::string first_camera;
    for (std::size_t camera : live_)
    {
      const sensor_msgs::PointCloud2::ConstPtr& cloud = latest_points_[camera];
      if (!cloud)
        continue;
      const std::string left_out = "object points of " + cameras_[camera] + " left out of kitchen/object_points: ";
      const std::string problem = cloudDataProblem(*cloud);
      if (cloud->header.frame_id != world_frame_)
        leftOut(left_out + "they are in frame '" + cloud->header.frame_id + "', not '" + world_frame_ + "'");
      else if (!problem.empty())
        leftOut(left_out + "corrupt cloud, " + problem);
      else if (!clouds.empty() && !sameLayout(*cloud, *clouds.front()))
        leftOut(left_out + "their point fields differ from those of " + first_camera);
      else
      {
        if (clouds.empty())
          first_camera = cameras_[camera];
        clouds.push_back(cloud.get());
      }
    }
    if (clouds.empty())
      return;
    auto merged = boost::make_shared<sensor_msgs::PointCloud2>();
    std::string error;
    if (!concatenateClouds(clouds, *merged, &error))
    {
      leftOut("kitchen/object_points not published: " + error);
      return;
    }
    merged->header = header;
    points_pub_.publish(merged);
  }

  void publishMarkers(const ObjectArray& objects)
  {
    visualization_msgs::MarkerArray boxes, names;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    boxes.markers.push_back(clear);
    names.markers.push_back(clear);
    for (std::size_t i = 0; i < objects.objects.size(); ++i)
    {
      const kitchen_msgs::Object& object = objects.objects[i];
      visualization_msgs::Marker box;
      box.header = objects.header;
      box.ns = "object_boxes";
      box.id = static_cast<int>(i);
      box.type = visualization_msgs::Marker::CUBE;
      box.pose = object.pose;
      box.scale.x = std::max(object.dimensions.x, 1e-3);
      box.scale.y = std::max(object.dimensions.y, 1e-3);
      box.scale.z = std::max(object.dimensions.z, 1e-3);
      box.color = labelColour(object.label);
      boxes.markers.push_back(box);

      visualization_msgs::Marker name = box;
      name.ns = "object_names";
      name.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
      name.pose.orientation = geometry_msgs::Quaternion();
      name.pose.orientation.w = 1.0;
      name.pose.position.z += 0.5 * object.dimensions.z + 0.04;
      name.scale.x = name.scale.y = 0.0;
      name.scale.z = 0.05;
      name.color.r = name.color.g = name.color.b = name.color.a = 1.0f;
      std::ostringstream text;
      text.precision(2);
      text << (object.label.empty() ? "?" : object.label) << ' ' << object.label_confidence;
      name.text = text.str();
      names.markers.push_back(name);
    }
    boxes_pub_.publish(boxes);
    names_pub_.publish(names);
  }

  void publishOccupancy(const std_msgs::Header& header, const std::vector<ObjectObservation>& objects)
  {
    const std::vector<int8_t> cells = occupancy_->compute(objects);
    const GridSpec& grid = occupancy_->grid();
    auto map = boost::make_shared<nav_msgs::OccupancyGrid>();
    map->header = header;
    map->info.map_load_time = header.stamp;
    map->info.resolution = static_cast<float>(grid.resolution);
    map->info.width = static_cast<uint32_t>(grid.width);
    map->info.height = static_cast<uint32_t>(grid.height);
    map->info.origin.position.x = grid.origin_x;
    map->info.origin.position.y = grid.origin_y;
    map->info.origin.position.z = table_height_;
    map->info.origin.orientation.w = 1.0;
    map->data = cells;
    occupancy_pub_.publish(map);

    auto marker = boost::make_shared<visualization_msgs::Marker>();
    marker->header = header;
    marker->ns = "occupancy";
    marker->type = visualization_msgs::Marker::CUBE_LIST;
    marker->pose.orientation.w = 1.0;
    marker->scale.x = marker->scale.y = grid.resolution;
    marker->scale.z = 0.005;
    marker->color.r = 1.0f;
    marker->color.a = 0.5f;
    for (std::size_t index = 0; index < cells.size(); ++index)
    {
      if (cells[index] != TableOccupancy::OCCUPIED)
        continue;
      const Eigen::Vector2d centre = occupancy_->cellCentre(index);
      geometry_msgs::Point point;
      point.x = centre.x();
      point.y = centre.y();
      point.z = table_height_;
      marker->points.push_back(point);
    }
    occupancy_cells_pub_.publish(marker);
  }

  ros::NodeHandle nh_;
  ros::Publisher points_pub_;
  std::string points_topic_;
  std::vector<ros::Subscriber> points_subs_;
  std::vector<sensor_msgs::PointCloud2::ConstPtr> latest_points_;
  std::vector<bool> heard_;  // a camera that never sent is waited for, not reported as stopped
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::vector<std::string> cameras_;
  std::string world_frame_;
  int queue_size_ = 10;
  double slop_ = 0.05;
  int max_objects_ = 100;  // per camera frame: fusion compares every pair of objects
  double camera_timeout_ = 0.5;
  double table_height_ = 0.75;
  ObjectFusion fusion_;
  std::unique_ptr<TableOccupancy> occupancy_;
  std::unique_ptr<CameraWatchdog> watchdog_;
  std::unique_ptr<kitchen_diagnostics::InputHealth> health_;
  std::vector<std::unique_ptr<ObjectSubscriber>> subscribers_;
  std::vector<std::size_t> live_;
  std::unique_ptr<Pairing> pairing_;
  ros::Timer watchdog_timer_;
  ros::Publisher objects_pub_, boxes_pub_, names_pub_, occupancy_pub_, occupancy_cells_pub_;
};
}  // namespace kitchen_dispatcher

int main(int argc, char** argv)
{
  ros::init(argc, argv, "dispatcher");
  try
  {
    kitchen_dispatcher::Dispatcher dispatcher(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  }
  catch (const std::exception& error)
  {
    ROS_FATAL("dispatcher cannot start: %s", error.what());
    return 1;
  }
  return 0;
}
