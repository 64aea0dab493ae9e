// StageNodelet: what every perception nodelet shares — parameters through
// dynamic_reconfigure, inputs paired by exact stamp, per-frame timing in
// /diagnostics, throttled errors for bad input. A stage only converts its
// messages and calls its library class.
#pragma once

#include "kitchen_perception/ros/parameter_check.h"
#include "kitchen_perception/types.h"

#include <dynamic_reconfigure/server.h>
#include <kitchen_diagnostics/input_health.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <nodelet/nodelet.h>
#include <pcl_ros/point_cloud.h>
#include <ros/ros.h>

#include <boost/any.hpp>
#include <boost/bind/bind.hpp>
#include <boost/thread/recursive_mutex.hpp>

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>
#include <vector>

namespace kitchen_perception
{
/// Clouds as they travel between the nodelets of one manager (zero-copy).
using CloudMsg = Cloud;

/// Copies the values of a dynamic_reconfigure Config into a library parameter
/// struct by name (the struct's visit() lists its fields, named as in the .cfg).
template <class Config, class Params>
void fromConfig(const Config& config, Params& params)
{
  std::map<std::string, boost::any> values;
  for (const auto& description : Config::__getParamDescriptions__())
    description->getValue(config, values[description->name]);
  params.visit([&](const char* name, auto& field) {
    const auto it = values.find(name);
    if (it != values.end())
      field = boost::any_cast<std::decay_t<decltype(field)>>(it->second);
  });
}

/// Base of the stage nodelets. onInit follows image_pipeline's order: node
/// handles, private parameters, the reconfigure server, then the stage's
/// setup() (advertise, then subscribe). Threading: the manager serves one
/// nodelet's callbacks one at a time, but the reconfigure callback comes from
/// another thread, so a stage copies its Config with config() per frame.
template <class Config>
class StageNodelet : public nodelet::Nodelet
{
public:
  ~StageNodelet() override
  {
    sync_.reset();  // synchronizers before their subscribers
  }

protected:
  /// Advertise the outputs, then subscribe (subscribe() / subscribeExact()). A file the
  /// stage cannot start without throws (std::exception): the stage then does not run.
  virtual void setup() = 0;
  /// The stage's private parameters that are not in its Config (frames, files...).
  virtual std::vector<std::string> ownParameters() const { return {}; }
  /// A new Config arrived (from the reconfigure thread).
  virtual void reconfigured(const Config& /*config*/) {}

  Config config() const
  {
    boost::recursive_mutex::scoped_lock lock(config_mutex_);
    return config_;
  }

  template <class M, class Stage>
  void subscribe(const std::string& topic, void (Stage::*callback)(const boost::shared_ptr<const M>&))
  {
    single_ = pnh_.subscribe<M>(topic, queue_size_, boost::bind(callback, static_cast<Stage*>(this), boost::placeholders::_1));
  }

  /// Two inputs paired by exact stamp (both come from one camera frame).
  template <class M1, class M2, class Stage>
  void subscribeExact(const std::string& topic1, const std::string& topic2,
                      void (Stage::*callback)(const boost::shared_ptr<const M1>&, const boost::shared_ptr<const M2>&))
  {
    using Policy = message_filters::sync_policies::ExactTime<M1, M2>;
    auto sub1 = std::make_shared<message_filters::Subscriber<M1>>(pnh_, topic1, queue_size_);
    auto sub2 = std::make_shared<message_filters::Subscriber<M2>>(pnh_, topic2, queue_size_);
    Policy policy(queue_size_);
    policy.setReset(true);  // a bag that loops sends the clock back: start pairing afresh, do not stall
    auto sync = std::make_shared<message_filters::Synchronizer<Policy>>(static_cast<const Policy&>(policy), *sub1, *sub2);
    sync->registerCallback(boost::bind(callback, static_cast<Stage*>(this), boost::placeholders::_1, boost::placeholders::_2));
    subscribers_ = { sub1, sub2 };
    sync_ = sync;
  }

  /// Runs one frame's work, timed for /diagnostics. Bad input (InputError,
  /// tf failures...) drops the frame with a throttled error; the nodelet keeps running.
  template <class Work>
  void frame(Work&& work)
  {
    const auto start = std::chrono::steady_clock::now();
    try
    {
      work();
    }
    catch (const std::exception& e)
    {
      health_->rejected(e.what());
      return;
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    health_->accepted();
    std::lock_guard<std::mutex> lock(stats_mutex_);
    durations_.push_back(ms);
    if (durations_.size() > 100)
      durations_.pop_front();
  }

  ros::NodeHandle nh_, pnh_;

private:
  void onInit() final
  {
    nh_ = getNodeHandle();
    pnh_ = getPrivateNodeHandle();
    // A bad site file stops the stage here, before dynamic_reconfigure would hide the problem.
    XmlRpc::XmlRpcValue params;
    std::vector<std::string> own_keys = ownParameters();
    own_keys.insert(own_keys.end(), { "queue_size", "diagnostic_period" });
    const std::string problem =
        pnh_.getParam("", params) ? parameterProblem<Config>(params, own_keys, pnh_.getNamespace()) : "";
    if (!problem.empty())
    {
      NODELET_FATAL("%s: not started: %s", getName().c_str(), problem.c_str());
      return;
    }
    pnh_.param("queue_size", queue_size_, 5);

    server_ = std::make_shared<dynamic_reconfigure::Server<Config>>(config_mutex_, pnh_);
    server_->setCallback([this](Config& config, uint32_t /*level*/) {
      {
        boost::recursive_mutex::scoped_lock lock(config_mutex_);
        config_ = config;
      }
      reconfigured(config);
    });

    health_ = std::make_unique<kitchen_diagnostics::InputHealth>(nh_, pnh_, getName(), "processing",
                                                                 [this](kitchen_diagnostics::InputHealth::Status& status) { addTimings(status); });

    try
    {
      setup();
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("%s: not started: %s", getName().c_str(), e.what());
      // Nothing left that looks like a running stage: no input, no status, no reconfigure.
      sync_.reset();  // synchronizers before their subscribers
      subscribers_.clear();
      single_.shutdown();
      health_.reset();
      server_.reset();
    }
  }

  void addTimings(kitchen_diagnostics::InputHealth::Status& status)
  {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    std::vector<double> sorted(durations_.begin(), durations_.end());
    std::sort(sorted.begin(), sorted.end());
    const double mean = sorted.empty() ? 0.0 : std::accumulate(sorted.begin(), sorted.end(), 0.0) / sorted.size();
    const double p95 = sorted.empty() ? 0.0 : sorted[static_cast<std::size_t>(0.95 * (sorted.size() - 1))];
    status.add("mean time per frame [ms] (last 100)", mean);
    status.add("p95 time per frame [ms] (last 100)", p95);
  }

  int queue_size_ = 5;
  mutable boost::recursive_mutex config_mutex_;
  Config config_;
  std::shared_ptr<dynamic_reconfigure::Server<Config>> server_;
  ros::Subscriber single_;
  std::vector<std::shared_ptr<void>> subscribers_;
  std::shared_ptr<void> sync_;

  std::mutex stats_mutex_;  ///< guards durations_ (frames and the diagnostics timer)
  std::deque<double> durations_;
  std::unique_ptr<kitchen_diagnostics::InputHealth> health_;  ///< declared last: its timer reads durations_
};

}  // namespace kitchen_perception
