// train_recogniser: trains the shape and colour models of one method on the
// labelled objects of a make_recognition_dataset directory, on
// kitchen_perception's segments of kitchen_sim bags labelled from the
// simulator's ground truth, or on capture_object's views (added to a base
// model's), and writes them.
#include "bag_segments.h"
#include "tool_common.h"

#include "kitchen_recognition/captured_view.h"
#include "kitchen_recognition/dataset.h"
#include "kitchen_recognition/recogniser.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <set>

using namespace kitchen_recognition;

namespace
{
const char* const kUsage =
    "(--dataset DIR | --bags FILE... | --captures DIR... [--base MODEL_DIR]) --out MODEL_DIR\n"
    "  [--method thesis|improved (default; with --base: its method)] [--views N]\n"
    "  [--min-visibility F] [--seed S] [--perception-params YAML] [--reference-dir DIR|none] [--min-fraction F]\n"
    "  [--background-views N]\n"
    "  --dataset DIR          views of make_recognition_dataset (the simulator's id-buffer masks)\n"
    "  --bags FILE...         kitchen_sim bags: kitchen_perception's segments, each named by the ground-truth\n"
    "                         box holding most of it; non-objects (arm, hand) are left out\n"
    "  --captures DIR...      capture_object's views (no ground truth): every view is used; the views of\n"
    "                         --name unknown (a hand alone) train the reject class\n"
    "  --base MODEL_DIR       keep the objects of this model (the views under MODEL_DIR/training) and add the\n"
    "                         captured ones\n"
    "  --views N              dataset, bags: training views per object (default 30, thesis Table 14.3)\n"
    "  --min-visibility F     dataset: skip objects less visible than this fraction (default 0.5)\n"
    "  --min-fraction F       bags: a segment is an object when this fraction of it lies in the object's box\n"
    "                         (default 0.8: no arm or neighbour in the training samples)\n"
    "  --perception-params Y  bags: kitchen_perception stage parameters (default its config/default.yaml)\n"
    "  --reference-dir DIR    bags: <camera>.pcd ICP reference clouds (default kitchen_bringup's; none = the\n"
    "                         bag's tf; true = the simulator's true camera pose, no ICP: quicker for training)\n"
    "  --background-views N   bags, improved: train a reject class from up to N non-object segments (arm, hand,\n"
    "                         the hand with what it carries: less than half of it in any object's box); a\n"
    "                         segment it wins is reported unknown (default 0: no reject class)\n"
    "  --seed S               which views are drawn (default 0)";

using Order = std::map<std::string, std::size_t>;  // label -> position: the kitchen's object ids

/// Draws up to `per_label` of each label's candidates at random.
template <class T>
std::map<std::string, std::vector<T>> draw(std::map<std::string, std::vector<T>> candidates, int per_label,
                                           unsigned seed)
{
  std::mt19937 rng(seed);
  for (auto& [label, list] : candidates)
  {
    std::shuffle(list.begin(), list.end(), rng);
    if (int(list.size()) < per_label)
      std::cerr << "train_recogniser: only " << list.size() << " views of " << label << "\n";
    if (int(list.size()) > per_label)
      list.resize(std::size_t(per_label));
  }
  return candidates;
}

std::size_t fromDataset(const tools::Args& args, const Recogniser& recogniser, int views_per_object,
                        std::vector<LabelledView>& objects, std::size_t& skipped, Order& order,
                        std::vector<CapturedView>& training)
{
  const float min_visibility = float(args.number("min-visibility", 0.5));
  const std::vector<DatasetView> views = readDataset(args.required("dataset"));
  // Draw the training objects of each label at random among the dataset's views.
  std::map<std::string, std::vector<std::pair<std::size_t, std::size_t>>> candidates;
  for (std::size_t v = 0; v < views.size(); ++v)
    for (std::size_t o = 0; o < views[v].objects.size(); ++o)
    {
      const DatasetObject& object = views[v].objects[o];
      order.emplace(object.label, order.size());
      if (object.visibility >= min_visibility)
        candidates[object.label].emplace_back(v, o);
    }
  std::map<std::size_t, std::vector<std::size_t>> chosen;  // view -> objects
  for (const auto& [label, list] : draw(candidates, views_per_object, unsigned(args.number("seed", 0))))
    for (const auto& [v, o] : list)
      chosen[v].push_back(o);
  for (const auto& [v, object_indices] : chosen)
  {
    const Cloud::Ptr cloud = loadCloud(views[v]);
    for (std::size_t o : object_indices)
    {
      const DatasetObject& object = views[v].objects[o];
      try
      {
        objects.push_back({ ObjectView(*cloud, object.indices, views[v].up, Eigen::Vector3f::Zero(),
                                       recogniser.viewParams()),
                            object.label, object.shape });
        training.push_back(capturedView(views[v], object, *cloud));
      }
      catch (const InputError&)
      {
        ++skipped;
      }
    }
  }
  return candidates.size();
}

/// Captured views and the base model's training views, each used once.
std::size_t fromCaptures(const tools::Args& args, const Recogniser& recogniser, std::vector<LabelledView>& objects,
                         std::size_t& skipped, Order& order, std::vector<CapturedView>& training)
{
  std::vector<std::string> dirs = args.list("captures");
  if (args.has("base"))
    dirs.insert(dirs.begin(), trainingViewsDir(args.required("base")));
  std::set<std::string> labels;
  for (CapturedView& view : readCapturedViews(dirs))
    try
    {
      objects.push_back({ ObjectView(*view.cloud, view.indices, view.up, Eigen::Vector3f::Zero(),
                                     recogniser.viewParams()),
                          view.label, view.shape });
      order.emplace(view.label, order.size());
      labels.insert(view.label);
      training.push_back(std::move(view));
    }
    catch (const InputError&)
    {
      ++skipped;
    }
  return labels.size();
}

/// The method of --method, else of the --base model (which must load), else improved.
Recogniser untrained(const tools::Args& args)
{
  std::string method = args.get("method", "improved");
  if (args.has("base"))
  {
    const std::string base_dir = args.required("base");
    const Recogniser base = Recogniser::load(base_dir);
    if (!std::filesystem::is_directory(trainingViewsDir(base_dir)))
      throw std::runtime_error(base_dir + ": no training/ directory: the views a model was trained on "
                               "are kept only by train_recogniser --dataset or --captures");
    method = args.get("method", base.method());
  }
  return Recogniser::forMethod(method);
}

std::size_t fromBags(const tools::Args& args, const Recogniser& recogniser, int views_per_object,
                     std::vector<LabelledView>& objects, std::size_t& skipped, Order& order)
{
  // No arm or neighbour in the training samples: 80 % of a segment in its object's box.
  const tools::BagSegmentsOptions bag_options = tools::bagSegmentsOptions(args, 0.8f);
  // Views are small (the object's points only), so every candidate is kept
  // and the draw happens at the end.
  std::map<std::string, std::vector<std::shared_ptr<LabelledView>>> candidates, rejects;
  std::size_t background = 0, frames = 0;
  const int background_views = int(args.number("background-views", 0));
  for (const std::string& bag : args.list("bags"))
    tools::forEachCameraFrame(bag, bag_options, [&](const tools::CameraFrame& frame) {
      ++frames;
      for (const auto& label : frame.ground_truth_labels)
        order.emplace(label, order.size());
      for (const tools::Segment& segment : frame.segments)
      {
        // Objects: at least min_fraction in its box; non-objects: less than
        // half in any box (what evaluate_recognition counts as non-objects).
        const bool reject = segment.truth.label == kBackgroundLabel && segment.truth.fraction < 0.5f;
        if (segment.truth.label == kBackgroundLabel)
          ++background;
        if (segment.truth.label == kBackgroundLabel && !(reject && background_views > 0))
          continue;
        try
        {
          auto view = std::make_shared<LabelledView>(LabelledView{
              ObjectView(*frame.cloud, segment.indices, frame.up, frame.viewpoint, recogniser.viewParams()),
              segment.truth.label, segment.truth.shape });
          (reject ? rejects : candidates)[segment.truth.label].push_back(view);
        }
        catch (const InputError&)
        {
          ++skipped;
        }
      }
    });
  std::cout << "train_recogniser: " << frames << " camera frames, object segments:";
  for (const auto& [label, list] : candidates)
    std::cout << " " << label << " " << list.size();
  std::cout << "; " << background << " non-object segments";
  for (const auto& [label, list] : rejects)
    std::cout << ", " << list.size() << " of them for the reject class";
  std::cout << "\n";
  for (const auto& [label, list] : draw(candidates, views_per_object, unsigned(args.number("seed", 0))))
    for (const auto& view : list)
      objects.push_back(*view);
  order.emplace(kBackgroundLabel, order.size());  // the reject class last
  for (const auto& [label, list] : draw(rejects, background_views, unsigned(args.number("seed", 0))))
    for (const auto& view : list)
      objects.push_back(*view);
  return candidates.size() + rejects.size();
}
}  // namespace

int main(int argc, char** argv)
{
  const tools::Args args(argc, argv, kUsage,
                         { "dataset", "out", "method", "views", "min-visibility", "seed", "perception-params",
                           "reference-dir", "min-fraction", "background-views", "base" },
                         {}, { "bags", "captures" });
  if (int(args.has("dataset")) + int(args.has("bags")) + int(args.has("captures")) != 1)
    args.fail("give exactly one of --dataset, --bags and --captures");
  if (args.has("base") && !args.has("captures"))
    args.fail("--base goes with --captures");
  const int views_per_object = int(args.number("views", 30));
  if (views_per_object < 2)
    args.fail("--views must be at least 2");
  args.required("out");
  cv::setNumThreads(1);
  try
  {
    Recogniser recogniser = untrained(args);
    std::vector<LabelledView> objects;
    std::vector<CapturedView> training;  // kept beside the model (not for --bags)
    std::size_t skipped = 0;
    Order order;
    const std::size_t classes =
        args.has("bags")     ? fromBags(args, recogniser, views_per_object, objects, skipped, order) :
        args.has("captures") ? fromCaptures(args, recogniser, objects, skipped, order, training) :
                               fromDataset(args, recogniser, views_per_object, objects, skipped, order, training);
    std::stable_sort(objects.begin(), objects.end(),
                     [&](const LabelledView& a, const LabelledView& b) { return order[a.label] < order[b.label]; });
    std::cout << "train_recogniser: method " << recogniser.method() << ", " << objects.size() << " objects of "
              << classes << " classes (" << skipped << " too small)\n";
    const double start = tools::nowMs();
    recogniser.train(objects);
    saveModel(recogniser, training, args.required("out"));
    std::cout << "train_recogniser: trained in " << (tools::nowMs() - start) / 1000 << " s -> "
              << args.required("out") << "\n";
  }
  catch (const std::exception& e)
  {
    return tools::reportFailure("train_recogniser", e);
  }
  return 0;
}
