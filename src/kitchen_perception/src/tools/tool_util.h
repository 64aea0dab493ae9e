// Helpers shared by the command-line tools: argument parsing,
// a small JSON writer, a progress bar and the object overlay image.
#pragma once

#include "kitchen_perception/object_segmentation.h"

#include <opencv2/core.hpp>

#include <chrono>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace kitchen_perception
{
namespace tools
{
/// `--key value` options and positional arguments; `--flag` alone maps to "".
struct Args
{
  Args(int argc, char** argv, const std::vector<std::string>& flags = {});
  bool has(const std::string& key) const { return options.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback = "") const;
  std::map<std::string, std::string> options;
  std::vector<std::string> positional;
};

/// Minimal streaming JSON writer: values, arrays and objects with commas.
class Json
{
public:
  explicit Json(std::ostream& out) : out_(out) {}
  Json& beginObject();
  Json& endObject();
  Json& beginArray();
  Json& endArray();
  Json& key(const std::string& k);
  Json& value(double v);
  Json& value(int v);
  Json& value(std::size_t v) { return value(static_cast<double>(v)); }
  Json& value(const std::string& v);
  template <class Range>
  Json& array(const Range& values)
  {
    beginArray();
    for (const auto& v : values)
      value(v);
    return endArray();
  }

private:
  void separate();
  std::ostream& out_;
  std::vector<bool> first_{ true };
  bool after_key_ = false;
};

/// A tqdm-like progress line on stderr.
class Progress
{
public:
  Progress(const std::string& what, std::size_t total);
  void update(std::size_t done, const std::string& note);
  void finish();

private:
  std::string what_;
  std::size_t total_;
  std::chrono::steady_clock::time_point start_;
};

/// The cloud's colours as a BGR image with each object tinted in its own
/// colour, its pixel bounding rectangle and its number drawn.
cv::Mat overlayObjects(const Cloud& cloud, const std::vector<Object>& objects);

}  // namespace tools
}  // namespace kitchen_perception
