#include "kitchen_recognition/captured_view.h"

#include <pcl/io/pcd_io.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace kitchen_recognition
{
namespace fs = std::filesystem;

CapturedView cropView(const Cloud& cloud, const std::vector<int>& indices, const Eigen::Isometry3f& camera_from_cloud,
                      const Eigen::Vector3f& up_in_cloud, int border)
{
  if (!cloud.isOrganized() || cloud.empty())
    throw InputError("cropView: the cloud is not organized");
  if (indices.empty())
    throw InputError("cropView: no pixels");
  const int width = int(cloud.width), height = int(cloud.height);
  int u0 = width, u1 = -1, v0 = height, v1 = -1;
  for (int i : indices)
  {
    if (i < 0 || i >= width * height)
      throw InputError("cropView: pixel index " + std::to_string(i) + " outside the cloud");
    u0 = std::min(u0, i % width), u1 = std::max(u1, i % width);
    v0 = std::min(v0, i / width), v1 = std::max(v1, i / width);
  }
  u0 = std::max(0, u0 - border), v0 = std::max(0, v0 - border);
  u1 = std::min(width - 1, u1 + border), v1 = std::min(height - 1, v1 + border);

  CapturedView view;
  view.cloud.reset(new Cloud(std::uint32_t(u1 - u0 + 1), std::uint32_t(v1 - v0 + 1)));
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u)
    {
      PointT p = cloud(u, v);
      if (std::isfinite(p.z))
        p.getVector3fMap() = camera_from_cloud * p.getVector3fMap();
      (*view.cloud)(u - u0, v - v0) = p;
    }
  view.cloud->is_dense = false;
  for (int i : indices)
    view.indices.push_back((i / width - v0) * int(view.cloud->width) + (i % width - u0));
  view.up = (camera_from_cloud.linear() * up_in_cloud).normalized();
  return view;
}

CapturedView capturedView(const DatasetView& view, const DatasetObject& object, const Cloud& cloud)
{
  CapturedView captured = cropView(cloud, object.indices, Eigen::Isometry3f::Identity(), view.up);
  captured.label = object.label;
  captured.shape = object.shape;
  captured.camera = view.camera;
  captured.time = view.time;
  return captured;
}

void requireNewDirectory(const std::string& dir)
{
  if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir)))
    throw std::runtime_error(dir + ": exists and is not empty (nothing overwritten)");
}

void writeCapturedViews(const std::string& dir, const std::vector<CapturedView>& views)
{
  requireNewDirectory(dir);
  const fs::path views_dir = fs::path(dir) / "views";
  fs::create_directories(views_dir);
  std::map<std::string, int> counts;
  for (const CapturedView& view : views)
  {
    char number[16];
    std::snprintf(number, sizeof number, "_%05d", counts[view.label]++);
    const std::string stem = view.label + number;
    const fs::path cloud_path = views_dir / (stem + ".pcd"), json_path = views_dir / (stem + ".json");
    if (pcl::io::savePCDFileBinary(cloud_path.string(), *view.cloud) != 0)
      throw std::runtime_error(cloud_path.string() + ": cannot write");
    cv::FileStorage out(json_path.string(), cv::FileStorage::WRITE | cv::FileStorage::FORMAT_JSON);
    if (!out.isOpened())
      throw std::runtime_error(json_path.string() + ": cannot write");
    out << "cloud" << stem + ".pcd" << "seed" << 0 << "time" << view.time << "camera" << view.camera;
    out << "up" << std::vector<float>{ view.up.x(), view.up.y(), view.up.z() };
    out << "objects" << "[" << "{" << "label" << view.label << "category"
        << (view.shape == Shape::kUnknown ? "none" : shapeName(view.shape)) << "visibility" << 1.0
        << "indices" << view.indices << "}" << "]";
  }
}

std::vector<CapturedView> readCapturedViews(const std::vector<std::string>& dirs)
{
  std::vector<CapturedView> views;
  for (const std::string& dir : dirs)
    for (const DatasetView& view : readDataset(dir))
    {
      const Cloud::Ptr cloud = loadCloud(view);
      for (const DatasetObject& object : view.objects)
        views.push_back(capturedView(view, object, *cloud));
    }
  return views;
}

std::string trainingViewsDir(const std::string& model_dir)
{
  return (fs::path(model_dir) / "training").string();
}

void saveModel(const Recogniser& model, const std::vector<CapturedView>& training, const std::string& dir)
{
  fs::path target = fs::absolute(fs::path(dir)).lexically_normal();
  if (!target.has_filename())  // "models/mine/"
    target = target.parent_path();
  const fs::path fresh = target.string() + ".new", old = target.string() + ".old";
  fs::remove_all(fresh);
  model.save(fresh.string());
  if (!training.empty())
    writeCapturedViews(trainingViewsDir(fresh.string()), training);
  fs::remove_all(old);
  if (fs::exists(target))
    fs::rename(target, old);
  fs::rename(fresh, target);
  fs::remove_all(old);
}

float viewHeight(const CapturedView& view)
{
  std::vector<float> heights;
  for (int i : view.indices)
  {
    const PointT& p = view.cloud->points[std::size_t(i)];
    if (std::isfinite(p.z))
      heights.push_back(view.up.dot(p.getVector3fMap()));
  }
  if (heights.size() < 2)
    return 0.f;
  std::sort(heights.begin(), heights.end());
  const auto at = [&](double q) { return heights[std::size_t(q * double(heights.size() - 1))]; };
  return at(0.98) - at(0.02);
}

}  // namespace kitchen_recognition
