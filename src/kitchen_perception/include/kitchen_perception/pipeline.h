// Pipeline: the four stages of one camera chained in one process, for the
// command-line tools (the nodelets run the same classes one per stage).
#pragma once

#include "kitchen_perception/object_segmentation.h"
#include "kitchen_perception/plane_segmentation.h"
#include "kitchen_perception/preprocessor.h"
#include "kitchen_perception/registrar.h"
#include "kitchen_perception/surface_segmentation.h"

#include <array>
#include <string>

namespace kitchen_perception
{
/// Parameters of every stage, grouped as in the nodelets' YAML files.
struct PipelineParams
{
  RegistrarParams registrar;        ///< YAML section `calibration`
  PreprocessorParams preprocessor;  ///< YAML section `calibration`
  PlaneSegmentationParams plane;    ///< YAML section `plane_segmentation`
  SurfaceSegmentationParams surface;  ///< YAML section `surface_segmentation`
  ObjectSegmentationParams object;  ///< YAML section `object_segmentation`

  /// Parameters for a cloud in a sensor frame with no world transform: no
  /// crop box, and the dominant plane's normal is "up".
  static PipelineParams sensorFrame();

  /// Overrides the fields found in a YAML file of the config/*.yaml format
  /// (one map per nodelet). Throws std::runtime_error naming the file for an
  /// unreadable file, an unknown section or key, or a value of the wrong type.
  void load(const std::string& path);
};

enum Stage
{
  kCalibration,
  kPlaneSegmentation,
  kSurfaceSegmentation,
  kObjectSegmentation,
  kStageCount
};
extern const std::array<const char*, kStageCount> kStageNames;

struct PipelineResult
{
  Eigen::Isometry3f world_from_camera = Eigen::Isometry3f::Identity();
  PreprocessedClouds clouds;
  std::vector<Plane> planes;
  std::vector<Surface> surfaces;
  std::vector<Object> objects;
  std::array<double, kStageCount> milliseconds{};      ///< wall time per stage
  std::array<double, kStageCount> cpu_milliseconds{};  ///< CPU time per stage (unaffected by other processes)
};

/// Registrar + Preprocessor, PlaneSegmentation, SurfaceSegmentation and
/// ObjectSegmentation on one camera cloud, timed per stage.
class Pipeline
{
public:
  explicit Pipeline(const PipelineParams& params);

  /// Registration: see Registrar (identity unless a ground truth or an
  /// initial transform is set).
  Registrar& registrar() { return registrar_; }

  /// Runs every stage on one camera-frame cloud. An unorganized cloud with
  /// no pose (identity) is seen from viewpointAbove the plane stage's up axis,
  /// or from viewpointOf without one (grid_projection.h). Throws InputError.
  PipelineResult run(const Cloud::ConstPtr& camera_cloud);

private:
  Eigen::Isometry3f sensorPose(const Cloud& camera_cloud, const PipelineResult& result) const;

  Registrar registrar_;
  Preprocessor preprocessor_;
  PlaneSegmentation plane_;
  SurfaceSegmentation surface_;
  ObjectSegmentation object_;
  Eigen::Vector3f up_axis_;  ///< of the plane stage; zero in a sensor frame
};

}  // namespace kitchen_perception
