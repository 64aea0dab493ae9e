// evaluate_segmentation: object-level precision and recall (point-set IoU)
// of the segmentation on a folder of labelled mOSD-format scenes.
#include "kitchen_perception/pipeline.h"
#include "kitchen_perception/pcd_file.h"
#include "kitchen_perception/segmentation_score.h"
#include "kitchen_perception/tool_util.h"
#include "cloud_overlay.h"

#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>

namespace kp = kitchen_perception;
namespace fs = std::filesystem;

namespace
{
const char* kUsage =
    "usage: evaluate_segmentation --mosd DIR [--json OUT] [--params YAML] [--iou 0.5] [--png-dir DIR]\n"
    "                             [--true-segments]\n"
    "  Segments every .pcd file of a folder of mOSD-format scenes (a uint32 label field;\n"
    "  organized or not) with no world transform and matches the objects to the labels\n"
    "  (object id = label / 10 for labels >= 20) by point-set IoU. Scenes named learnN or\n"
    "  testN are also counted in mOSD's groups. A scene NAME.pcd with a NAME.json of true\n"
    "  object centres (objects[].id, .centre; kitchen_sim make_segmentation_dataset) also\n"
    "  gets the mean distance of the matched objects' box centres from them. --true-segments:\n"
    "  each labelled object's largest connected part instead of the segmentation's objects,\n"
    "  boxed as the object stage boxes its segments (organized clouds): the segments one could\n"
    "  hope for, and the centre error of their boxes.";

/// A group of mOSD's scenes (README_mOSD.md): `set`N for N in first..last.
struct Group
{
  const char* set;
  const char* name;
  int first, last;
};
const Group kGroups[] = { { "learn", "boxes", 0, 16 },     { "learn", "stacked", 17, 24 },
                          { "learn", "occluded", 25, 32 }, { "learn", "cylinders", 33, 44 },
                          { "test", "boxes", 0, 15 },      { "test", "stacked", 16, 23 },
                          { "test", "occluded", 24, 30 },  { "test", "cylinders", 31, 42 },
                          { "test", "mixed", 43, 54 },     { "test", "complex", 55, 65 } };

using Counts = kp::SegmentationCounts;

struct Scene
{
  std::string name;  ///< file name without .pcd
  std::string set;   ///< "learn" or "test" for mOSD's names, else empty
  int number = -1;   ///< N of learnN / testN
  std::size_t width = 0, height = 0;
  Counts counts;
  std::vector<kp::ObjectMatch> objects;  ///< per labelled object
  std::array<double, kp::kStageCount> ms{};
};

/// The true object centres of a scene's sidecar `NAME.json` (kitchen_sim's
/// make_segmentation_dataset: objects[].id and .centre in the cloud's frame); none without one.
std::map<int, Eigen::Vector3f> trueCentres(const fs::path& json)
{
  std::map<int, Eigen::Vector3f> centres;
  if (!fs::exists(json))
    return centres;
  cv::FileStorage fs;
  try
  {
    fs.open(json.string(), cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
  }
  catch (const cv::Exception&)
  {
  }
  if (!fs.isOpened())
    throw std::runtime_error(json.string() + ": not valid JSON");
  for (const cv::FileNode& object : fs["objects"])
  {
    const cv::FileNode centre = object["centre"];
    if (!object["id"].isInt() || !centre.isSeq() || centre.size() != 3)
      throw std::runtime_error(json.string() + ": objects[] need an integer id and a centre of 3 numbers");
    centres[static_cast<int>(object["id"])] = Eigen::Vector3f(static_cast<float>(centre[0]), static_cast<float>(centre[1]),
                                                              static_cast<float>(centre[2]));
  }
  return centres;
}

void writeCounts(kp::tools::Json& j, const Counts& c)
{
  j.key("ground_truth").value(c.ground_truth).key("predicted").value(c.predicted);
  j.key("true_positives").value(c.matched_gt).key("precision").value(c.precision());
  j.key("recall").value(c.recall());
  j.key("mean_matched_iou").value(c.matched_gt ? c.iou_sum / c.matched_gt : 0.0);
  j.key("mean_best_iou").value(c.ground_truth ? c.best_iou_sum / c.ground_truth : 0.0);
  j.key("centred").value(c.centred).key("mean_centre_error_m").value(c.meanCentreError());
}

/// A scene named by its file: mOSD's set and number for learnN and testN.
Scene sceneNamed(const fs::path& file)
{
  Scene scene;
  scene.name = file.stem().string();
  for (const char* set : { "learn", "test" })
  {
    const std::string digits = scene.name.substr(std::min(scene.name.size(), std::string(set).size()));
    if (scene.name.rfind(set, 0) == 0 && !digits.empty() && digits.size() < 6 &&
        std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); }))
    {
      scene.set = set;
      scene.number = std::stoi(digits);
    }
  }
  return scene;
}

/// The .pcd files of a folder as scenes, mOSD's in the order of their numbers, the others by name.
std::vector<Scene> scenesIn(const fs::path& dir)
{
  if (!fs::is_directory(dir))
    throw std::runtime_error(dir.string() + ": not a folder");
  std::vector<Scene> scenes;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".pcd")
      scenes.push_back(sceneNamed(entry.path()));
  if (scenes.empty())
    throw std::runtime_error(dir.string() + ": no .pcd files");
  std::sort(scenes.begin(), scenes.end(), [](const Scene& a, const Scene& b) {
    return std::tie(a.set, a.number, a.name) < std::tie(b.set, b.number, b.name);
  });
  return scenes;
}

/// The labelled objects of a scene as point sets (object id = label / 10 >= 2).
std::vector<std::vector<int>> labelledObjects(const std::vector<uint32_t>& labels)
{
  std::map<uint32_t, std::vector<int>> objects;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] / 10 >= 2)
      objects[labels[i] / 10].push_back(static_cast<int>(i));
  std::vector<std::vector<int>> sets;
  for (auto& entry : objects)
    sets.push_back(std::move(entry.second));
  return sets;
}

/// Segments a scene (or, with `true_segments`, boxes its labelled objects)
/// and scores it; writes its overlay into `png_dir` unless empty.
void evaluateScene(const fs::path& dir, const kp::PipelineParams& params, double threshold, const std::string& png_dir,
                   bool true_segments, Scene& scene)
{
  const std::string file = scene.name + ".pcd";
  std::vector<uint32_t> labels;
  const kp::Cloud::Ptr cloud = kp::loadPcd((dir / file).string(), &labels);
  if (labels.size() != cloud->size())
    throw std::runtime_error(file + " has no label field");
  kp::Pipeline pipeline(params);
  kp::PipelineResult result = pipeline.run(cloud);
  if (true_segments && cloud->height <= 1)
    throw std::runtime_error(file + ": --true-segments needs an organized cloud");
  if (true_segments)
    result.objects = kp::ObjectSegmentation(params.object)
                         .describe(*result.clouds.cut, result.surfaces, result.world_from_camera.translation(),
                                   labelledObjects(labels));
  scene.width = cloud->width;
  scene.height = cloud->height;
  const std::map<int, Eigen::Vector3f> centres = trueCentres(dir / (scene.name + ".json"));
  scene.counts = kp::scoreSegmentation(labels, result.objects, threshold, centres, &scene.objects);
  scene.ms = result.milliseconds;
  if (!png_dir.empty())
    cv::imwrite((fs::path(png_dir) / (scene.name + ".png")).string(), kp::tools::overlayAnyCloud(*cloud, result.objects));
}

void printRow(const std::string& name, std::size_t scenes, const Counts& c)
{
  std::printf("%-14s %7zu %3d %5d %9.1f%% %6.1f%% %9.3f", name.c_str(), scenes, c.ground_truth, c.predicted,
              100 * c.precision(), 100 * c.recall(), c.ground_truth ? c.best_iou_sum / c.ground_truth : 0.0);
  if (c.centred)
    std::printf(" %9.1f mm", 1000 * c.meanCentreError());
  std::printf("\n");
}

/// Per group of kGroups with scenes here, its counts in the JSON and a row of the table on stdout.
void reportGroups(kp::tools::Json& j, const std::vector<Scene>& scenes)
{
  for (const Group& g : kGroups)
  {
    Counts c;
    std::size_t count = 0;
    for (const Scene& s : scenes)
      if (s.set == g.set && s.number >= g.first && s.number <= g.last)
      {
        c.add(s.counts);
        ++count;
      }
    if (count == 0)
      continue;
    // The learn set's groups keep their plain names; the test set's are prefixed.
    const std::string name = std::string(g.set) == "learn" ? g.name : std::string(g.set) + "_" + g.name;
    j.key(name).beginObject().key("scenes").value(count);
    writeCounts(j, c);
    j.endObject();
    printRow(name, count, c);
  }
}

/// The table on stdout and the same figures, per scene too, as JSON.
std::string report(const fs::path& dir, double threshold, const std::vector<Scene>& scenes, const Counts& total)
{
  std::ostringstream json;
  kp::tools::Json j(json);
  j.beginObject().key("dataset").value(dir.string()).key("iou_threshold").value(threshold);
  j.key("overall").beginObject();
  writeCounts(j, total);
  j.endObject().key("groups").beginObject();
  std::cout << "group           scenes  gt  pred  precision  recall  mean best IoU  centre error\n";
  reportGroups(j, scenes);
  printRow("overall", scenes.size(), total);
  j.endObject().key("scenes").beginArray();
  for (const Scene& s : scenes)
  {
    j.beginObject().key("name").value(s.name);
    j.key("width").value(s.width).key("height").value(s.height);
    writeCounts(j, s.counts);
    j.key("ms").beginObject();
    for (int k = 0; k < kp::kStageCount; ++k)
      j.key(kp::kStageNames[k]).value(s.ms[k]);
    j.endObject().key("objects").beginArray();
    for (const kp::ObjectMatch& m : s.objects)
    {
      j.beginObject().key("id").value(m.id).key("best_iou").value(m.best_iou);
      if (m.centred)
      {
        const Eigen::Vector3f& d = m.centre_offset;
        j.key("centre_offset_m").beginArray().value(d.x()).value(d.y()).value(d.z()).endArray();
      }
      j.endObject();
    }
    j.endArray().endObject();
  }
  j.endArray().endObject();
  return json.str();
}
}  // namespace

int main(int argc, char** argv)
{
  return kp::tools::runTool("evaluate_segmentation", [&] {
    const kp::tools::Args args(argc, argv, { "true-segments" });
    if (!args.has("mosd"))
    {
      std::cerr << kUsage << "\n";
      return 2;
    }
    const fs::path dir = args.get("mosd");
    const double threshold = std::stod(args.get("iou", "0.5"));
    kp::PipelineParams params = kp::PipelineParams::sensorFrame();
    if (args.has("params"))
      params.load(args.get("params"));
    const std::string png_dir = args.get("png-dir");
    if (!png_dir.empty())
      fs::create_directories(png_dir);

    std::vector<Scene> scenes = scenesIn(dir);
    Counts total;
    kp::tools::Progress progress("evaluate_segmentation", scenes.size());
    for (std::size_t k = 0; k < scenes.size(); ++k)
    {
      evaluateScene(dir, params, threshold, png_dir, args.has("true-segments"), scenes[k]);
      total.add(scenes[k].counts);
      progress.update(k + 1, scenes[k].name + " P=" + std::to_string(total.precision()).substr(0, 5) +
                                 " R=" + std::to_string(total.recall()).substr(0, 5));
    }
    progress.finish();
    const std::string json = report(dir, threshold, scenes, total);
    if (args.has("json"))
      std::ofstream(args.get("json")) << json << "\n";
    return 0;
  });
}
