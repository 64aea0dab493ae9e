// Classifiers of descriptor rows (thesis §10.6.2-10.6.3, Fig 10.13): an RBF
// SVM trained with OpenCV's trainAuto, and histogram comparison against the
// training descriptors. Both give a probability per class, so a result has a
// confidence and the two recogniser stages can be combined.
#pragma once

#include "kitchen_recognition/enum_names.h"
#include "kitchen_recognition/object_view.h"

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <memory>
#include <string>
#include <vector>

namespace kitchen_recognition
{
struct Prediction
{
  int index = -1;                   ///< into Classifier::classes()
  float confidence = 0.f;           ///< probabilities[index]
  std::vector<float> probabilities; ///< per class, summing to 1
};

/// Common interface: train on N x D CV_32F samples with labels 0..K-1, then
/// predict probabilities. save() / load() write one OpenCV YAML (or XML)
/// file holding the kind, class names, descriptor size and the model.
class Classifier
{
public:
  virtual ~Classifier() = default;
  /// "svm" or "hcomp".
  virtual std::string type() const = 0;

  /// labels[i] in 0..classes.size()-1; every class needs a sample. Throws
  /// std::invalid_argument for inconsistent input.
  void train(const cv::Mat& samples, const std::vector<int>& labels, const std::vector<std::string>& classes);
  /// Throws ModelError when untrained or when the sample's size is not the
  /// one the model was trained with.
  std::vector<float> probabilities(const cv::Mat& sample) const;
  Prediction predict(const cv::Mat& sample) const;

  const std::vector<std::string>& classes() const { return classes_; }
  int dimension() const { return dimension_; }
  bool trained() const { return dimension_ > 0; }

  /// Throws ModelError when the file cannot be written.
  void save(const std::string& path) const;
  /// Throws ModelError for a missing or unreadable file, an unknown kind or
  /// an inconsistent model.
  static std::unique_ptr<Classifier> load(const std::string& path);

protected:
  virtual void fit(const cv::Mat& samples, const std::vector<int>& labels) = 0;
  virtual std::vector<float> evaluate(const cv::Mat& sample) const = 0;
  virtual void writeModel(cv::FileStorage& fs) const = 0;
  /// `where` names the file for error messages.
  virtual void readModel(const cv::FileNode& node, const std::string& where) = 0;

  std::vector<std::string> classes_;
  int dimension_ = 0;
};

/// Options of SvmClassifier::train.
struct SvmParams
{
  int k_fold = 5;            ///< cross-validation folds of trainAuto and of the probability fit
  double c_min = 0.01, c_max = 1000.0;
  double gamma_min = 1e-3, gamma_max = 1e3;
  double log_step = 3.1623;  ///< grid step (factor) of both parameters
};

/// RBF C-SVM(s) from OpenCV ml. Two classes: one machine; more: one machine
/// per class against the rest, since OpenCV's one-vs-one voting gives no
/// usable score. trainAuto chooses C and gamma by cross-validation on the
/// whole problem; a sigmoid fitted to out-of-fold decision values (Platt
/// scaling) turns each machine's output into a probability.
class SvmClassifier : public Classifier
{
public:
  explicit SvmClassifier(const SvmParams& params = SvmParams()) : params_(params) {}
  std::string type() const override { return "svm"; }

private:
  struct Machine
  {
    cv::Ptr<cv::ml::SVM> svm;
    double a = 0, b = 0;  ///< P(positive | decision f) = 1 / (1 + exp(a f + b))
  };
  /// (C, gamma) of trainAuto on samples with CV_32S responses.
  std::pair<double, double> chooseParameters(const cv::Mat& samples, const cv::Mat& responses) const;
  Machine trainMachine(const cv::Mat& samples, const cv::Mat& positive, double c, double gamma) const;
  static double decision(const Machine& machine, const cv::Mat& sample);

  // Classifier's steps, called by its train, probabilities, save and load only.
  /// trainAuto's C and gamma on the whole problem, then the machines and their sigmoids.
  void fit(const cv::Mat& samples, const std::vector<int>& labels) override;
  /// Each machine's sigmoid probability, normalised over the classes.
  std::vector<float> evaluate(const cv::Mat& sample) const override;
  void writeModel(cv::FileStorage& fs) const override;
  void readModel(const cv::FileNode& node, const std::string& where) override;

  SvmParams params_;
  std::vector<Machine> machines_;  ///< one (two classes) or one per class
};

/// Histogram distances of cv::compareHist.
enum class HistogramMetric
{
  kCorrelation,
  kChiSquare,
  kIntersection,
  kBhattacharyya,
};
/// How the metrics are named in model files.
inline constexpr EnumNames<HistogramMetric, 4> kMetricNames = {
  { { HistogramMetric::kCorrelation, "correlation" },
    { HistogramMetric::kChiSquare, "chi_square" },
    { HistogramMetric::kIntersection, "intersection" },
    { HistogramMetric::kBhattacharyya, "bhattacharyya" } }
};
inline const char* metricName(HistogramMetric metric)
{
  return nameOf(metric, kMetricNames);
}
/// Throws std::invalid_argument for an unknown name.
HistogramMetric metricFromName(const std::string& name);

/// HComp: compares a descriptor with the training descriptors (every sample,
/// best match per class; or each class's mean), no training phase beyond
/// storing them. Similarities become probabilities by a softmax whose
/// temperature is fitted on the training set (leave one out).
class HistogramComparison : public Classifier
{
public:
  explicit HistogramComparison(HistogramMetric metric = HistogramMetric::kIntersection, bool class_means = true)
    : metric_(metric), class_means_(class_means)
  {
  }
  std::string type() const override { return "hcomp"; }
  HistogramMetric metric() const { return metric_; }

private:
  // Classifier's steps, called by its train, probabilities, save and load only.
  /// Keeps the references (class means or every sample) and fits the softmax temperature.
  void fit(const cv::Mat& samples, const std::vector<int>& labels) override;
  /// The softmax of the best similarity per class.
  std::vector<float> evaluate(const cv::Mat& sample) const override;
  void writeModel(cv::FileStorage& fs) const override;
  void readModel(const cv::FileNode& node, const std::string& where) override;

  /// Larger is more similar, for every metric.
  double similarity(const cv::Mat& a, const cv::Mat& b) const;
  /// Best similarity per class; `skip` (a reference row) is left out.
  std::vector<double> classScores(const cv::Mat& sample, int skip) const;

  HistogramMetric metric_;
  bool class_means_;
  cv::Mat references_;           ///< class means or all samples, one per row
  std::vector<int> reference_labels_;
  double temperature_ = 1.0;
};

}  // namespace kitchen_recognition
