#include "kitchen_perception/tool_util.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace kitchen_perception
{
namespace tools
{
namespace
{
bool contains(const std::vector<std::string>& names, const std::string& name)
{
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool isOption(const char* arg)
{
  return std::string(arg).rfind("--", 0) == 0;
}
}  // namespace

Args::Args(int argc, char** argv, const std::vector<std::string>& flags) : program_(argc > 0 ? argv[0] : "tool")
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (!isOption(argv[i]))
    {
      positional.push_back(a);
      continue;
    }
    const std::string key = a.substr(2);
    if (contains(flags, key))
      options[key] = "";
    else if (i + 1 < argc)
      options[key] = argv[++i];
    else
      throw std::runtime_error("option " + a + " needs a value");
  }
}

Args::Args(int argc, char** argv, const std::string& usage, const std::vector<std::string>& valued,
           const std::vector<std::string>& flags, const std::vector<std::string>& lists)
  : program_(argc > 0 ? argv[0] : "tool"), usage_(usage)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help")
    {
      std::cout << "usage: " << program_ << " " << usage_ << "\n";
      std::exit(0);
    }
    if (!isOption(argv[i]))
      fail("unexpected argument '" + arg + "'");
    const std::string key = arg.substr(2);
    if (contains(lists, key))
    {
      std::vector<std::string>& values = lists_[key];
      while (i + 1 < argc && !isOption(argv[i + 1]))
        values.push_back(argv[++i]);
      if (values.empty())
        fail("option " + arg + " needs a value");
      options[key] = values.front();
    }
    else if (contains(flags, key))
      options[key] = "";
    else if (!contains(valued, key))
      fail("unknown option " + arg);
    else if (i + 1 >= argc)
      fail("option " + arg + " needs a value");
    else
      options[key] = argv[++i];
  }
}

std::string Args::get(const std::string& key, const std::string& fallback) const
{
  const auto it = options.find(key);
  return it == options.end() ? fallback : it->second;
}

std::string Args::required(const std::string& key) const
{
  const auto it = options.find(key);
  if (it == options.end())
    fail("option --" + key + " is required");
  return it->second;
}

double Args::number(const std::string& key, double fallback) const
{
  const auto it = options.find(key);
  if (it == options.end())
    return fallback;
  char* end = nullptr;
  const double value = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0')
    fail("option --" + key + " expects a number, got '" + it->second + "'");
  return value;
}

std::vector<std::string> Args::list(const std::string& key) const
{
  const auto it = lists_.find(key);
  return it == lists_.end() ? std::vector<std::string>() : it->second;
}

void Args::fail(const std::string& message) const
{
  std::cerr << program_ << ": " << message << "\nusage: " << program_ << " " << usage_ << "\n";
  std::exit(2);
}

void Json::separate()
{
  if (after_key_)
  {
    after_key_ = false;
    return;
  }
  if (!first_.back())
    out_ << ", ";
  first_.back() = false;
}

Json& Json::open(char bracket)
{
  separate();
  out_ << bracket;
  first_.push_back(true);
  return *this;
}

Json& Json::close(char bracket)
{
  first_.pop_back();
  out_ << bracket;
  return *this;
}

Json& Json::key(const std::string& k)
{
  separate();
  out_ << "\"" << k << "\": ";
  after_key_ = true;
  return *this;
}

Json& Json::value(double v)
{
  separate();
  if (!std::isfinite(v))
  {
    out_ << "null";
    return *this;
  }
  std::ostringstream text;
  text << std::setprecision(6) << v;
  const std::string number = text.str();
  out_ << number << (number.find_first_of(".e") == std::string::npos ? ".0" : "");
  return *this;
}

Json& Json::value(std::size_t v)
{
  separate();
  out_ << v;
  return *this;
}

Json& Json::value(int v)
{
  separate();
  out_ << v;
  return *this;
}

Json& Json::value(const std::string& v)
{
  separate();
  out_ << "\"";
  for (char c : v)
  {
    if (c == '"' || c == '\\')
      out_ << '\\';
    out_ << c;
  }
  out_ << "\"";
  return *this;
}

void writeFile(const std::string& path, const std::string& text)
{
  std::ofstream out(path);
  out << text;
  if (!out.flush())
    throw std::runtime_error("cannot write " + path);
}

Progress::Progress(const std::string& what, std::size_t total)
  : what_(what), total_(total), start_(std::chrono::steady_clock::now())
{
}

void Progress::update(std::size_t done, const std::string& note)
{
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int width = 24;
  const int filled = total_ ? static_cast<int>(width * done / total_) : width;
  std::ostringstream line;
  line << "\r" << what_ << ": " << std::setw(3) << (total_ ? 100 * done / total_ : 100) << "%|"
       << std::string(filled, '#') << std::string(width - filled, ' ') << "| " << done << "/" << total_ << " ["
       << std::fixed << std::setprecision(1) << elapsed << "s, "
       << (elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0) << "it/s] " << note;
  std::cerr << std::left << std::setw(100) << line.str() << std::flush;
}

void Progress::finish()
{
  std::cerr << "\n";
}

cv::Mat overlayObjects(const Cloud& cloud, const std::vector<Object>& objects)
{
  cv::Mat image(static_cast<int>(cloud.height), static_cast<int>(cloud.width), CV_8UC3);
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u)
    {
      const PointT& p = cloud.at(u, v);
      image.at<cv::Vec3b>(v, u) = cv::Vec3b(p.b, p.g, p.r);
    }
  for (std::size_t k = 0; k < objects.size(); ++k)
  {
    // Well-separated hues from the golden angle.
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(static_cast<int>(k * 137.508) % 180, 220, 255)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b colour = bgr.at<cv::Vec3b>(0, 0);
    int u0 = image.cols, v0 = image.rows, u1 = 0, v1 = 0;
    for (int i : objects[k].indices)
    {
      const int u = i % image.cols, v = i / image.cols;
      cv::Vec3b& px = image.at<cv::Vec3b>(v, u);
      for (int c = 0; c < 3; ++c)
        px[c] = static_cast<uchar>((px[c] + colour[c]) / 2);
      u0 = std::min(u0, u);
      v0 = std::min(v0, v);
      u1 = std::max(u1, u);
      v1 = std::max(v1, v);
    }
    cv::rectangle(image, cv::Point(u0, v0), cv::Point(u1, v1), cv::Scalar(colour), 2);
    cv::putText(image, std::to_string(k), cv::Point(u0 + 3, v0 + 18), cv::FONT_HERSHEY_SIMPLEX, 0.6,
                cv::Scalar(colour), 2);
  }
  return image;
}

}  // namespace tools
}  // namespace kitchen_perception
