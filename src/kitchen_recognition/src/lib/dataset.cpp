#include "kitchen_recognition/dataset.h"
#include "kitchen_recognition/recogniser.h"

#include <kitchen_perception/pcd_file.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace kitchen_recognition
{
namespace
{
cv::FileNode required(const cv::FileNode& node, const std::string& key, const std::string& where)
{
  const cv::FileNode value = node[key];
  if (value.empty())
    throw std::runtime_error(where + ": missing '" + key + "'");
  return value;
}

DatasetView readView(const std::filesystem::path& path)
{
  const std::string where = path.string();
  cv::FileStorage fs;
  try
  {
    fs.open(where, cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
  }
  catch (const cv::Exception& e)
  {
    throw std::runtime_error(where + ": not a readable JSON file: " + e.what());
  }
  if (!fs.isOpened())
    throw std::runtime_error(where + ": cannot open");
  DatasetView view;
  view.json_path = where;
  view.cloud_path = (path.parent_path() / std::string(required(fs.root(), "cloud", where))).string();
  view.seed = int(required(fs.root(), "seed", where));
  view.time = double(required(fs.root(), "time", where));
  view.camera = std::string(required(fs.root(), "camera", where));
  std::vector<float> up;
  required(fs.root(), "up", where) >> up;
  if (up.size() != 3)
    throw std::runtime_error(where + ": 'up' must have three numbers");
  view.up = Eigen::Vector3f(up[0], up[1], up[2]);
  for (const auto& entry : required(fs.root(), "objects", where))
  {
    DatasetObject object;
    object.label = std::string(required(entry, "label", where));
    object.shape = shapeFromName(required(entry, "category", where));
    // Only the reject class (captured hands) has no shape.
    if (object.shape == Shape::kUnknown && object.label != kBackgroundLabel)
      throw std::runtime_error(where + ": object '" + object.label + "' has an unknown category");
    object.visibility = float(required(entry, "visibility", where));
    required(entry, "indices", where) >> object.indices;
    view.objects.push_back(std::move(object));
  }
  return view;
}
}  // namespace

std::vector<DatasetView> readDataset(const std::string& dir)
{
  const std::filesystem::path views_dir = std::filesystem::path(dir) / "views";
  if (!std::filesystem::is_directory(views_dir))
    throw std::runtime_error(dir + " is not a recognition dataset (no views/ directory; see make_recognition_dataset)");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(views_dir))
    if (entry.path().extension() == ".json")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<DatasetView> views;
  for (const auto& file : files)
    views.push_back(readView(file));
  if (views.empty())
    throw std::runtime_error(views_dir.string() + " holds no view (*.json)");
  return views;
}

Cloud::Ptr loadCloud(const DatasetView& view)
{
  return kitchen_perception::loadPcd(view.cloud_path);
}

}  // namespace kitchen_recognition
