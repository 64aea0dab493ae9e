#include "kitchen_perception/pipeline.h"
#include "kitchen_perception/grid_projection.h"

#include <opencv2/core.hpp>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace kitchen_perception
{
const std::array<const char*, kStageCount> kStageNames = { "calibration", "plane_segmentation",
                                                           "surface_segmentation", "object_segmentation" };

namespace
{
/// Visitor that copies the keys of one YAML map into a parameter struct.
class YamlReader
{
public:
  YamlReader(const cv::FileNode& node, const std::string& where, std::set<std::string>& used)
    : node_(node), where_(where), used_(used)
  {
  }

  template <class T>
  void operator()(const char* name, T& value)
  {
    const cv::FileNode n = node_[name];
    if (n.empty())
      return;
    used_.insert(name);
    read(n, name, value);
  }

private:
  void read(const cv::FileNode& n, const char* name, bool& value)
  {
    // Not an integer: rosparam would load `crop: 5` as an int, which the nodelets refuse.
    if (n.isString() && (n.string() == "true" || n.string() == "false"))
      value = n.string() == "true";
    else
      fail(name, "true or false");
  }
  void read(const cv::FileNode& n, const char* name, int& value)
  {
    if (!n.isInt())
      fail(name, "an integer");
    value = static_cast<int>(n);
  }
  void read(const cv::FileNode& n, const char* name, double& value)
  {
    if ((!n.isInt() && !n.isReal()) || !std::isfinite(static_cast<double>(n)))
      fail(name, "a finite number");
    value = static_cast<double>(n);
  }
  [[noreturn]] void fail(const char* name, const char* what) const
  {
    throw std::runtime_error(where_ + ": " + name + " must be " + what);
  }

  cv::FileNode node_;
  std::string where_;
  std::set<std::string>& used_;
};

template <class... Params>
void readSection(const cv::FileNode& root, const std::string& path, const char* section, Params&... params)
{
  const cv::FileNode node = root[section];
  if (node.empty())
    return;
  if (!node.isMap())
    throw std::runtime_error(path + ": " + section + " must be a map");
  const std::string where = path + ": " + section;
  std::set<std::string> used, seen;
  (params.visit(YamlReader(node, where, used)), ...);
  for (const std::string& key : node.keys())
  {
    if (!used.count(key))
      throw std::runtime_error(where + ": unknown parameter " + key);
    if (!seen.insert(key).second)
      throw std::runtime_error(where + ": " + key + " given twice");
  }
}

/// Wall and CPU time of one stage.
class StageTimer
{
public:
  StageTimer() : wall_(std::chrono::steady_clock::now()), cpu_(std::clock()) {}
  void stop(PipelineResult& result, Stage stage) const
  {
    result.milliseconds[stage] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_).count();
    result.cpu_milliseconds[stage] = 1000.0 * static_cast<double>(std::clock() - cpu_) / CLOCKS_PER_SEC;
  }

private:
  std::chrono::steady_clock::time_point wall_;
  std::clock_t cpu_;
};
}  // namespace

PipelineParams PipelineParams::sensorFrame()
{
  PipelineParams params;
  params.preprocessor.crop = false;
  params.plane.up_x = params.plane.up_y = params.plane.up_z = 0.0;
  return params;
}

void PipelineParams::load(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
    throw std::runtime_error(path + ": cannot read the file");
  // OpenCV's YAML reader wants its own directive line; plain YAML files have none.
  std::stringstream text;
  text << "%YAML:1.0\n" << file.rdbuf();
  cv::FileStorage fs;
  try
  {
    fs.open(text.str(), cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  }
  catch (const cv::Exception& e)
  {
    throw std::runtime_error(path + ": not valid YAML");
  }
  const cv::FileNode root = fs.root();
  if (!root.isMap())
    throw std::runtime_error(path + ": expected a map of nodelet sections");
  static const std::set<std::string> sections = { "calibration", "plane_segmentation", "surface_segmentation",
                                                  "object_segmentation" };
  std::set<std::string> seen;
  for (const std::string& key : root.keys())
  {
    if (!sections.count(key))
      throw std::runtime_error(path + ": unknown section " + key);
    if (!seen.insert(key).second)
      throw std::runtime_error(path + ": section " + key + " given twice");
  }
  readSection(root, path, "calibration", registrar, preprocessor);
  readSection(root, path, "plane_segmentation", plane);
  readSection(root, path, "surface_segmentation", surface);
  readSection(root, path, "object_segmentation", object);
}

Eigen::Isometry3f Pipeline::sensorPose(const Cloud& camera_cloud, const PipelineResult& result) const
{
  if (camera_cloud.height > 1 || !result.world_from_camera.matrix().isIdentity())
    return result.world_from_camera;
  // An unorganized cloud of unknown pose: with an up axis it is in a world
  // frame, without one it may be in its sensor's.
  const Eigen::Vector3f up(up_axis_.x(), up_axis_.y(), up_axis_.z());
  const Eigen::Vector3f viewpoint =
      up.isZero() ? viewpointOf(*result.clouds.cut) : viewpointAbove(*result.clouds.cut, up);
  return Eigen::Isometry3f(Eigen::Translation3f(viewpoint));
}

Pipeline::Pipeline(const PipelineParams& params)
  : registrar_(params.registrar)
  , preprocessor_(params.preprocessor)
  , plane_(params.plane)
  , surface_(params.surface)
  , object_(params.object)
  , up_axis_(static_cast<float>(params.plane.up_x), static_cast<float>(params.plane.up_y),
             static_cast<float>(params.plane.up_z))
{
}

PipelineResult Pipeline::run(const Cloud::ConstPtr& camera_cloud)
{
  PipelineResult result;
  const StageTimer calibration;
  result.world_from_camera = registrar_.registerCloud(*camera_cloud);
  result.clouds = preprocessor_.process(camera_cloud, result.world_from_camera);
  const Eigen::Isometry3f sensor_pose = sensorPose(*camera_cloud, result);
  const Eigen::Vector3f viewpoint = sensor_pose.translation();
  calibration.stop(result, kCalibration);

  const StageTimer planes;
  result.planes = plane_.segment(result.clouds.subsampled, viewpoint);
  planes.stop(result, kPlaneSegmentation);

  const StageTimer surfaces;
  std::vector<PlaneCoefficients> coefficients;
  for (const Plane& p : result.planes)
    coefficients.push_back(p.coefficients);
  result.surfaces = surface_.segment(result.clouds.subsampled, coefficients);
  surfaces.stop(result, kSurfaceSegmentation);

  const StageTimer objects;
  result.objects = object_.segment(*result.clouds.cut, result.surfaces, sensor_pose);
  objects.stop(result, kObjectSegmentation);
  return result;
}

}  // namespace kitchen_perception
