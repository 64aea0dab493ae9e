// ConfusionMatrix: the thesis's Fig 14.1 (rows true labels, columns
// predictions, row-normalised) with per-class and mean per-class accuracy.
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace kitchen_recognition
{
class ConfusionMatrix
{
public:
  /// Rows are `classes`; the columns are `classes` plus kUnknownLabel.
  explicit ConfusionMatrix(std::vector<std::string> classes);

  /// Throws std::invalid_argument for a truth outside the classes or a
  /// prediction that is neither a class nor kUnknownLabel.
  void add(const std::string& truth, const std::string& predicted);

  const std::vector<std::string>& classes() const { return classes_; }
  /// Column names: classes() then kUnknownLabel.
  std::vector<std::string> columns() const;
  int count(int truth, int predicted) const { return counts_.at<int>(truth, predicted); }
  int total(int truth) const;
  /// Every sample added.
  int total() const;
  /// Row-normalised rates (rows with no sample stay 0).
  cv::Mat rates() const;
  /// Recall per class (the diagonal of rates()).
  std::vector<double> perClassAccuracy() const;
  /// Mean of perClassAccuracy() over the classes that have samples, leaving out `except`
  /// (thesis Table 14.1 has no cereals).
  double meanClassAccuracy(const std::string& except = "") const;
  /// The lowest accuracy of a class with samples (1 when none has any).
  double lowestClassAccuracy() const;

  /// Fixed-width text table as Fig 14.1, with row counts and column sums.
  std::string table() const;
  /// Colour image of rates(): one cell per entry, labelled axes.
  cv::Mat image(const std::string& title) const;

private:
  std::vector<std::string> classes_;
  cv::Mat counts_;  ///< CV_32S, classes x (classes + 1)
};

}  // namespace kitchen_recognition
