#include "kitchen_recognition/recogniser.h"
#include "kitchen_recognition/model_file.h"

#include <algorithm>
#include <filesystem>
#include <numeric>

namespace kitchen_recognition
{
const char* const kUnknownLabel = "unknown";
const char* const kBackgroundLabel = "background";

namespace
{
const char* const kManifest = "recogniser.yaml";
const char* const kFormat = "kitchen_recognition/recogniser 1";

int shapeIndex(Shape shape)
{
  return shape == Shape::kBox ? 0 : 1;
}

std::string classifierFile(const std::string& group)
{
  return "colour_" + group + ".yaml";
}

/// Throws ModelError unless the classifier loaded from `file` has `classes` and `dimension` features.
void requireMatch(const Classifier& c, const std::vector<std::string>& classes, int dimension, const std::string& file,
                  const std::string& manifest)
{
  if (c.classes() != classes || c.dimension() != dimension)
    throw ModelError(file + " does not match " + manifest + ": it has " + std::to_string(c.classes().size()) +
                     " classes of " + std::to_string(c.dimension()) + " features, the recogniser expects " +
                     std::to_string(classes.size()) + " of " + std::to_string(dimension) +
                     " (models of different trainings mixed?)");
}

std::unique_ptr<Classifier> makeClassifier(const std::string& kind, HistogramMetric metric, bool class_means)
{
  if (kind == "svm")
    return std::make_unique<SvmClassifier>();
  return std::make_unique<HistogramComparison>(metric, class_means);
}
}  // namespace

Recogniser Recogniser::forMethod(const std::string& method)
{
  Recogniser r;
  r.method_ = method;
  if (method == "thesis")
  {
    r.shape_features_.add(std::make_unique<NormalAngleHistogram>(10, 10, HistogramShift::kBoth));
    r.colour_features_.add(std::make_unique<HueSaturationHistogram>());
    r.colour_classifier_ = "hcomp";
    r.colour_metric_ = HistogramMetric::kIntersection;  // §14: HComp intersection for colour
    r.colour_class_means_ = true;
    r.soft_gating_ = false;
  }
  else if (method == "improved")
  {
    r.shape_features_.add(std::make_unique<NormalAngleHistogram>(9, 10, HistogramShift::kAzimuth));
    HueSaturationHistogram::Params colour;
    colour.value_bins = 2;
    colour.achromatic = true;
    r.colour_features_.add(std::make_unique<HueSaturationHistogram>(colour, Scaling::kHellinger));
    r.colour_features_.add(std::make_unique<SizeFeatures>());
    r.colour_classifier_ = "svm";
    r.soft_gating_ = true;
  }
  else
    throw std::invalid_argument("unknown recognition method '" + method + "' (known: thesis, improved)");
  return r;
}

Shape Recogniser::shapeOf(const std::string& label) const
{
  const auto it = std::find(labels_.begin(), labels_.end(), label);
  return it == labels_.end() ? Shape::kUnknown : label_shapes_[it - labels_.begin()];
}

std::vector<std::string> Recogniser::objectLabels() const
{
  std::vector<std::string> names;
  for (const auto& l : labels_)
    if (l != kBackgroundLabel)
      names.push_back(l);
  return names;
}

bool Recogniser::hasRejectClass() const
{
  return std::find(labels_.begin(), labels_.end(), kBackgroundLabel) != labels_.end();
}

void Recogniser::train(const std::vector<LabelledView>& objects)
{
  labels_.clear();
  label_shapes_.clear();
  for (const auto& o : objects)
  {
    if (o.label == kBackgroundLabel)
    {
      if (!soft_gating_)
        throw std::invalid_argument("a reject class ('" + o.label + "' samples) needs a method with soft gating");
      if (std::find(labels_.begin(), labels_.end(), o.label) == labels_.end())
      {
        labels_.push_back(o.label);
        label_shapes_.push_back(Shape::kUnknown);
      }
      continue;
    }
    if (o.shape != Shape::kBox && o.shape != Shape::kCylinder)
      throw std::invalid_argument("training object '" + o.label + "' needs the shape box or cylinder");
    const Shape known = shapeOf(o.label);
    if (known == Shape::kUnknown)
    {
      labels_.push_back(o.label);
      label_shapes_.push_back(o.shape);
    }
    else if (known != o.shape)
      throw std::invalid_argument("training objects '" + o.label + "' are both box and cylinder");
  }

  cv::Mat shape_samples, colour_samples;
  std::vector<int> shape_labels;
  for (const auto& o : objects)
  {
    colour_samples.push_back(colour_features_.compute(o.view));
    if (o.label == kBackgroundLabel)
      continue;  // no shape: the shape stage learns boxes and cylinders only
    shape_samples.push_back(shape_features_.compute(o.view));
    shape_labels.push_back(shapeIndex(o.shape));
  }
  shape_classifier_ = std::make_unique<SvmClassifier>();
  shape_classifier_->train(shape_samples, shape_labels, { shapeName(kShapes[0]), shapeName(kShapes[1]) });

  colour_classifiers_.clear();
  for (const auto& [group, members] : colourGroups())
  {
    if (members.size() < 2)
      continue;
    const std::vector<std::string> group_labels = labelsOf(members);
    cv::Mat samples;
    std::vector<int> labels;
    for (std::size_t i = 0; i < objects.size(); ++i)
    {
      const auto it = std::find(group_labels.begin(), group_labels.end(), objects[i].label);
      if (it == group_labels.end())
        continue;
      samples.push_back(colour_samples.row(int(i)));
      labels.push_back(int(it - group_labels.begin()));
    }
    auto classifier = makeClassifier(colour_classifier_, colour_metric_, colour_class_means_);
    classifier->train(samples, labels, group_labels);
    colour_classifiers_[group] = std::move(classifier);
  }
}

std::vector<std::pair<std::string, std::vector<std::size_t>>> Recogniser::colourGroups() const
{
  std::vector<std::pair<std::string, std::vector<std::size_t>>> groups;
  if (soft_gating_)
  {
    groups.emplace_back("all", std::vector<std::size_t>(labels_.size()));
    std::iota(groups.back().second.begin(), groups.back().second.end(), 0);
    return groups;
  }
  for (Shape shape : kShapes)
  {
    groups.emplace_back(shapeName(shape), std::vector<std::size_t>());
    for (std::size_t l = 0; l < labels_.size(); ++l)
      if (label_shapes_[l] == shape)
        groups.back().second.push_back(l);
  }
  return groups;
}

Recognition Recogniser::recognise(const ObjectView& view) const
{
  if (!trained())
    throw ModelError("the recogniser has no model: train or load one first");
  const std::vector<float> shape_p = shape_classifier_->probabilities(shape_features_.compute(view));
  const std::array<float, 2> shape_probabilities = { shape_p[0], shape_p[1] };
  const Shape best_shape = likelierShape(shape_probabilities);
  const cv::Mat colour = colour_features_.compute(view);

  std::vector<float> probabilities(labels_.size(), 0.f);
  double total = 0;
  for (const auto& [group, members] : colourGroups())
  {
    if (!soft_gating_ && group != shapeName(best_shape))
      continue;
    const auto classifier = colour_classifiers_.find(group);
    const std::vector<float> conditional =
        classifier == colour_classifiers_.end() ? std::vector<float>{ 1.f } : classifier->second->probabilities(colour);
    for (std::size_t k = 0; k < members.size(); ++k)
    {
      const std::size_t l = members[k];
      // The reject class has no shape: its colour and size score stands alone.
      const float shape_weight = !soft_gating_ || label_shapes_[l] == Shape::kUnknown ?
                                     1.f :
                                     shape_probabilities[shapeIndex(label_shapes_[l])];
      probabilities[l] = conditional[k] * shape_weight;
      total += probabilities[l];
    }
  }
  // Soft gating: the product of the two stages, renormalised over the labels.
  for (auto& p : probabilities)
    p = total > 0 ? float(p / total) : 0.f;
  return decide(probabilities, shape_probabilities);
}

Recognition Recogniser::recognise(const Cloud& cloud, const std::vector<int>& indices, const Eigen::Vector3f& up,
                                  const Eigen::Vector3f& viewpoint) const
{
  return recognise(ObjectView(cloud, indices, up, viewpoint, view_params_));
}

Recognition Recogniser::decide(const std::vector<float>& probabilities,
                               const std::array<float, 2>& shape_probabilities) const
{
  if (probabilities.size() != labels_.size() || labels_.empty())
    throw std::invalid_argument("Recogniser::decide: " + std::to_string(probabilities.size()) +
                                " probabilities for " + std::to_string(labels_.size()) + " labels");
  Recognition r;
  r.probabilities = probabilities;
  r.shape_probabilities = shape_probabilities;
  const std::size_t best = std::max_element(probabilities.begin(), probabilities.end()) - probabilities.begin();
  r.label_confidence = probabilities[best];
  if (r.label_confidence >= unknown_threshold_ && labels_[best] != kBackgroundLabel)
  {
    r.label = labels_[best];
    r.shape = label_shapes_[best];
  }
  else
  {
    r.label = kUnknownLabel;
    r.shape = likelierShape(shape_probabilities);
  }
  r.shape_confidence = shape_probabilities[shapeIndex(r.shape)];
  return r;
}

void Recogniser::save(const std::string& dir) const
{
  if (!trained())
    throw ModelError("cannot save an untrained recogniser to " + dir);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw ModelError("cannot create model directory " + dir + ": " + error.message());
  const std::string manifest = dir + "/" + kManifest;
  cv::FileStorage fs = model_file::open(manifest, cv::FileStorage::WRITE);
  std::vector<std::string> shapes;
  for (Shape s : label_shapes_)
    shapes.push_back(shapeName(s));
  fs << "format" << kFormat << "method" << method_ << "soft_gating" << int(soft_gating_) << "unknown_threshold"
     << unknown_threshold_ << "min_points"
     << view_params_.min_points << "min_grid_neighbours" << view_params_.min_grid_neighbours
     << "neighbour_radius" << view_params_.neighbour_radius << "labels" << labels_ << "shapes" << shapes << "colour_classifier"
     << "{" << "type" << colour_classifier_ << "metric" << metricName(colour_metric_) << "class_means"
     << int(colour_class_means_) << "}";
  shape_features_.write(fs, "shape_features");
  colour_features_.write(fs, "colour_features");
  fs.release();
  shape_classifier_->save(dir + "/shape.yaml");
  // Colour models of an earlier training with the other gating would look like part of this model.
  for (const char* group : { "all", "box", "cylinder" })
    std::filesystem::remove(dir + "/" + classifierFile(group), error);
  for (const auto& [group, classifier] : colour_classifiers_)
    classifier->save(dir + "/" + classifierFile(group));
}

Recogniser Recogniser::load(const std::string& dir)
{
  const std::string manifest = dir + "/" + kManifest;
  if (!std::filesystem::is_regular_file(manifest))
    throw ModelError("no recogniser model in " + dir + " (" + kManifest + " is missing)");
  const cv::FileStorage fs = model_file::open(manifest, cv::FileStorage::READ);
  if (std::string(fs["format"]) != kFormat)
    throw ModelError(manifest + " is not a " + kFormat + " file");
  Recogniser r;
  r.readManifest(fs.root(), manifest);
  r.loadClassifiers(dir, manifest);
  return r;
}

void Recogniser::readManifest(const cv::FileNode& root, const std::string& manifest)
{
  model_file::checkKeys(root, { "format", "method", "soft_gating", "unknown_threshold", "min_points",
                                "min_grid_neighbours", "neighbour_radius", "labels", "shapes", "colour_classifier",
                                "shape_features", "colour_features" }, manifest);
  method_ = model_file::readString(root, "method", manifest);
  soft_gating_ = model_file::readInt(root, "soft_gating", manifest) != 0;
  unknown_threshold_ = float(model_file::readReal(root, "unknown_threshold", manifest));
  view_params_.min_points = model_file::readInt(root, "min_points", manifest);
  view_params_.min_grid_neighbours = model_file::readInt(root, "min_grid_neighbours", manifest);
  view_params_.neighbour_radius = model_file::readReal(root, "neighbour_radius", manifest);
  const std::string metric = readColourClassifier(root["colour_classifier"], manifest + ": colour_classifier");
  readLabels(root, manifest);
  try
  {
    colour_metric_ = metricFromName(metric);
    shape_features_ = FeatureSet::read(root["shape_features"]);
    colour_features_ = FeatureSet::read(root["colour_features"]);
  }
  catch (const std::exception& e)  // ModelError, or invalid_argument for the metric
  {
    throw ModelError(manifest + ": " + e.what());
  }
}

std::string Recogniser::readColourClassifier(const cv::FileNode& colour, const std::string& where)
{
  model_file::checkKeys(colour, { "type", "metric", "class_means" }, where);
  colour_classifier_ = model_file::readString(colour, "type", where);
  colour_class_means_ = model_file::readInt(colour, "class_means", where) != 0;
  if (colour_classifier_ != "svm" && colour_classifier_ != "hcomp")
    throw ModelError(where + ": type must be svm or hcomp");
  return model_file::readString(colour, "metric", where);
}

void Recogniser::readLabels(const cv::FileNode& root, const std::string& manifest)
{
  labels_ = model_file::readNames(root, "labels", manifest);
  const std::vector<std::string> shapes = model_file::readNames(root, "shapes", manifest);
  if (labels_.size() < 2 || shapes.size() != labels_.size())
    throw ModelError(manifest + ": needs two or more labels, each with a shape");
  label_shapes_.clear();
  for (std::size_t i = 0; i < shapes.size(); ++i)
  {
    label_shapes_.push_back(shapeFromName(shapes[i]));
    if (label_shapes_.back() == Shape::kUnknown && (labels_[i] != kBackgroundLabel || !soft_gating_))
      throw ModelError(manifest + ": unknown shape '" + shapes[i] + "' (known: box, cylinder)");
  }
}

void Recogniser::loadClassifiers(const std::string& dir, const std::string& manifest)
{
  const std::string shape_file = dir + "/shape.yaml";
  shape_classifier_ = Classifier::load(shape_file);
  requireMatch(*shape_classifier_, { shapeName(kShapes[0]), shapeName(kShapes[1]) }, shape_features_.size(),
               shape_file, manifest);
  for (const auto& [group, members] : colourGroups())
  {
    if (members.size() < 2)
      continue;
    const std::string file = dir + "/" + classifierFile(group);
    auto classifier = Classifier::load(file);
    requireMatch(*classifier, labelsOf(members), colour_features_.size(), file, manifest);
    colour_classifiers_[group] = std::move(classifier);
  }
}

std::vector<std::string> Recogniser::labelsOf(const std::vector<std::size_t>& members) const
{
  std::vector<std::string> names;
  for (std::size_t l : members)
    names.push_back(labels_[l]);
  return names;
}

}  // namespace kitchen_recognition
