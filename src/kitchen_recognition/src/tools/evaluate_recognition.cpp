// evaluate_recognition: confusion matrix (thesis Fig 14.1), per-class and
// mean per-class accuracy and time per object of a trained model on a
// held-out make_recognition_dataset directory; with --bag, on
// kitchen_perception's segments of kitchen_sim bags labelled from the
// ground truth (also counting the non-objects given an object's name, and
// timing segmentation + recognition per frame); or, with --mosd, the shape
// stage alone on the real mOSD tabletop scenes (learn0-32 boxes, 33-44
// cylinders).
#include "bag_segments.h"
#include "tool_common.h"

#include "kitchen_recognition/dataset.h"
#include "kitchen_recognition/evaluation.h"
#include "kitchen_recognition/recogniser.h"
#include "kitchen_recognition/temporal_smoothing.h"

#include <kitchen_perception/pcd_file.h>

#include <opencv2/imgcodecs.hpp>

#include <Eigen/Eigenvalues>

#include <fstream>
#include <iostream>
#include <map>
#include <set>

using namespace kitchen_recognition;
namespace kp = kitchen_perception;

namespace
{
const char* const kUsage =
    "--models MODEL_DIR --json OUT (--dataset DIR | --bag FILE... | --mosd DIR) [--png OUT.png]\n"
    "  [--min-visibility F] [--unknown-threshold T] [--temporal W] [--errors OUT.csv]\n"
    "  [--perception-params YAML] [--reference-dir DIR|none] [--min-fraction F]\n"
    "  --dataset DIR          held-out views of make_recognition_dataset\n"
    "  --bag FILE...          kitchen_sim bags: kitchen_perception's segments, labelled from the ground truth;\n"
    "                         segments in no object's box are non-objects (arm, hand), counted apart\n"
    "  --perception-params Y  kitchen_perception stage parameters (default its config/default.yaml)\n"
    "  --reference-dir DIR    <camera>.pcd ICP reference clouds (default kitchen_bringup's config/ground_truth;\n"
    "                         none = the bag's tf; true = the simulator's true camera pose, no ICP)\n"
    "  --min-fraction F       a segment is an object when this fraction of it lies in the object's box (0.5)\n"
    "  --mosd DIR             real mOSD learn scenes: evaluates the shape stage only\n"
    "  --min-visibility F     skip objects less visible than this fraction (default 0.5)\n"
    "  --unknown-threshold T  override the model's threshold\n"
    "  --temporal W           also evaluate temporal smoothing (newest-frame weight W) over the frames of\n"
    "                         each scene and camera\n"
    "  --errors OUT.csv       list the misrecognised objects (view, truth, prediction, confidences)";

void writeMatrix(cv::FileStorage& fs, const ConfusionMatrix& m)
{
  const cv::Mat rates = m.rates();
  fs << "classes" << m.classes() << "columns" << m.columns() << "confusion" << "[";
  for (int r = 0; r < rates.rows; ++r)
  {
    fs << "[:";
    for (int c = 0; c < rates.cols; ++c)
      fs << rates.at<double>(r, c);
    fs << "]";
  }
  fs << "]" << "counts" << "[";
  for (int r = 0; r < rates.rows; ++r)
  {
    fs << "[:";
    for (int c = 0; c < rates.cols; ++c)
      fs << m.count(r, c);
    fs << "]";
  }
  fs << "]" << "per_class_accuracy" << "{";
  const std::vector<double> accuracy = m.perClassAccuracy();
  for (std::size_t c = 0; c < accuracy.size(); ++c)
    if (m.total(int(c)) > 0)  // a class with no sample (not in the scene) has no accuracy
      fs << m.classes()[c] << accuracy[c];
  fs << "}" << "mean_class_accuracy" << m.meanClassAccuracy();
}

void printMatrix(const std::string& title, const ConfusionMatrix& m)
{
  std::cout << title << "\n" << m.table() << "per-class accuracy:";
  const std::vector<double> accuracy = m.perClassAccuracy();
  for (std::size_t c = 0; c < accuracy.size(); ++c)
    if (m.total(int(c)) > 0)
      std::cout << " " << m.classes()[c] << " " << cv::format("%.3f", accuracy[c]);
  std::cout << "\nmean per-class accuracy: " << cv::format("%.4f", m.meanClassAccuracy()) << "\n";
}

cv::FileStorage openJson(const std::string& path)
{
  cv::FileStorage fs(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_JSON);
  if (!fs.isOpened())
    throw std::runtime_error("cannot write " + path);
  return fs;
}

/// What --errors and --temporal ask for, set up alike for the dataset and the bag evaluation:
/// the CSV of the misses (open, with its header row, only with --errors) and the smoothing.
struct OptionalOutputs
{
  OptionalOutputs(const tools::Options& options, const std::string& csv_header) : temporal(options.has("temporal"))
  {
    if (options.has("errors"))
    {
      errors.open(options.get("errors"));
      errors << csv_header << "\n";
    }
    smoothing.weight = float(options.number("temporal", 0.5));
  }

  std::ofstream errors;
  bool temporal;
  TemporalSmoothingParams smoothing;
};

int evaluateDataset(const tools::Options& options, const Recogniser& recogniser)
{
  const float min_visibility = float(options.number("min-visibility", 0.5));
  const std::vector<DatasetView> views = readDataset(options.get("dataset"));
  ConfusionMatrix matrix(recogniser.objectLabels()), smoothed_matrix(recogniser.objectLabels());
  ConfusionMatrix shapes({ shapeName(kShapes[0]), shapeName(kShapes[1]) });
  OptionalOutputs outputs(options, "view,truth,predicted,label_confidence,p_box,p_cylinder,points,visibility");

  // Frames of one scene and camera in time order, so that smoothing sees a sequence.
  std::map<std::pair<int, std::string>, std::vector<const DatasetView*>> sequences;
  for (const auto& v : views)
    sequences[{ v.seed, v.camera }].push_back(&v);
  std::vector<double> times;
  std::size_t skipped = 0;
  for (auto& [key, frames] : sequences)
  {
    std::sort(frames.begin(), frames.end(), [](auto* a, auto* b) { return a->time < b->time; });
    TemporalSmoother smoother(outputs.smoothing);
    for (const DatasetView* view : frames)
    {
      const Cloud::Ptr cloud = loadCloud(*view);
      std::vector<Eigen::Vector3f> centroids;
      std::vector<Recognition> results;
      std::vector<std::string> truths;
      for (const auto& object : view->objects)
      {
        if (object.visibility < min_visibility)
          continue;
        const double start = tools::nowMs();
        try
        {
          const ObjectView object_view(*cloud, object.indices, view->up, Eigen::Vector3f::Zero(),
                                       recogniser.viewParams());
          results.push_back(recogniser.recognise(object_view));
          times.push_back(tools::nowMs() - start);
          centroids.push_back(object_view.centroid());
          truths.push_back(object.label);
          const Recognition& r = results.back();
          matrix.add(object.label, r.label);
          shapes.add(shapeName(recogniser.shapeOf(object.label)), shapeName(likelierShape(r.shape_probabilities)));
          if (outputs.errors.is_open() && r.label != object.label)
            outputs.errors << view->json_path << "," << object.label << "," << r.label << "," << r.label_confidence
                           << "," << r.shape_probabilities[0] << "," << r.shape_probabilities[1] << ","
                           << object_view.size() << "," << object.visibility << "\n";
        }
        catch (const InputError&)
        {
          ++skipped;  // too few points with depth: segmentation would not report it either
        }
      }
      if (!outputs.temporal)
        continue;
      const std::vector<Recognition> smoothed = smoother.update(centroids, results, recogniser);
      for (std::size_t i = 0; i < smoothed.size(); ++i)
        smoothed_matrix.add(truths[i], smoothed[i].label);
    }
  }
  const tools::Timing timing = tools::summarise(times);
  printMatrix("method " + recogniser.method() + ", " + std::to_string(timing.count) + " objects (" +
                  std::to_string(skipped) + " too small), rows true, columns predicted:",
              matrix);
  std::cout << "time per object: mean " << cv::format("%.2f", timing.mean_ms) << " ms, p95 "
            << cv::format("%.2f", timing.p95_ms) << " ms\n";
  printMatrix("shape stage alone:", shapes);
  if (outputs.temporal)
    printMatrix("with temporal smoothing (weight " + cv::format("%.2f", outputs.smoothing.weight) + "):",
                smoothed_matrix);

  cv::FileStorage fs = openJson(options.get("json"));
  fs << "models" << options.get("models") << "method" << recogniser.method() << "dataset" << options.get("dataset")
     << "objects" << int(timing.count) << "min_visibility" << min_visibility << "unknown_threshold"
     << recogniser.unknownThreshold();
  writeMatrix(fs, matrix);
  fs << "time_per_object_ms" << "{" << "mean" << timing.mean_ms << "p95" << timing.p95_ms << "}";
  fs << "shape_stage" << "{";
  writeMatrix(fs, shapes);
  fs << "}";
  if (outputs.temporal)
  {
    fs << "temporal" << "{" << "weight" << outputs.smoothing.weight;
    writeMatrix(fs, smoothed_matrix);
    fs << "}";
  }
  if (options.has("png"))
    cv::imwrite(options.get("png"), matrix.image("kitchen_recognition " + recogniser.method() + ": mean per-class " +
                                                 cv::format("%.1f %%", 100 * matrix.meanClassAccuracy())));
  return 0;
}

tools::BagSegmentsOptions bagOptions(const tools::Options& options)
{
  tools::BagSegmentsOptions b;
  b.perception_params = options.get("perception-params", "");
  b.reference_dir = options.get("reference-dir", "");
  b.labelling.min_fraction = float(options.number("min-fraction", b.labelling.min_fraction));
  return b;
}

/// Mean of the per-class accuracies of the classes with samples, leaving out `except`.
double meanWithout(const ConfusionMatrix& m, const std::string& except)
{
  const std::vector<double> accuracy = m.perClassAccuracy();
  double sum = 0;
  int n = 0;
  for (std::size_t c = 0; c < accuracy.size(); ++c)
    if (m.total(int(c)) > 0 && m.classes()[c] != except)
    {
      sum += accuracy[c];
      ++n;
    }
  return n ? sum / n : 0.0;
}

double lowestClass(const ConfusionMatrix& m)
{
  const std::vector<double> accuracy = m.perClassAccuracy();
  double lowest = 1.0;
  for (std::size_t c = 0; c < accuracy.size(); ++c)
    if (m.total(int(c)) > 0)
      lowest = std::min(lowest, accuracy[c]);
  return lowest;
}

/// Predictions for the segments that are no object (arm, hand, fragments of the room).
struct NonObjects
{
  int segments = 0;
  std::map<std::string, int> labelled;  // predicted label -> count (kUnknownLabel included)
  void add(const std::string& predicted) { ++segments, ++labelled[predicted]; }
  int falseLabels() const
  {
    int n = 0;
    for (const auto& [label, count] : labelled)
      if (label != kUnknownLabel)
        n += count;
    return n;
  }
  void print(const std::string& title) const
  {
    std::cout << title << segments << " segments, " << falseLabels() << " given an object's name:";
    for (const auto& [label, count] : labelled)
      std::cout << " " << label << " " << count;
    std::cout << "\n";
  }
  void write(cv::FileStorage& fs) const
  {
    fs << "segments" << segments << "false_labels" << falseLabels() << "false_label_rate"
       << (segments ? double(falseLabels()) / segments : 0.0) << "labelled_as" << "{";
    for (const auto& [label, count] : labelled)
      fs << label << count;
    fs << "}";
  }
};

/// One segment's raw result, for the threshold sweep.
struct Scored
{
  std::string truth, best;
  float confidence;
};

int evaluateBags(const tools::Options& options, const Recogniser& recogniser)
{
  const std::vector<std::string> bags = options.list("bag");
  const tools::BagSegmentsOptions bag_options = bagOptions(options);
  const std::vector<std::string> object_labels = recogniser.objectLabels();
  const std::set<std::string> classes(object_labels.begin(), object_labels.end());
  ConfusionMatrix matrix(recogniser.objectLabels()), smoothed_matrix(recogniser.objectLabels());
  ConfusionMatrix shapes({ shapeName(kShapes[0]), shapeName(kShapes[1]) });
  NonObjects non_objects, smoothed_non_objects;
  std::map<std::string, int> non_object_overlap;  // falsely named non-objects whose name is the object they touch
  std::vector<Scored> scored;
  OptionalOutputs outputs(options,
                          "bag,camera,time,truth,overlap,fraction,points,predicted,label_confidence,p_box,p_cylinder");
  std::map<std::string, TemporalSmoother> smoothers;  // per camera of the current bag
  std::vector<double> object_ms, recognition_ms, segmentation_ms, frame_ms, steady_frame_ms, decode_ms;
  std::size_t segments = 0, other_labels = 0, frames = 0;

  for (const std::string& bag : bags)
  {
    smoothers.clear();
    tools::forEachCameraFrame(bag, bag_options, [&](const tools::CameraFrame& frame) {
      ++frames;
      const double frame_start = tools::cpuMs();
      std::vector<Eigen::Vector3f> centroids;
      std::vector<Recognition> results;
      std::vector<std::string> truths;
      for (const tools::Segment& segment : frame.segments)
      {
        ++segments;
        const double start = tools::cpuMs();
        Recognition r;
        Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
        try
        {
          const ObjectView view(*frame.cloud, segment.indices, frame.up, frame.viewpoint, recogniser.viewParams());
          r = recogniser.recognise(view);
          centroid = view.centroid();
        }
        catch (const InputError&)
        {
          r.label = kUnknownLabel;  // as the nodelet: published as unknown
          r.probabilities.assign(recogniser.labels().size(), 0.f);
        }
        object_ms.push_back(tools::cpuMs() - start);
        const std::string& truth = segment.truth.label;
        if (truth != kBackgroundLabel && !classes.count(truth))
        {
          ++other_labels;  // an object the model does not know
          continue;
        }
        const auto best = std::max_element(r.probabilities.begin(), r.probabilities.end());
        scored.push_back({ truth, recogniser.labels()[std::size_t(best - r.probabilities.begin())], *best });
        if (truth == kBackgroundLabel)
        {
          non_objects.add(r.label);
          if (r.label != kUnknownLabel && r.label == segment.truth.overlap)
            ++non_object_overlap[r.label];
        }
        else
        {
          matrix.add(truth, r.label);
          if (r.shape_probabilities[0] + r.shape_probabilities[1] > 0)
            shapes.add(shapeName(recogniser.shapeOf(truth)), shapeName(likelierShape(r.shape_probabilities)));
        }
        if (outputs.errors.is_open() && r.label != truth)
          outputs.errors << bag << "," << frame.camera << "," << frame.time << "," << truth << ","
                         << segment.truth.overlap << "," << segment.truth.fraction << "," << segment.truth.points << ","
                         << r.label << "," << r.label_confidence << "," << r.shape_probabilities[0] << ","
                         << r.shape_probabilities[1] << "\n";
        if (centroid.allFinite() && !r.probabilities.empty() && r.shape_probabilities[0] + r.shape_probabilities[1] > 0)
        {
          centroids.push_back(centroid);
          results.push_back(r);
          truths.push_back(truth);
        }
      }
      const double recognition = tools::cpuMs() - frame_start;
      recognition_ms.push_back(recognition);
      segmentation_ms.push_back(frame.segmentation_cpu_ms);
      decode_ms.push_back(frame.decode_cpu_ms);
      frame_ms.push_back(frame.segmentation_cpu_ms + recognition);
      if (!frame.icp_frame)
        steady_frame_ms.push_back(frame.segmentation_cpu_ms + recognition);
      if (!outputs.temporal)
        return;
      auto it = smoothers.find(frame.camera);
      if (it == smoothers.end())
        it = smoothers.emplace(frame.camera, TemporalSmoother(outputs.smoothing)).first;
      const std::vector<Recognition> smoothed = it->second.update(centroids, results, recogniser);
      for (std::size_t i = 0; i < smoothed.size(); ++i)
      {
        if (truths[i] == kBackgroundLabel)
          smoothed_non_objects.add(smoothed[i].label);
        else
          smoothed_matrix.add(truths[i], smoothed[i].label);
      }
    });
  }

  const tools::Timing per_object = tools::summarise(object_ms), frame_all = tools::summarise(frame_ms),
                      frame_steady = tools::summarise(steady_frame_ms), seg = tools::summarise(segmentation_ms),
                      rec = tools::summarise(recognition_ms), decode = tools::summarise(decode_ms);
  int object_segments = 0;
  for (int c = 0; c < int(matrix.classes().size()); ++c)
    object_segments += matrix.total(c);
  printMatrix("method " + recogniser.method() + ", " + std::to_string(frames) + " camera frames of " +
                  std::to_string(bags.size()) + " bag(s), " + std::to_string(object_segments) +
                  " object segments, rows true, columns predicted:",
              matrix);
  std::cout << "mean per-class accuracy without cereals (the ten of thesis Table 14.1): "
            << cv::format("%.4f", meanWithout(matrix, "cereals")) << ", lowest class "
            << cv::format("%.4f", lowestClass(matrix)) << "\n";
  non_objects.print("non-objects (segments in no object's box): ");
  int overlap = 0;
  for (const auto& [label, count] : non_object_overlap)
    overlap += count;
  std::cout << "  of the named ones, " << overlap << " carry the name of the object they touch (arm holding it)\n";
  if (other_labels)
    std::cout << other_labels << " segments of objects the model does not know, not counted\n";
  printMatrix("shape stage alone:", shapes);
  if (outputs.temporal)
  {
    printMatrix("with temporal smoothing (weight " + cv::format("%.2f", outputs.smoothing.weight) + "):",
                smoothed_matrix);
    smoothed_non_objects.print("non-objects with temporal smoothing: ");
  }
  // What a confidence threshold would trade: object segments kept right
  // against non-objects named, on the raw best class of every segment.
  std::cout << "threshold sweep (label = best class if its probability >= t, else unknown):\n"
            << "     t  mean per-class  non-objects named\n";
  std::vector<std::pair<float, std::pair<double, int>>> sweep;
  for (float t = 0.f; t < 0.96f; t += 0.05f)
  {
    ConfusionMatrix m(object_labels);
    int named = 0;
    for (const Scored& s : scored)
    {
      const std::string label = s.confidence >= t && s.best != kBackgroundLabel ? s.best : kUnknownLabel;
      if (s.truth == kBackgroundLabel)
        named += label != kUnknownLabel;
      else
        m.add(s.truth, label);
    }
    sweep.push_back({ t, { m.meanClassAccuracy(), named } });
    std::cout << cv::format("  %.2f  %14.4f  %17d\n", t, m.meanClassAccuracy(), named);
  }
  std::cout << "time per object (view + recognition): mean " << cv::format("%.2f", per_object.mean_ms) << " ms, p95 "
            << cv::format("%.2f", per_object.p95_ms) << " ms\n"
            << "CPU time per camera frame (512x424, one core): segmentation " << cv::format("%.1f", seg.mean_ms)
            << " ms + recognition " << cv::format("%.1f", rec.mean_ms) << " ms = "
            << cv::format("%.1f", frame_all.mean_ms) << " ms (p95 " << cv::format("%.1f", frame_all.p95_ms)
            << "); after the ICP frames " << cv::format("%.1f", frame_steady.mean_ms) << " ms (p95 "
            << cv::format("%.1f", frame_steady.p95_ms) << ", " << frame_steady.count << " frames); decoding "
            << cv::format("%.1f", decode.mean_ms) << " ms\n";

  cv::FileStorage fs = openJson(options.get("json"));
  fs << "models" << options.get("models") << "method" << recogniser.method() << "bags" << bags << "camera_frames"
     << int(frames) << "segments" << int(segments) << "objects" << object_segments << "unknown_threshold"
     << recogniser.unknownThreshold() << "min_fraction" << bag_options.labelling.min_fraction;
  writeMatrix(fs, matrix);
  fs << "mean_class_accuracy_without_cereals" << meanWithout(matrix, "cereals") << "lowest_class_accuracy"
     << lowestClass(matrix);
  fs << "non_objects" << "{";
  non_objects.write(fs);
  fs << "named_as_touched_object" << overlap << "}";
  fs << "threshold_sweep" << "[";
  for (const auto& [t, v] : sweep)
    fs << "{" << "threshold" << t << "mean_class_accuracy" << v.first << "non_objects_named" << v.second << "}";
  fs << "]";
  fs << "time_per_object_ms" << "{" << "mean" << per_object.mean_ms << "p95" << per_object.p95_ms << "}";
  fs << "time_per_frame_ms" << "{" << "segmentation" << seg.mean_ms << "recognition" << rec.mean_ms << "mean"
     << frame_all.mean_ms << "p95" << frame_all.p95_ms << "after_icp_mean" << frame_steady.mean_ms << "after_icp_p95"
     << frame_steady.p95_ms << "decoding" << decode.mean_ms << "}";
  fs << "shape_stage" << "{";
  writeMatrix(fs, shapes);
  fs << "}";
  if (outputs.temporal)
  {
    fs << "temporal" << "{" << "weight" << outputs.smoothing.weight;
    writeMatrix(fs, smoothed_matrix);
    fs << "non_objects" << "{";
    smoothed_non_objects.write(fs);
    fs << "}" << "}";
  }
  if (options.has("png"))
    cv::imwrite(options.get("png"), matrix.image("kitchen_recognition " + recogniser.method() +
                                                 " on segments: mean per-class " +
                                                 cv::format("%.1f %%", 100 * matrix.meanClassAccuracy())));
  return 0;
}

/// Table plane normal of an mOSD scene (labels 1..9), pointing to the camera.
Eigen::Vector3f tableUp(const Cloud& cloud, const std::vector<std::uint32_t>& labels, const std::string& where)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (labels[i] >= 1 && labels[i] <= 9 && std::isfinite(cloud[i].z))
    {
      const Eigen::Vector3d q(cloud[i].x, cloud[i].y, cloud[i].z);
      mean += q;
      scatter += q * q.transpose();
      ++n;
    }
  if (n < 100)
    throw std::runtime_error(where + ": too few table points for an up vector");
  mean /= double(n);
  scatter = scatter / double(n) - mean * mean.transpose();
  Eigen::Vector3d normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
  if (normal.dot(-mean) < 0)
    normal = -normal;
  return normal.cast<float>();
}

int evaluateMosd(const tools::Options& options, const Recogniser& recogniser)
{
  const std::string dir = options.get("mosd");
  ConfusionMatrix matrix({ shapeName(Shape::kBox), shapeName(Shape::kCylinder) });
  std::vector<double> times;
  for (int scene = 0; scene <= 44; ++scene)
  {
    const std::string path = dir + "/learn" + std::to_string(scene) + ".pcd";
    std::vector<std::uint32_t> labels;
    const Cloud::Ptr cloud = kp::loadPcd(path, &labels);
    if (labels.size() != cloud->size())
      throw InputError(path + ": no 'label' field (the mOSD scenes label every pixel)");
    const Eigen::Vector3f up = tableUp(*cloud, labels, path);
    std::map<std::uint32_t, std::vector<int>> objects;  // object id (label / 10) -> pixels
    for (std::size_t i = 0; i < labels.size(); ++i)
      if (labels[i] >= 20)
        objects[labels[i] / 10].push_back(int(i));
    const std::string truth = shapeName(scene <= 32 ? Shape::kBox : Shape::kCylinder);
    for (const auto& [id, indices] : objects)
    {
      const double start = tools::nowMs();
      try
      {
        const Recognition r = recogniser.recognise(*cloud, indices, up);
        times.push_back(tools::nowMs() - start);
        matrix.add(truth, shapeName(likelierShape(r.shape_probabilities)));
      }
      catch (const InputError& e)
      {
        std::cerr << path << " object " << id << ": " << e.what() << "\n";
      }
    }
  }
  printMatrix("shape stage of method " + recogniser.method() + " on mOSD learn0-44 (" +
                  std::to_string(times.size()) + " objects):",
              matrix);
  cv::FileStorage fs = openJson(options.get("json"));
  fs << "models" << options.get("models") << "method" << recogniser.method() << "mosd" << dir << "objects"
     << int(times.size());
  writeMatrix(fs, matrix);
  const tools::Timing timing = tools::summarise(times);
  fs << "time_per_object_ms" << "{" << "mean" << timing.mean_ms << "p95" << timing.p95_ms << "}";
  if (options.has("png"))
    cv::imwrite(options.get("png"), matrix.image("shape stage on mOSD: " +
                                                 cv::format("%.1f %%", 100 * matrix.meanClassAccuracy())));
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  const tools::Options options(argc, argv, kUsage,
                               { "models", "json", "dataset", "mosd", "png", "min-visibility", "unknown-threshold",
                                 "temporal", "errors", "perception-params", "reference-dir", "min-fraction" },
                               {}, { "bag" });
  if (int(options.has("dataset")) + int(options.has("mosd")) + int(options.has("bag")) != 1)
    options.fail("give exactly one of --dataset, --bag and --mosd");
  options.get("json");
  cv::setNumThreads(1);  // times per object are one-core figures
  try
  {
    Recogniser recogniser = Recogniser::load(options.get("models"));
    if (options.has("unknown-threshold"))
      recogniser.setUnknownThreshold(float(options.number("unknown-threshold", 0)));
    if (options.has("bag"))
      return evaluateBags(options, recogniser);
    return options.has("mosd") ? evaluateMosd(options, recogniser) : evaluateDataset(options, recogniser);
  }
  catch (const std::exception& e)
  {
    return tools::reportFailure("evaluate_recognition", e);
  }
}
