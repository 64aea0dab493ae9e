// evaluate_segmentation: object-level precision and recall (point-set IoU)
// of the segmentation on the labelled mOSD scenes.
#include "kitchen_perception/pipeline.h"
#include "kitchen_perception/pcd_file.h"
#include "kitchen_perception/tool_util.h"

#include <opencv2/imgcodecs.hpp>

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
    "  Segments every learnN.pcd of an mOSD folder with no world transform and matches\n"
    "  the objects to the labels (object id = label / 10 for labels >= 20) by point-set IoU.";

struct Group
{
  const char* name;
  int first, last;
};
// The mOSD learn set's categories (README_mOSD.md).
const Group kGroups[] = { { "boxes", 0, 16 }, { "stacked", 17, 24 }, { "occluded", 25, 32 }, { "cylinders", 33, 44 } };

struct Counts
{
  int ground_truth = 0, predicted = 0, matched_gt = 0, matched_pred = 0;
  double iou_sum = 0.0;
  void add(const Counts& o)
  {
    ground_truth += o.ground_truth;
    predicted += o.predicted;
    matched_gt += o.matched_gt;
    matched_pred += o.matched_pred;
    iou_sum += o.iou_sum;
  }
  double precision() const { return predicted ? static_cast<double>(matched_pred) / predicted : 1.0; }
  double recall() const { return ground_truth ? static_cast<double>(matched_gt) / ground_truth : 1.0; }
};

struct Scene
{
  int number;
  Counts counts;
  std::array<double, kp::kStageCount> ms;
};

/// Matches predictions to ground-truth objects at IoU >= threshold.
Counts score(const std::vector<uint32_t>& labels, const std::vector<kp::Object>& objects, double threshold)
{
  std::map<int, int> gt_size;  // object id -> points
  for (uint32_t l : labels)
    if (l >= 20)
      ++gt_size[static_cast<int>(l / 10)];
  Counts c;
  c.ground_truth = static_cast<int>(gt_size.size());
  c.predicted = static_cast<int>(objects.size());
  std::map<int, double> best_for_gt;
  for (const kp::Object& o : objects)
  {
    std::map<int, int> overlap;
    for (int i : o.indices)
      if (labels[i] >= 20)
        ++overlap[static_cast<int>(labels[i] / 10)];
    double best = 0.0;
    for (const auto& [id, inter] : overlap)
    {
      const double iou = static_cast<double>(inter) / (gt_size[id] + static_cast<int>(o.indices.size()) - inter);
      best = std::max(best, iou);
      best_for_gt[id] = std::max(best_for_gt[id], iou);
    }
    c.matched_pred += best >= threshold;
  }
  for (const auto& [id, iou] : best_for_gt)
    if (iou >= threshold)
    {
      ++c.matched_gt;
      c.iou_sum += iou;
    }
  return c;
}

void writeCounts(kp::tools::Json& j, const Counts& c)
{
  j.key("ground_truth").value(c.ground_truth).key("predicted").value(c.predicted);
  j.key("true_positives").value(c.matched_gt).key("precision").value(c.precision());
  j.key("recall").value(c.recall());
  j.key("mean_matched_iou").value(c.matched_gt ? c.iou_sum / c.matched_gt : 0.0);
}
}  // namespace

int main(int argc, char** argv)
{
  try
  {
    const kp::tools::Args args(argc, argv);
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
    if (args.has("png-dir"))
      fs::create_directories(args.get("png-dir"));

    std::vector<int> numbers;
    for (int n = 0; fs::exists(dir / ("learn" + std::to_string(n) + ".pcd")); ++n)
      numbers.push_back(n);
    if (numbers.empty())
      throw std::runtime_error(dir.string() + ": no learnN.pcd files");

    std::vector<Scene> scenes;
    Counts total;
    kp::tools::Progress progress("evaluate_segmentation", numbers.size());
    for (int n : numbers)
    {
      const std::string name = "learn" + std::to_string(n);
      std::vector<uint32_t> labels;
      const kp::Cloud::Ptr cloud = kp::loadPcd((dir / (name + ".pcd")).string(), &labels);
      if (labels.size() != cloud->size())
        throw std::runtime_error(name + ".pcd has no label field");
      kp::Pipeline pipeline(params);
      const kp::PipelineResult result = pipeline.run(cloud);
      Scene scene{ n, score(labels, result.objects, threshold), result.milliseconds };
      total.add(scene.counts);
      scenes.push_back(scene);
      if (args.has("png-dir"))
        cv::imwrite((fs::path(args.get("png-dir")) / (name + ".png")).string(),
                    kp::tools::overlayObjects(*cloud, result.objects));
      progress.update(scenes.size(), name + " P=" + std::to_string(total.precision()).substr(0, 5) +
                                         " R=" + std::to_string(total.recall()).substr(0, 5));
    }
    progress.finish();

    std::ostringstream json;
    kp::tools::Json j(json);
    j.beginObject().key("dataset").value(dir.string()).key("iou_threshold").value(threshold);
    j.key("overall").beginObject();
    writeCounts(j, total);
    j.endObject().key("groups").beginObject();
    std::cout << "group       scenes  gt  pred  precision  recall\n";
    for (const Group& g : kGroups)
    {
      Counts c;
      int count = 0;
      for (const Scene& s : scenes)
        if (s.number >= g.first && s.number <= g.last)
        {
          c.add(s.counts);
          ++count;
        }
      j.key(g.name).beginObject().key("scenes").value(count);
      writeCounts(j, c);
      j.endObject();
      std::printf("%-10s %7d %3d %5d %9.1f%% %6.1f%%\n", g.name, count, c.ground_truth, c.predicted,
                  100 * c.precision(), 100 * c.recall());
    }
    std::printf("%-10s %7zu %3d %5d %9.1f%% %6.1f%%\n", "overall", scenes.size(), total.ground_truth,
                total.predicted, 100 * total.precision(), 100 * total.recall());
    j.endObject().key("scenes").beginArray();
    for (const Scene& s : scenes)
    {
      j.beginObject().key("name").value("learn" + std::to_string(s.number));
      writeCounts(j, s.counts);
      j.key("ms").beginObject();
      for (int k = 0; k < kp::kStageCount; ++k)
        j.key(kp::kStageNames[k]).value(s.ms[k]);
      j.endObject().endObject();
    }
    j.endArray().endObject();
    if (args.has("json"))
      std::ofstream(args.get("json")) << json.str() << "\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "evaluate_segmentation: " << e.what() << "\n";
    return 1;
  }
}
