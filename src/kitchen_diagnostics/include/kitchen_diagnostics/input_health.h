// InputHealth: what a node or nodelet tells about its input — inputs taken, inputs rejected
// and why the last one was — as one /diagnostics status, plus a throttled error per rejection.
// Shared by the perception stages, the dispatcher, the image decoder and the recogniser so
// that every bad input is reported the same way.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace kitchen_diagnostics
{
class InputHealth
{
public:
  using Status = diagnostic_updater::DiagnosticStatusWrapper;
  /// Adds the caller's own values (timings...) to the status after the input counts.
  using Details = std::function<void(Status&)>;

  /// Publishes the status "<name>: <task>" every second from a timer on `nh`. Wall-clock
  /// throttling and force_update keep both working while a looping bag sets ROS time back.
  InputHealth(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name, const std::string& task, Details details = {})
    : name_(name), details_(std::move(details)), updater_(std::make_unique<diagnostic_updater::Updater>(nh, pnh, name))
  {
    updater_->setHardwareID(name);
    updater_->add(task, this, &InputHealth::diagnose);
    timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_->force_update(); });
  }

  InputHealth(const InputHealth&) = delete;
  InputHealth& operator=(const InputHealth&) = delete;

  /// One input processed normally. Thread-safe.
  void accepted()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++accepted_;
  }

  /// One input dropped (or partly dropped) for `reason`: an error at most every 5 s, and the
  /// next status WARNs with the reason. Thread-safe.
  void rejected(const std::string& reason)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++rejected_;
    last_reason_ = reason;
    const ros::WallTime now = ros::WallTime::now();
    if (last_logged_.isZero() || now - last_logged_ >= ros::WallDuration(5.0))
    {
      ROS_ERROR("%s: %s", name_.c_str(), reason.c_str());
      last_logged_ = now;
    }
  }

private:
  void diagnose(Status& status)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (rejected_ > reported_rejected_)
        status.summaryf(Status::WARN, "%lu inputs dropped: %s", rejected_ - reported_rejected_, last_reason_.c_str());
      else if (accepted_ == 0)
        status.summary(Status::WARN, "no input yet");
      else
        status.summary(Status::OK, "ok");
      reported_rejected_ = rejected_;
      status.add("frames", accepted_);
      status.add("dropped frames", rejected_);
      status.add("last dropped frame", last_reason_.empty() ? "none" : last_reason_);
    }
    if (details_)
      details_(status);
  }

  const std::string name_;
  const Details details_;
  std::mutex mutex_;  ///< guards the counts below: inputs and the diagnostics timer may run on different threads
  unsigned long accepted_ = 0, rejected_ = 0, reported_rejected_ = 0;
  std::string last_reason_;
  ros::WallTime last_logged_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::Timer timer_;  ///< declared last: stopped first on destruction, before what it calls
};
}  // namespace kitchen_diagnostics
