#include "kitchen_recognition/classifiers.h"
#include "kitchen_recognition/model_file.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace kitchen_recognition
{
namespace
{
/// Platt's sigmoid P(y = 1 | f) = 1 / (1 + exp(a f + b)) fitted to decision
/// values f with the regularised targets and Newton iteration of Lin, Lin and
/// Weng, "A note on Platt's probabilistic outputs for SVMs" (2007).
std::pair<double, double> fitSigmoid(const std::vector<double>& f, const std::vector<bool>& positive)
{
  const double n_pos = std::count(positive.begin(), positive.end(), true);
  const double n_neg = double(positive.size()) - n_pos;
  const double hi = (n_pos + 1) / (n_pos + 2), lo = 1 / (n_neg + 2);
  std::vector<double> t(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    t[i] = positive[i] ? hi : lo;
  auto objective = [&](double a, double b) {
    double value = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
      const double z = f[i] * a + b;
      value += z >= 0 ? t[i] * z + std::log1p(std::exp(-z)) : (t[i] - 1) * z + std::log1p(std::exp(z));
    }
    return value;
  };
  double a = 0, b = std::log((n_neg + 1) / (n_pos + 1));
  double value = objective(a, b);
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    double h11 = 1e-12, h22 = 1e-12, h21 = 0, g1 = 0, g2 = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
      const double z = f[i] * a + b;
      const double p = z >= 0 ? std::exp(-z) / (1 + std::exp(-z)) : 1 / (1 + std::exp(z));
      const double q = 1 - p;
      h11 += f[i] * f[i] * p * q;
      h22 += p * q;
      h21 += f[i] * p * q;
      g1 += f[i] * (t[i] - p);
      g2 += t[i] - p;
    }
    if (std::abs(g1) < 1e-5 && std::abs(g2) < 1e-5)
      break;
    const double det = h11 * h22 - h21 * h21;
    const double da = -(h22 * g1 - h21 * g2) / det, db = -(-h21 * g1 + h11 * g2) / det;
    const double slope = g1 * da + g2 * db;
    double step = 1;
    while (step >= 1e-10)
    {
      const double candidate = objective(a + step * da, b + step * db);
      if (candidate < value + 1e-4 * step * slope)
      {
        a += step * da;
        b += step * db;
        value = candidate;
        break;
      }
      step /= 2;
    }
    if (step < 1e-10)
      break;
  }
  return { a, b };
}

std::vector<float> softmax(const std::vector<double>& scores, double temperature)
{
  const double top = *std::max_element(scores.begin(), scores.end());
  std::vector<float> p(scores.size());
  double total = 0;
  for (std::size_t i = 0; i < scores.size(); ++i)
    total += p[i] = float(std::exp((scores[i] - top) / temperature));
  for (auto& v : p)
    v = float(v / total);
  return p;
}

void requireNode(const cv::FileNode& node, const std::string& key, const std::string& where)
{
  if (node[key].empty())
    throw ModelError(where + ": missing '" + key + "'");
}
}  // namespace

// ---------------------------------------------------------------- Classifier

void Classifier::train(const cv::Mat& samples, const std::vector<int>& labels, const std::vector<std::string>& classes)
{
  if (samples.empty() || samples.type() != CV_32F || std::size_t(samples.rows) != labels.size())
    throw std::invalid_argument("classifier training needs an N x D CV_32F matrix and N labels");
  if (classes.size() < 2)
    throw std::invalid_argument("classifier training needs at least two classes");
  std::vector<int> counts(classes.size(), 0);
  for (int label : labels)
  {
    if (label < 0 || std::size_t(label) >= classes.size())
      throw std::invalid_argument("classifier training: label " + std::to_string(label) + " outside the " +
                                  std::to_string(classes.size()) + " classes");
    ++counts[label];
  }
  for (std::size_t c = 0; c < classes.size(); ++c)
    if (counts[c] < 2)
      throw std::invalid_argument("classifier training: class '" + classes[c] + "' has fewer than two samples");
  classes_ = classes;
  dimension_ = samples.cols;
  fit(samples, labels);
}

std::vector<float> Classifier::probabilities(const cv::Mat& sample) const
{
  if (!trained())
    throw ModelError("the " + type() + " classifier is not trained or loaded");
  if (sample.rows != 1 || sample.cols != dimension_ || sample.type() != CV_32F)
    throw ModelError("the " + type() + " model expects 1 x " + std::to_string(dimension_) +
                     " CV_32F descriptors, got " + std::to_string(sample.rows) + " x " + std::to_string(sample.cols) +
                     " (model trained with other descriptors?)");
  return evaluate(sample);
}

Prediction Classifier::predict(const cv::Mat& sample) const
{
  Prediction result;
  result.probabilities = probabilities(sample);
  result.index = int(std::max_element(result.probabilities.begin(), result.probabilities.end()) -
                     result.probabilities.begin());
  result.confidence = result.probabilities[result.index];
  return result;
}

void Classifier::save(const std::string& path) const
{
  if (!trained())
    throw ModelError("cannot save an untrained " + type() + " classifier to " + path);
  cv::FileStorage fs = model_file::open(path, cv::FileStorage::WRITE);
  fs << "classifier" << type() << "dimension" << dimension_ << "classes" << classes_;
  writeModel(fs);
}

std::unique_ptr<Classifier> Classifier::load(const std::string& path)
{
  const cv::FileStorage fs = model_file::open(path, cv::FileStorage::READ);
  const cv::FileNode root = fs.root();
  const std::string kind = model_file::readString(root, "classifier", path);
  std::unique_ptr<Classifier> classifier;
  if (kind == "svm")
  {
    classifier = std::make_unique<SvmClassifier>();
    model_file::checkKeys(root, { "classifier", "dimension", "classes", "machines" }, path);
  }
  else if (kind == "hcomp")
  {
    classifier = std::make_unique<HistogramComparison>();
    model_file::checkKeys(root, { "classifier", "dimension", "classes", "metric", "class_means", "temperature",
                                  "reference_labels", "references" }, path);
  }
  else
    throw ModelError(path + ": unknown classifier '" + kind + "' (known: svm, hcomp)");
  classifier->classes_ = model_file::readNames(root, "classes", path);
  classifier->dimension_ = model_file::readInt(root, "dimension", path);
  if (classifier->dimension_ < 1 || classifier->classes_.size() < 2)
    throw ModelError(path + ": a classifier needs a positive dimension and at least two classes");
  try
  {
    classifier->readModel(root, path);
  }
  catch (const cv::Exception& e)
  {
    throw ModelError(path + ": corrupt " + kind + " model: " + e.what());
  }
  return classifier;
}

// ------------------------------------------------------------- SvmClassifier

namespace
{
cv::Ptr<cv::ml::SVM> rbfSvm()
{
  cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 10000, 1e-6));
  return svm;
}
}  // namespace

std::pair<double, double> SvmClassifier::chooseParameters(const cv::Mat& samples, const cv::Mat& responses) const
{
  cv::Ptr<cv::ml::SVM> svm = rbfSvm();
  const cv::ml::ParamGrid c_grid(params_.c_min, params_.c_max, params_.log_step);
  const cv::ml::ParamGrid gamma_grid(params_.gamma_min, params_.gamma_max, params_.log_step);
  const cv::ml::ParamGrid unused(0, 0, 0);
  svm->trainAuto(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses), params_.k_fold, c_grid,
                 gamma_grid, unused, unused, unused, unused, true);
  return { svm->getC(), svm->getGamma() };
}

SvmClassifier::Machine SvmClassifier::trainMachine(const cv::Mat& samples, const cv::Mat& positive, double c,
                                                   double gamma) const
{
  const double n_pos = cv::countNonZero(positive), n_neg = samples.rows - n_pos;
  auto configure = [&]() {
    cv::Ptr<cv::ml::SVM> svm = rbfSvm();
    svm->setC(c);
    svm->setGamma(gamma);
    // One class against several: weigh the classes equally, not the samples.
    svm->setClassWeights((cv::Mat_<double>(2, 1) << samples.rows / (2 * n_neg), samples.rows / (2 * n_pos)));
    return svm;
  };
  Machine machine;
  machine.svm = configure();
  machine.svm->train(samples, cv::ml::ROW_SAMPLE, positive);

  // Decision values on folds the machine did not see: the training set's own
  // values are overconfident, the sigmoid must be fitted on held-out ones.
  std::vector<double> f(samples.rows, 0.0);
  for (int fold = 0; fold < params_.k_fold; ++fold)
  {
    cv::Mat train_x, train_y, test_x;
    std::vector<int> test_rows;
    for (int i = 0; i < samples.rows; ++i)
    {
      if (i % params_.k_fold == fold)
      {
        test_x.push_back(samples.row(i));
        test_rows.push_back(i);
      }
      else
      {
        train_x.push_back(samples.row(i));
        train_y.push_back(positive.at<int>(i));
      }
    }
    if (test_rows.empty() || cv::countNonZero(train_y) == 0 || cv::countNonZero(train_y) == train_y.rows)
      continue;  // degenerate fold (tiny class): its values stay 0
    cv::Ptr<cv::ml::SVM> svm = configure();
    svm->train(train_x, cv::ml::ROW_SAMPLE, train_y);
    cv::Mat out;
    svm->predict(test_x, out, cv::ml::StatModel::RAW_OUTPUT);
    for (std::size_t k = 0; k < test_rows.size(); ++k)
      f[test_rows[k]] = out.at<float>(int(k));
  }
  std::vector<bool> is_positive(samples.rows);
  for (int i = 0; i < samples.rows; ++i)
    is_positive[i] = positive.at<int>(i) != 0;
  std::tie(machine.a, machine.b) = fitSigmoid(f, is_positive);
  return machine;
}

void SvmClassifier::fit(const cv::Mat& samples, const std::vector<int>& labels)
{
  // trainAuto picks C and gamma once, on the whole (multi-class) problem; the
  // machines below share them.
  const auto [c, gamma] = chooseParameters(samples, cv::Mat(labels, true));
  machines_.clear();
  // Two classes: one machine for class 1 against class 0.
  const int first = classes_.size() == 2 ? 1 : 0;
  for (int k = first; k < int(classes_.size()); ++k)
  {
    cv::Mat positive(samples.rows, 1, CV_32S);
    for (int i = 0; i < samples.rows; ++i)
      positive.at<int>(i) = labels[i] == k ? 1 : 0;
    machines_.push_back(trainMachine(samples, positive, c, gamma));
  }
}

double SvmClassifier::decision(const Machine& machine, const cv::Mat& sample)
{
  cv::Mat out;
  machine.svm->predict(sample, out, cv::ml::StatModel::RAW_OUTPUT);
  return out.at<float>(0);
}

std::vector<float> SvmClassifier::evaluate(const cv::Mat& sample) const
{
  auto probability = [&](const Machine& m) { return 1.0 / (1.0 + std::exp(m.a * decision(m, sample) + m.b)); };
  if (machines_.size() == 1)
  {
    const float p1 = float(probability(machines_[0]));
    return { 1.f - p1, p1 };
  }
  std::vector<float> p(machines_.size());
  double total = 0;
  for (std::size_t c = 0; c < machines_.size(); ++c)
    total += p[c] = float(std::max(probability(machines_[c]), 1e-9));
  for (auto& v : p)
    v = float(v / total);
  return p;
}

void SvmClassifier::writeModel(cv::FileStorage& fs) const
{
  fs << "machines" << "[";
  for (const auto& m : machines_)
  {
    fs << "{" << "platt_a" << m.a << "platt_b" << m.b << "svm" << "{";
    m.svm->write(fs);
    fs << "}" << "}";
  }
  fs << "]";
}

void SvmClassifier::readModel(const cv::FileNode& node, const std::string& where)
{
  const cv::FileNode list = node["machines"];
  const std::size_t expected = classes_.size() == 2 ? 1 : classes_.size();
  if (!list.isSeq() || list.size() != expected)
    throw ModelError(where + ": expected " + std::to_string(expected) + " SVM machines for " +
                     std::to_string(classes_.size()) + " classes");
  machines_.clear();
  for (const auto& entry : list)
  {
    model_file::checkKeys(entry, { "platt_a", "platt_b", "svm" }, where + ": machine");
    requireNode(entry, "svm", where);
    Machine m;
    m.a = model_file::readReal(entry, "platt_a", where);
    m.b = model_file::readReal(entry, "platt_b", where);
    m.svm = cv::ml::SVM::create();
    m.svm->read(entry["svm"]);
    if (!m.svm->isTrained() || m.svm->getVarCount() != dimension_)
      throw ModelError(where + ": an SVM machine is empty or does not take " + std::to_string(dimension_) +
                       " features");
    machines_.push_back(m);
  }
}

// ------------------------------------------------------- HistogramComparison

HistogramMetric metricFromName(const std::string& name)
{
  return requireValueNamed<std::invalid_argument>(name, kMetricNames, "histogram metric");
}

double HistogramComparison::similarity(const cv::Mat& a, const cv::Mat& b) const
{
  switch (metric_)
  {
    case HistogramMetric::kCorrelation:
      return cv::compareHist(a, b, cv::HISTCMP_CORREL);
    case HistogramMetric::kChiSquare:
      return -cv::compareHist(a, b, cv::HISTCMP_CHISQR);
    case HistogramMetric::kIntersection:
      return cv::compareHist(a, b, cv::HISTCMP_INTERSECT);
    default:
      return -cv::compareHist(a, b, cv::HISTCMP_BHATTACHARYYA);
  }
}

std::vector<double> HistogramComparison::classScores(const cv::Mat& sample, int skip) const
{
  std::vector<double> best(classes_.size(), -std::numeric_limits<double>::infinity());
  for (int r = 0; r < references_.rows; ++r)
    if (r != skip)
      best[reference_labels_[r]] = std::max(best[reference_labels_[r]], similarity(sample, references_.row(r)));
  return best;
}

void HistogramComparison::fit(const cv::Mat& samples, const std::vector<int>& labels)
{
  const int k = int(classes_.size());
  cv::Mat sums = cv::Mat::zeros(k, samples.cols, CV_32F);
  std::vector<int> counts(k, 0);
  for (int i = 0; i < samples.rows; ++i)
  {
    sums.row(labels[i]) += samples.row(i);
    ++counts[labels[i]];
  }
  if (class_means_)
  {
    references_ = sums.clone();
    reference_labels_.resize(k);
    for (int c = 0; c < k; ++c)
    {
      references_.row(c) /= counts[c];
      reference_labels_[c] = c;
    }
  }
  else
  {
    references_ = samples.clone();
    reference_labels_ = labels;
  }

  // Leave-one-out scores of the training samples, for the softmax temperature.
  std::vector<std::vector<double>> scores(samples.rows);
  for (int i = 0; i < samples.rows; ++i)
  {
    const int own = labels[i];
    if (!class_means_)
    {
      scores[i] = classScores(samples.row(i), i);
      continue;
    }
    scores[i] = classScores(samples.row(i), own);
    const cv::Mat without = (sums.row(own) - samples.row(i)) / double(counts[own] - 1);
    scores[i][own] = similarity(samples.row(i), without);
  }
  double best_nll = std::numeric_limits<double>::infinity();
  for (double t = 1e-3; t <= 1e2; t *= 1.25)
  {
    double nll = 0;
    for (int i = 0; i < samples.rows; ++i)
      nll -= std::log(std::max(softmax(scores[i], t)[labels[i]], 1e-12f));
    if (nll < best_nll)
    {
      best_nll = nll;
      temperature_ = t;
    }
  }
}

std::vector<float> HistogramComparison::evaluate(const cv::Mat& sample) const
{
  return softmax(classScores(sample, -1), temperature_);
}

void HistogramComparison::writeModel(cv::FileStorage& fs) const
{
  fs << "metric" << metricName(metric_) << "class_means" << int(class_means_) << "temperature" << temperature_
     << "reference_labels" << reference_labels_ << "references" << references_;
}

void HistogramComparison::readModel(const cv::FileNode& node, const std::string& where)
{
  for (const char* key : { "metric", "temperature", "reference_labels", "references" })
    requireNode(node, key, where);
  try
  {
    metric_ = metricFromName(model_file::readString(node, "metric", where));
  }
  catch (const std::invalid_argument& e)
  {
    throw ModelError(where + ": " + e.what());
  }
  class_means_ = model_file::readInt(node, "class_means", where) != 0;
  temperature_ = model_file::readReal(node, "temperature", where);
  node["reference_labels"] >> reference_labels_;
  node["references"] >> references_;
  if (references_.type() != CV_32F || references_.cols != dimension_ ||
      std::size_t(references_.rows) != reference_labels_.size() || temperature_ <= 0)
    throw ModelError(where + ": the references do not match the model's dimension " + std::to_string(dimension_));
  for (int label : reference_labels_)
    if (label < 0 || std::size_t(label) >= classes_.size())
      throw ModelError(where + ": reference label " + std::to_string(label) + " outside the classes");
}

}  // namespace kitchen_recognition
