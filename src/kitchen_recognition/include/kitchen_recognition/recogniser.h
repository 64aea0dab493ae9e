// Recogniser: the two-stage object classification of thesis §10.6.5 (Fig
// 10.12): a shape model (box or cylinder), then colour models: one per shape
// (thesis) or one over every class weighted by the shape (improved).
#pragma once

#include "kitchen_recognition/classifiers.h"
#include "kitchen_recognition/features.h"
#include "kitchen_recognition/object_view.h"

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kitchen_recognition
{
/// Label of an object no class is confident enough for.
extern const char* const kUnknownLabel;
/// The reject class of a model trained with non-object segments (arm, hand,
/// an object merged with the hand that carries it): a segment it wins is
/// reported as kUnknownLabel.
extern const char* const kBackgroundLabel;

/// The shape categories of stage one, in the order of shape probabilities.
constexpr std::array<Shape, 2> kShapes = { Shape::kBox, Shape::kCylinder };

/// Stage one's answer: the likelier of kShapes.
inline Shape likelierShape(const std::array<float, 2>& shape_probabilities)
{
  return kShapes[shape_probabilities[0] >= shape_probabilities[1] ? 0 : 1];
}

/// Result for one object.
struct Recognition
{
  std::string label;                        ///< a class name, or kUnknownLabel
  float label_confidence = 0.f;             ///< probability of the best class (of kBackgroundLabel when it won)
  Shape shape = Shape::kUnknown;            ///< shape group of the best class
  float shape_confidence = 0.f;             ///< stage-one probability of that shape
  std::vector<float> probabilities;         ///< per Recogniser::labels()
  std::array<float, 2> shape_probabilities{};  ///< per kShapes
};

/// An object of the training set.
struct LabelledView
{
  ObjectView view;
  std::string label;
  Shape shape;
};

/// Stage one classifies the shape from the normal-angle histogram; stage two
/// the instance from colour. The thesis gates hard: one colour model per
/// shape, and only the recognised shape's is asked, so a wrong shape makes a
/// right colour useless (pascual, §14.1). The improved method gates soft:
/// one colour-and-size model scores every class and stage one's shape
/// probabilities weigh the scores, P(label) ~ P(shape of label) x
/// P(label | colour, size), so a clear colour and size match outvotes an
/// unsure or wrong shape. Results below the unknown threshold are
/// kUnknownLabel.
///
/// A model is a directory: recogniser.yaml (method, classes, descriptors,
/// parameters), shape.yaml and the colour models (colour_box.yaml and
/// colour_cylinder.yaml, or colour_all.yaml).
class Recogniser
{
public:
  /// Untrained recogniser with the descriptors and classifiers of `method`:
  /// "thesis" (Table 14.3: 10 x 10 normal histogram + SVM; 18 x 3 hue x
  /// saturation + intersection HComp; hard gating) or "improved" (normal
  /// histogram shifted in azimuth only; hue x saturation x value with
  /// achromatic bins, Hellinger-scaled, plus object size; an SVM colour
  /// model; soft gating).
  /// Throws std::invalid_argument for another name.
  static Recogniser forMethod(const std::string& method);
  static std::vector<std::string> methods() { return { "thesis", "improved" }; }

  /// Trains every stage. Every label needs one shape and two or more
  /// samples; kBackgroundLabel samples (shape kUnknown) train a reject class,
  /// only with soft gating: the shape stage ignores them and the colour and
  /// size model scores them against the objects, unweighted by shape.
  /// Throws std::invalid_argument.
  void train(const std::vector<LabelledView>& objects);

  /// Throws ModelError when not trained or loaded.
  Recognition recognise(const ObjectView& view) const;
  /// Builds the ObjectView with the model's parameters. Throws InputError.
  Recognition recognise(const Cloud& cloud, const std::vector<int>& indices, const Eigen::Vector3f& up,
                        const Eigen::Vector3f& viewpoint = Eigen::Vector3f::Zero()) const;
  /// The label, shape and confidences a label and shape distribution stand
  /// for (used again after temporal smoothing).
  Recognition decide(const std::vector<float>& probabilities, const std::array<float, 2>& shape_probabilities) const;

  /// Writes recogniser.yaml and the classifier files into `dir` (created if
  /// needed). Throws ModelError.
  void save(const std::string& dir) const;
  /// Throws ModelError for a missing directory or file, or models that do
  /// not match each other or their descriptors.
  static Recogniser load(const std::string& dir);

  const std::string& method() const { return method_; }
  const std::vector<std::string>& labels() const { return labels_; }
  /// labels() without kBackgroundLabel: the objects it can name.
  std::vector<std::string> objectLabels() const;
  bool hasRejectClass() const;
  Shape shapeOf(const std::string& label) const;
  const ObjectViewParams& viewParams() const { return view_params_; }
  float unknownThreshold() const { return unknown_threshold_; }
  void setUnknownThreshold(float threshold) { unknown_threshold_ = threshold; }
  bool trained() const { return shape_classifier_ != nullptr; }

private:
  /// Groups of labels (indices into labels()) that share a colour model: per
  /// shape (hard gating) or "all" (soft gating).
  std::vector<std::pair<std::string, std::vector<std::size_t>>> colourGroups() const;
  std::vector<std::string> labelsOf(const std::vector<std::size_t>& members) const;
  // The steps of load(); each throws ModelError naming the file and the key.
  void readManifest(const cv::FileNode& root, const std::string& manifest);
  /// Reads the colour classifier's type and options and returns its metric's name.
  std::string readColourClassifier(const cv::FileNode& colour, const std::string& where);
  void readLabels(const cv::FileNode& root, const std::string& manifest);
  /// The shape and colour classifiers of `dir`, checked against the manifest.
  void loadClassifiers(const std::string& dir, const std::string& manifest);

  std::string method_;
  bool soft_gating_ = false;
  float unknown_threshold_ = 0.3f;
  ObjectViewParams view_params_;
  FeatureSet shape_features_;
  FeatureSet colour_features_;
  // The colour classifiers train() makes: "svm" or "hcomp" with these options.
  std::string colour_classifier_;
  HistogramMetric colour_metric_ = HistogramMetric::kIntersection;
  bool colour_class_means_ = true;

  std::vector<std::string> labels_;
  std::vector<Shape> label_shapes_;
  std::unique_ptr<Classifier> shape_classifier_;  ///< classes: box, cylinder
  /// Per colour group with two or more labels; a group of one needs none.
  std::map<std::string, std::unique_ptr<Classifier>> colour_classifiers_;
};

}  // namespace kitchen_recognition
