// StageNodelet: the one nodelet base every stage of the workspace uses (the perception
// stages, the recogniser, the image decoder). It checks the private parameters against the
// stage's .cfg, serves dynamic_reconfigure, subscribes the inputs only while an output has a
// subscriber, pairs two inputs by exact stamp, and reports input health and per-frame timing
// on /diagnostics. A stage only converts its messages and calls its algorithm object.
#pragma once

#include "kitchen_diagnostics/input_health.h"
#include "kitchen_diagnostics/parameter_check.h"
#include "kitchen_diagnostics/statistics.h"

#include <dynamic_reconfigure/server.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <boost/bind/bind.hpp>
#include <boost/thread/recursive_mutex.hpp>

#include <algorithm>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace kitchen_diagnostics
{
/// Base of the stage nodelets, after image_pipeline's onInit order: node handles, private
/// parameters (checked against Config first), the reconfigure server, /diagnostics, the
/// stage's first configure() (its algorithm object), then its setup() (advertise(), then
/// input() or pairedInputs()) under the connect lock. The inputs are subscribed when the first subscriber of any
/// output connects and unsubscribed when the last one leaves.
///
/// Threading: the reconfigure server only stores a new Config; the next frame hands it to
/// configure() before its work. The stage's algorithm object is therefore only touched by
/// frames, which the nodelet's single-threaded callback queue delivers one at a time.
template <class Config>
class StageNodelet : public nodelet::Nodelet
{
public:
  ~StageNodelet() override
  {
    std::lock_guard<std::mutex> lock(connect_mutex_);
    stop();
  }

protected:
  /// Advertise the outputs with advertise(), then name the inputs with input() or
  /// pairedInputs(). A file the stage cannot start without throws (std::exception): the stage
  /// then does not run.
  virtual void setup() = 0;
  /// Build the stage's algorithm object from `config`: once before setup() (a throw there
  /// stops the stage), then before the first frame after each reconfigure (a throw
  /// there keeps the previous parameters: configure() must then leave the stage unchanged).
  virtual void configure(const Config& config) = 0;
  /// The stage's private parameters that are not in its Config (frames, files...).
  virtual std::vector<std::string> ownParameters() const { return {}; }

  /// ~topic, counted as an output: while it has a subscriber, the inputs are subscribed.
  template <class M>
  ros::Publisher advertise(const std::string& topic, uint32_t queue_size = 1)
  {
    const ros::SubscriberStatusCallback changed = [this](const ros::SingleSubscriberPublisher&) { connectionChanged(); };
    publishers_.push_back(pnh_.advertise<M>(topic, queue_size, changed, changed));
    return publishers_.back();
  }

  /// One input, ~topic.
  template <class M, class Stage>
  void input(const std::string& topic, void (Stage::*callback)(const boost::shared_ptr<const M>&))
  {
    subscribe_ = [this, topic, callback] {
      single_ = pnh_.subscribe<M>(topic, queue_size_, boost::bind(callback, static_cast<Stage*>(this), boost::placeholders::_1));
    };
    unsubscribe_ = [this] { single_.shutdown(); };
  }

  /// Two inputs, ~topic1 and ~topic2, paired by exact stamp (both come from one camera frame).
  template <class M1, class M2, class Stage>
  void pairedInputs(const std::string& topic1, const std::string& topic2,
                    void (Stage::*callback)(const boost::shared_ptr<const M1>&, const boost::shared_ptr<const M2>&))
  {
    using Policy = message_filters::sync_policies::ExactTime<M1, M2>;
    auto sub1 = std::make_shared<message_filters::Subscriber<M1>>();  // subscribed by connectionChanged()
    auto sub2 = std::make_shared<message_filters::Subscriber<M2>>();
    Policy policy(queue_size_);
    policy.setReset(true);  // a bag that loops sends the clock back: start pairing afresh, do not stall
    auto sync = std::make_shared<message_filters::Synchronizer<Policy>>(static_cast<const Policy&>(policy), *sub1, *sub2);
    sync->registerCallback(boost::bind(callback, static_cast<Stage*>(this), boost::placeholders::_1, boost::placeholders::_2));
    subscribe_ = [this, s1 = sub1.get(), s2 = sub2.get(), topic1, topic2] {
      s1->subscribe(pnh_, topic1, queue_size_);
      s2->subscribe(pnh_, topic2, queue_size_);
    };
    unsubscribe_ = [s1 = sub1.get(), s2 = sub2.get()] {
      s1->unsubscribe();
      s2->unsubscribe();
    };
    filter_subscribers_ = { sub1, sub2 };
    sync_ = sync;
  }

  /// Runs one frame's work, timed for /diagnostics, after configure() with a Config that
  /// arrived since the last frame. Bad input (an exception: InputError, tf failures...) drops
  /// the frame with a throttled error; the nodelet keeps running. Work may return a
  /// std::string: non-empty, the frame went out but part of its input was dropped for that reason.
  template <class Work>
  void frame(Work&& work)
  {
    applyNewConfig();
    const auto start = std::chrono::steady_clock::now();
    std::string partly_dropped;
    try
    {
      if constexpr (std::is_void_v<std::invoke_result_t<Work&>>)
        work();
      else
        partly_dropped = work();
    }
    catch (const std::exception& e)
    {
      health_->rejected(e.what());
      return;
    }
    recordDuration(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (partly_dropped.empty())
      health_->accepted();
    else
      health_->rejected(partly_dropped);
  }

  int queueSize() const { return queue_size_; }

  ros::NodeHandle nh_, pnh_;

private:
  void onInit() final
  {
    nh_ = getNodeHandle();
    pnh_ = getPrivateNodeHandle();
    // A bad site file stops the stage here, before dynamic_reconfigure would hide the problem.
    const std::string problem = checkParameters();
    if (!problem.empty())
    {
      NODELET_FATAL("%s: not started: %s", getName().c_str(), problem.c_str());
      return;
    }
    pnh_.param("queue_size", queue_size_, 5);

    server_ = std::make_shared<dynamic_reconfigure::Server<Config>>(config_mutex_, pnh_);
    server_->setCallback([this](Config& config, uint32_t /*level*/) {
      boost::recursive_mutex::scoped_lock lock(config_mutex_);
      new_config_ = config;
    });
    health_ = std::make_unique<InputHealth>(nh_, pnh_, getName(), "input",
                                            [this](InputHealth::Status& status) { addTimings(status); });

    // Connection callbacks wait here until the outputs and inputs are all known.
    std::lock_guard<std::mutex> lock(connect_mutex_);
    try
    {
      if (const std::optional<Config> config = takeNewConfig())
        configure(*config);
      setup();
      if (!subscribe_)
        throw std::logic_error("setup() named no input");
      started_ = true;
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("%s: not started: %s", getName().c_str(), e.what());
      stop();
    }
  }

  /// The first problem of the private parameters (parameterProblem), "" when there is none.
  std::string checkParameters() const
  {
    XmlRpc::XmlRpcValue params;
    if (!pnh_.getParam("", params))
      return "";
    std::vector<std::string> own_keys = ownParameters();
    own_keys.insert(own_keys.end(), { "queue_size", "diagnostic_period" });
    return parameterProblem<Config>(params, own_keys, pnh_.getNamespace());
  }

  /// Subscribes the inputs while any output has a subscriber (called with each connection
  /// and disconnection of an output's subscriber).
  void connectionChanged()
  {
    std::lock_guard<std::mutex> lock(connect_mutex_);
    if (!started_)
      return;
    const bool wanted = std::any_of(publishers_.begin(), publishers_.end(),
                                    [](const ros::Publisher& p) { return p.getNumSubscribers() > 0; });
    if (wanted && !subscribed_)
      subscribe_();
    else if (!wanted && subscribed_)
      unsubscribe_();
    subscribed_ = wanted;
  }

  /// Nothing left that looks like a running stage: no input, no output, no status, no
  /// reconfigure. Called with connect_mutex_ held.
  void stop()
  {
    started_ = false;
    for (ros::Publisher& p : publishers_)
      p.shutdown();  // no connection callbacks from here on
    publishers_.clear();
    sync_.reset();  // synchronizers before their subscribers
    filter_subscribers_.clear();
    single_.shutdown();
    health_.reset();
    server_.reset();
  }

  std::optional<Config> takeNewConfig()
  {
    boost::recursive_mutex::scoped_lock lock(config_mutex_);
    std::optional<Config> config;
    config.swap(new_config_);
    return config;
  }

  void applyNewConfig()
  {
    const std::optional<Config> config = takeNewConfig();
    if (!config)
      return;
    try
    {
      configure(*config);
    }
    catch (const std::exception& e)
    {
      NODELET_ERROR("%s: new parameters not applied, the previous ones kept: %s", getName().c_str(), e.what());
    }
  }

  void recordDuration(double ms)
  {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    durations_.push_back(ms);
    if (durations_.size() > 100)
      durations_.pop_front();
  }

  void addTimings(InputHealth::Status& status)
  {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    if (durations_.empty())
      return;
    const std::vector<double> durations(durations_.begin(), durations_.end());
    status.add("mean time per frame [ms] (last 100)", mean(durations));
    status.add("p95 time per frame [ms] (last 100)", percentile(durations, 0.95));
  }

  int queue_size_ = 5;
  mutable boost::recursive_mutex config_mutex_;  ///< shared with the reconfigure server
  std::optional<Config> new_config_;             ///< arrived, not yet configured
  std::shared_ptr<dynamic_reconfigure::Server<Config>> server_;

  std::mutex connect_mutex_;  ///< guards the fields below up to sync_
  bool started_ = false, subscribed_ = false;
  std::vector<ros::Publisher> publishers_;
  std::function<void()> subscribe_, unsubscribe_;
  ros::Subscriber single_;
  std::vector<std::shared_ptr<void>> filter_subscribers_;
  std::shared_ptr<void> sync_;

  std::mutex stats_mutex_;  ///< guards durations_ (frames and the diagnostics timer)
  std::deque<double> durations_;
  std::unique_ptr<InputHealth> health_;  ///< declared last: its timer reads durations_
};

}  // namespace kitchen_diagnostics
