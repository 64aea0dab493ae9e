// Helpers shared by the command-line tools of kitchen_perception and the
// packages after it (exported as the kitchen_perception_tools library):
// argument parsing, a small JSON writer, a progress bar and the object
// overlay image.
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
  /// Accepts any option; throws std::runtime_error for an option without its value.
  Args(int argc, char** argv, const std::vector<std::string>& flags = {});
  /// Accepts only the options named (without "--"): `valued` take one value, `flags`
  /// none, `lists` one or more ("--bags a.bag b.bag"). An unknown option, a positional
  /// argument or a missing value fails (exit 2 with the usage); -h or --help prints
  /// "usage: <program> <usage>" and exits 0.
  Args(int argc, char** argv, const std::string& usage, const std::vector<std::string>& valued,
       const std::vector<std::string>& flags = {}, const std::vector<std::string>& lists = {});
  bool has(const std::string& key) const { return options.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback = "") const;
  /// The value of an option that must be given; fails when it is missing.
  std::string required(const std::string& key) const;
  /// The option as a number, `fallback` when not given; fails when it is not a number.
  double number(const std::string& key, double fallback) const;
  /// The values of a list option (empty when not given).
  std::vector<std::string> list(const std::string& key) const;
  /// Prints "<program>: <message>" and the usage on stderr and exits with status 2.
  [[noreturn]] void fail(const std::string& message) const;

  std::map<std::string, std::string> options;  ///< a list option maps to its first value
  std::vector<std::string> positional;

private:
  std::string program_;
  std::string usage_;
  std::map<std::string, std::vector<std::string>> lists_;
};

/// Minimal streaming JSON writer: values, arrays and objects with commas.
class Json
{
public:
  explicit Json(std::ostream& out) : out_(out) {}
  Json& beginObject() { return open('{'); }
  Json& endObject() { return close('}'); }
  Json& beginArray() { return open('['); }
  Json& endArray() { return close(']'); }
  Json& key(const std::string& k);
  /// A real number always has a decimal point or an exponent ("1.0", not "1"), so that a
  /// reader sees the same type whatever the value; non-finite values are null.
  Json& value(double v);
  Json& value(int v);
  Json& value(std::size_t v);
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
  Json& open(char bracket);
  Json& close(char bracket);
  std::ostream& out_;
  std::vector<bool> first_{ true };
  bool after_key_ = false;
};

/// Writes `text` to the file `path`; throws std::runtime_error "cannot write <path>".
void writeFile(const std::string& path, const std::string& text);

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
