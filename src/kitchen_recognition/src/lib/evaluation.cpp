#include "kitchen_recognition/evaluation.h"

#include "kitchen_recognition/recogniser.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace kitchen_recognition
{
namespace
{
int indexOf(const std::vector<std::string>& names, const std::string& name)
{
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : int(it - names.begin());
}
}  // namespace

ConfusionMatrix::ConfusionMatrix(std::vector<std::string> classes)
  : classes_(std::move(classes)), counts_(cv::Mat::zeros(int(classes_.size()), int(classes_.size()) + 1, CV_32S))
{
}

std::vector<std::string> ConfusionMatrix::columns() const
{
  std::vector<std::string> names = classes_;
  names.push_back(kUnknownLabel);
  return names;
}

void ConfusionMatrix::add(const std::string& truth, const std::string& predicted)
{
  const int row = indexOf(classes_, truth);
  const int col = indexOf(columns(), predicted);
  if (row < 0 || col < 0)
    throw std::invalid_argument("confusion matrix: '" + (row < 0 ? truth : predicted) + "' is not a class");
  ++counts_.at<int>(row, col);
}

int ConfusionMatrix::total(int truth) const
{
  return int(cv::sum(counts_.row(truth))[0]);
}

int ConfusionMatrix::total() const
{
  return int(cv::sum(counts_)[0]);
}

cv::Mat ConfusionMatrix::rates() const
{
  cv::Mat rates;
  counts_.convertTo(rates, CV_64F);
  for (int r = 0; r < rates.rows; ++r)
    if (total(r) > 0)
      rates.row(r) /= total(r);
  return rates;
}

std::vector<double> ConfusionMatrix::perClassAccuracy() const
{
  const cv::Mat r = rates();
  std::vector<double> accuracy(classes_.size());
  for (std::size_t c = 0; c < classes_.size(); ++c)
    accuracy[c] = r.at<double>(int(c), int(c));
  return accuracy;
}

double ConfusionMatrix::meanClassAccuracy(const std::string& except) const
{
  const std::vector<double> accuracy = perClassAccuracy();
  double sum = 0;
  int n = 0;
  for (std::size_t c = 0; c < classes_.size(); ++c)
    if (total(int(c)) > 0 && classes_[c] != except)
    {
      sum += accuracy[c];
      ++n;
    }
  return n ? sum / n : 0.0;
}

double ConfusionMatrix::lowestClassAccuracy() const
{
  const std::vector<double> accuracy = perClassAccuracy();
  double lowest = 1.0;
  for (std::size_t c = 0; c < classes_.size(); ++c)
    if (total(int(c)) > 0)
      lowest = std::min(lowest, accuracy[c]);
  return lowest;
}

std::string ConfusionMatrix::table() const
{
  const cv::Mat r = rates();
  const std::vector<std::string> cols = columns();
  std::size_t width = 6;
  for (const auto& c : cols)
    width = std::max(width, c.size() + 1);
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << std::left << std::setw(int(width)) << "REAL\\PRED";
  for (const auto& c : cols)
    out << std::right << std::setw(int(width)) << c;
  out << std::setw(8) << "n" << "\n";
  std::vector<double> column_sums(cols.size(), 0.0);
  for (int i = 0; i < r.rows; ++i)
  {
    out << std::left << std::setw(int(width)) << classes_[i] << std::right;
    for (int j = 0; j < r.cols; ++j)
    {
      out << std::setw(int(width)) << r.at<double>(i, j);
      column_sums[j] += r.at<double>(i, j);
    }
    out << std::setw(8) << total(i) << "\n";
  }
  out << std::left << std::setw(int(width)) << "sum" << std::right;
  for (double s : column_sums)
    out << std::setw(int(width)) << s;
  out << "\n";
  return out.str();
}

cv::Mat ConfusionMatrix::image(const std::string& title) const
{
  const int cell = 56, left = 130, top = 130, font = cv::FONT_HERSHEY_SIMPLEX;
  const cv::Mat r = rates();
  const std::vector<std::string> cols = columns();
  cv::Mat img(top + cell * r.rows + 20, left + cell * r.cols + 20, CV_8UC3, cv::Scalar::all(255));
  cv::putText(img, title, cv::Point(10, 24), font, 0.55, cv::Scalar::all(0), 1, cv::LINE_AA);
  for (int i = 0; i < r.rows; ++i)
  {
    cv::putText(img, classes_[i], cv::Point(8, top + i * cell + cell / 2 + 5), font, 0.45, cv::Scalar::all(0), 1,
                cv::LINE_AA);
    for (int j = 0; j < r.cols; ++j)
    {
      const double v = r.at<double>(i, j);
      const cv::Rect box(left + j * cell, top + i * cell, cell, cell);
      // White (0) to dark blue (1), as the thesis's figure.
      cv::rectangle(img, box, cv::Scalar(255, 255 - 200 * v, 255 - 230 * v), cv::FILLED);
      cv::rectangle(img, box, cv::Scalar::all(180), 1);
      std::ostringstream text;
      text << std::fixed << std::setprecision(2) << v;
      cv::putText(img, text.str(), cv::Point(box.x + 8, box.y + cell / 2 + 5), font, 0.45,
                  v > 0.5 ? cv::Scalar::all(255) : cv::Scalar::all(0), 1, cv::LINE_AA);
    }
  }
  for (int j = 0; j < r.cols; ++j)
  {
    // Column names written vertically: render horizontally and rotate.
    cv::Mat label(cell, top - 36, CV_8UC3, cv::Scalar::all(255)), rotated;
    cv::putText(label, cols[j], cv::Point(4, cell / 2 + 5), font, 0.45, cv::Scalar::all(0), 1, cv::LINE_AA);
    cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    rotated.copyTo(img(cv::Rect(left + j * cell, 34, cell, top - 36)));
  }
  return img;
}

}  // namespace kitchen_recognition
