// bench_segmentation: time per stage of one camera's pipeline per frame on
// one core, next to the thesis's Table 14.2. See kUsage.
#include "kitchen_perception/pipeline.h"
#include "kitchen_perception/synthetic_scene.h"
#include "kitchen_perception/pcd_file.h"
#include "kitchen_perception/tool_util.h"

#include <kitchen_diagnostics/statistics.h>

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>

namespace kp = kitchen_perception;
namespace fs = std::filesystem;

namespace
{
const char* kUsage =
    "usage: bench_segmentation [--json OUT] [--mosd DIR [--full]] [--frames N] [--params YAML] [--unorganized]\n"
    "  Times calibration (kept transform + crop + voxel grid), plane, surface and object\n"
    "  segmentation per frame on one core: synthetic 512x424 tabletop scenes by default,\n"
    "  or every .pcd file of DIR (mOSD's or any others; a world frame on its dominant plane),\n"
    "  organized ones cropped to their central 512x424 pixels unless --full, unorganized ones\n"
    "  as they are; --unorganized: each frame's finite points only, as an unorganized cloud\n"
    "  (the pose still known).";

// Thesis Table 14.2, average time per step (ms).
const double kThesisMs[kp::kStageCount] = { 253, 256, 264, 368 };

struct Frame
{
  kp::Cloud::Ptr camera_cloud;
  Eigen::Isometry3f world_from_camera;
};

/// Synthetic tabletop frames: four boxes (two touching) and two cylinders.
std::vector<Frame> syntheticFrames()
{
  kp::SyntheticScene scene;
  const float top = scene.tableTop();
  scene.boxes = { { { -0.25f, 0.05f, top + 0.12f }, { 0.19f, 0.07f, 0.24f }, 0.3f, 200, 40, 40 },
                  { { 0.0f, -0.15f, top + 0.05f }, { 0.1f, 0.1f, 0.1f }, -0.2f, 40, 160, 40 },
                  { { 0.095f, -0.12f, top + 0.06f }, { 0.1f, 0.08f, 0.12f }, -0.2f, 220, 200, 40 },
                  { { 0.3f, 0.2f, top + 0.04f }, { 0.2f, 0.15f, 0.08f }, 0.5f, 60, 60, 200 } };
  scene.cylinders = { { { -0.05f, 0.2f, top }, 0.04f, 0.1f }, { { 0.35f, -0.2f, top }, 0.035f, 0.2f } };
  std::vector<Frame> frames;
  for (unsigned seed = 1; seed <= 10; ++seed)
  {
    const kp::SyntheticCamera camera =
        kp::SyntheticCamera::lookingAt(Eigen::Vector3f(-1.1f + 0.02f * seed, -0.6f, 1.55f), Eigen::Vector3f(0, 0, top));
    frames.push_back({ scene.render(camera, 0.0015f, seed), camera.world_from_camera });
  }
  return frames;
}

/// The central 512x424 pixels of an organized cloud (a Kinect v2 depth frame's size).
kp::Cloud::Ptr centralCrop(const kp::Cloud& full, const std::string& path)
{
  const int width = 512, height = 424;
  const int u0 = (static_cast<int>(full.width) - width) / 2, v0 = (static_cast<int>(full.height) - height) / 2;
  if (u0 < 0 || v0 < 0)
    throw std::runtime_error(path + ": an organized cloud must be at least 512x424 to be cropped (or use --full)");
  kp::Cloud::Ptr cloud(new kp::Cloud(width, height));
  cloud->is_dense = false;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      cloud->at(u, v) = full.at(u + u0, v + v0);
  return cloud;
}

/// Every .pcd file of `dir` (mOSD scenes or any others, by name), each with a
/// world frame (z up) on its dominant plane, as the calibration would give;
/// organized clouds cropped to 512x424 unless `full`, unorganized ones as they are.
std::vector<Frame> pcdFrames(const fs::path& dir, bool full)
{
  std::vector<fs::path> paths;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".pcd")
      paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  std::vector<Frame> frames;
  kp::Pipeline finder(kp::PipelineParams::sensorFrame());
  for (const fs::path& path : paths)
  {
    kp::Cloud::Ptr cloud = kp::loadPcd(path.string());
    if (cloud->height > 1 && !full)
      cloud = centralCrop(*cloud, path.string());
    const kp::PipelineResult found = finder.run(cloud);
    if (found.planes.empty())
      continue;
    const kp::PlaneCoefficients plane = found.planes.front().coefficients;  // normal towards the camera
    Eigen::Isometry3f camera_from_world = Eigen::Isometry3f::Identity();
    camera_from_world.linear() = kp::frameWithUp(plane.head<3>());
    camera_from_world.translation() = -plane[3] * plane.head<3>();
    frames.push_back({ cloud, camera_from_world.inverse() });
  }
  return frames;
}

struct Stats
{
  double mean, p95;
};

Stats stats(const std::vector<double>& ms)
{
  return { kitchen_diagnostics::mean(ms), kitchen_diagnostics::percentile(ms, 0.95) };
}

/// The frames' finite points only, unorganized (height 1), in the same order.
std::vector<Frame> unorganized(std::vector<Frame> frames)
{
  for (Frame& frame : frames)
  {
    kp::Cloud::Ptr points(new kp::Cloud);
    for (const kp::PointT& p : frame.camera_cloud->points)
      if (kp::isFinite(p))
        points->push_back(p);
    frame.camera_cloud = points;
  }
  return frames;
}

/// A volume of interest around the table in each frame's world frame (mOSD:
/// z = 0 on the table; synthetic: the table top at 0.75 m), then --params.
kp::PipelineParams benchParams(bool mosd, const kp::tools::Args& args)
{
  kp::PipelineParams params;
  params.preprocessor.min_x = params.preprocessor.min_y = -1.0;
  params.preprocessor.max_x = params.preprocessor.max_y = 1.0;
  params.preprocessor.min_z = mosd ? -0.05 : 0.6;
  params.preprocessor.max_z = mosd ? 0.6 : 1.3;
  if (args.has("params"))
    params.load(args.get("params"));
  return params;
}

/// Wall and CPU milliseconds per stage and of all stages, one entry per timed frame.
struct Timings
{
  std::array<std::vector<double>, kp::kStageCount> ms, cpu_ms;
  std::vector<double> total, cpu_total;
  std::size_t objects = 0, points = 0;
};

/// Runs `repeats` frames (cycling through `frames`) after two warm-up frames.
Timings timeFrames(const std::vector<Frame>& frames, const kp::PipelineParams& params, int repeats)
{
  Timings t;
  kp::tools::Progress progress("bench_segmentation", static_cast<std::size_t>(repeats));
  for (int k = -2; k < repeats; ++k)
  {
    const Frame& frame = frames[static_cast<std::size_t>(k + 2) % frames.size()];
    kp::Pipeline pipeline(params);
    pipeline.registrar().setInitialTransform(frame.world_from_camera);
    const kp::PipelineResult result = pipeline.run(frame.camera_cloud);
    if (k < 0)
      continue;
    t.objects += result.objects.size();
    t.points += frame.camera_cloud->size();
    double sum = 0.0, cpu_sum = 0.0;
    for (int s = 0; s < kp::kStageCount; ++s)
    {
      t.ms[s].push_back(result.milliseconds[s]);
      t.cpu_ms[s].push_back(result.cpu_milliseconds[s]);
      sum += result.milliseconds[s];
      cpu_sum += result.cpu_milliseconds[s];
    }
    t.total.push_back(sum);
    t.cpu_total.push_back(cpu_sum);
    if (k % 10 == 9 || k + 1 == repeats)
      progress.update(static_cast<std::size_t>(k + 1), "");
  }
  progress.finish();
  return t;
}

/// The table on stdout and the same figures as JSON.
std::string report(const Timings& t, const std::string& source, const kp::Cloud& first_frame, int repeats)
{
  std::ostringstream json;
  kp::tools::Json j(json);
  j.beginObject().key("source").value(source);
  j.key("width").value(static_cast<int>(first_frame.width));
  j.key("height").value(static_cast<int>(first_frame.height));
  j.key("frames").value(repeats).key("mean_objects").value(static_cast<double>(t.objects) / repeats);
  j.key("mean_points").value(static_cast<double>(t.points) / repeats);
  std::printf("%s, %.0f points per frame on average\n", source.c_str(), static_cast<double>(t.points) / repeats);
  // Wall time is what a frame waits; CPU time is what it costs the core,
  // unaffected by other processes on a shared machine.
  const auto row = [&](const char* name, const std::vector<double>& wall, const std::vector<double>& cpu,
                       double thesis) {
    const Stats w = stats(wall), c = stats(cpu);
    j.key(name).beginObject().key("mean_ms").value(w.mean).key("p95_ms").value(w.p95);
    j.key("cpu_mean_ms").value(c.mean).key("cpu_p95_ms").value(c.p95).key("thesis_ms").value(thesis).endObject();
    std::printf("%-22s %9.2f %9.2f %9.2f %9.2f %11.0f\n", name, w.mean, w.p95, c.mean, c.p95, thesis);
  };
  std::printf("%-22s %9s %9s %9s %9s %11s\n", "stage", "mean ms", "p95 ms", "cpu mean", "cpu p95", "thesis ms");
  j.key("stages").beginObject();
  for (int s = 0; s < kp::kStageCount; ++s)
    row(kp::kStageNames[s], t.ms[s], t.cpu_ms[s], kThesisMs[s]);
  j.endObject();
  row("total", t.total, t.cpu_total, std::accumulate(std::begin(kThesisMs), std::end(kThesisMs), 0.0));
  j.endObject();
  return json.str();
}
}  // namespace

int main(int argc, char** argv)
{
  return kp::tools::runTool("bench_segmentation", [&] {
    const kp::tools::Args args(argc, argv, { "help", "unorganized", "full" });
    if (args.has("help"))
    {
      std::cerr << kUsage << "\n";
      return 0;
    }
    cv::setNumThreads(1);  // one core, as on the robot's shared machine
    const int repeats = std::stoi(args.get("frames", "200"));
    const bool mosd = args.has("mosd");
    std::vector<Frame> frames = mosd ? pcdFrames(args.get("mosd"), args.has("full")) : syntheticFrames();
    if (args.has("unorganized"))
      frames = unorganized(std::move(frames));
    if (frames.empty())
      throw std::runtime_error("no frames");
    const Timings timings = timeFrames(frames, benchParams(mosd, args), repeats);
    const std::string source = (mosd ? "mosd " + args.get("mosd") : std::string("synthetic")) +
                               (args.has("full") ? " full" : "") + (args.has("unorganized") ? " unorganized" : "");
    const std::string json = report(timings, source, *frames[0].camera_cloud, repeats);
    if (args.has("json"))
      std::ofstream(args.get("json")) << json << "\n";
    return 0;
  });
}
