#include "kitchen_recognition/features.h"
#include "kitchen_recognition/enum_names.h"
#include "kitchen_recognition/model_file.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace kitchen_recognition
{
namespace
{
int binOf(double value, double range, int bins)
{
  return std::clamp(int(value / range * bins), 0, bins - 1);
}

const EnumNames<Scaling, 4> kScalingNames = { { { Scaling::kNone, "none" },
                                                 { Scaling::kNormalise, "normalise" },
                                                 { Scaling::kEqualise, "equalise" },
                                                 { Scaling::kHellinger, "hellinger" } } };

Scaling scalingFromName(const std::string& name)
{
  return requireValueNamed<ModelError>(name, kScalingNames, "descriptor scaling");
}

int readPositive(const cv::FileNode& node, const std::string& key)
{
  if (node[key].empty() || !node[key].isInt() || int(node[key]) < 1)
    throw ModelError("descriptor " + std::string(node["type"]) + ": '" + key + "' must be a positive integer");
  return int(node[key]);
}

/// p-th quantile (0..1) of values; sorts a copy partially.
float quantile(std::vector<float> values, double p)
{
  const std::size_t k = std::min(values.size() - 1, std::size_t(p * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

float robustExtent(const std::vector<float>& values)
{
  return quantile(values, 0.98) - quantile(values, 0.02);
}
}  // namespace

FeatureExtraction::FeatureExtraction(Scaling scaling, float factor) : scaling_(scaling), factor_(factor)
{
}

cv::Mat FeatureExtraction::compute(const ObjectView& view) const
{
  cv::Mat hist = extract(view).reshape(1, 1).clone();
  double total = 1.0;
  if (scaling_ == Scaling::kNormalise || scaling_ == Scaling::kHellinger)
    total = cv::sum(hist)[0];
  else if (scaling_ == Scaling::kEqualise)
    cv::minMaxLoc(hist, nullptr, &total);
  if (total <= 0)
    return hist;
  hist /= total;
  if (scaling_ == Scaling::kHellinger)
    cv::sqrt(hist, hist);
  return hist * factor_;
}

void FeatureExtraction::write(cv::FileStorage& fs) const
{
  fs << "{" << "type" << type() << "scaling" << nameOf(scaling_, kScalingNames) << "factor" << factor_;
  writeParameters(fs);
  fs << "}";
}

std::unique_ptr<FeatureExtraction> FeatureExtraction::read(const cv::FileNode& node)
{
  if (!node.isMap() || node["type"].empty())
    throw ModelError("a descriptor entry must be a map with a 'type'");
  const std::string type = model_file::readString(node, "type", "a descriptor");
  const std::string where = "descriptor " + type;
  const Scaling scaling = scalingFromName(node["scaling"].empty() ? "none" : model_file::readString(node, "scaling", where));
  const float factor = node["factor"].empty() ? 1.f : float(model_file::readReal(node, "factor", where));
  if (type == "normal_angle_histogram")
  {
    model_file::checkKeys(node, { "type", "scaling", "factor", "inclination_bins", "azimuth_bins", "shift" }, where);
    const int shift = model_file::readInt(node, "shift", where);
    if (shift < int(HistogramShift::kNone) || shift > int(HistogramShift::kAzimuth))
      throw ModelError("descriptor normal_angle_histogram: 'shift' must be 0 (none), 1 (both) or 2 (azimuth)");
    return std::make_unique<NormalAngleHistogram>(readPositive(node, "inclination_bins"),
                                                  readPositive(node, "azimuth_bins"), HistogramShift(shift), scaling,
                                                  factor);
  }
  if (type == "hue_saturation_histogram")
  {
    model_file::checkKeys(node, { "type", "scaling", "factor", "hue_bins", "saturation_bins", "value_bins",
                                  "achromatic", "min_saturation", "min_value" }, where);
    HueSaturationHistogram::Params p;
    p.hue_bins = readPositive(node, "hue_bins");
    p.saturation_bins = readPositive(node, "saturation_bins");
    p.value_bins = model_file::readInt(node, "value_bins", where);
    p.achromatic = model_file::readInt(node, "achromatic", where) != 0;
    p.min_saturation = model_file::readInt(node, "min_saturation", where);
    p.min_value = model_file::readInt(node, "min_value", where);
    return std::make_unique<HueSaturationHistogram>(p, scaling, factor);
  }
  if (type == "size")
  {
    model_file::checkKeys(node, { "type", "scaling", "factor" }, where);
    return std::make_unique<SizeFeatures>(factor);
  }
  throw ModelError("unknown descriptor type '" + type +
                   "' (known: normal_angle_histogram, hue_saturation_histogram, size)");
}

NormalAngleHistogram::NormalAngleHistogram(int inclination_bins, int azimuth_bins, HistogramShift shift,
                                           Scaling scaling, float factor)
  : FeatureExtraction(scaling, factor)
  , inclination_bins_(inclination_bins)
  , azimuth_bins_(azimuth_bins)
  , shift_(shift)
{
  if (inclination_bins < 1 || azimuth_bins < 1)
    throw std::invalid_argument("NormalAngleHistogram: bin counts must be positive");
}

cv::Mat NormalAngleHistogram::extract(const ObjectView& view) const
{
  const Eigen::Vector3f& up = view.up();
  const Eigen::Vector3f& e1 = view.towardsCamera();
  const Eigen::Vector3f e2 = up.cross(e1);
  cv::Mat hist = cv::Mat::zeros(inclination_bins_, azimuth_bins_, CV_32F);
  for (const auto& n : view.normals())
  {
    const double inclination = std::acos(std::clamp(double(n.dot(up)), -1.0, 1.0));
    // Normals facing the camera lie within +-90 deg of e1: shift to 0..180.
    const double azimuth = std::atan2(double(n.dot(e2)), double(n.dot(e1))) + M_PI / 2;
    hist.at<float>(binOf(inclination, M_PI, inclination_bins_), binOf(azimuth, M_PI, azimuth_bins_)) += 1.f;
  }
  if (shift_ == HistogramShift::kNone)
    return hist;
  cv::Point peak;
  cv::minMaxLoc(hist, nullptr, nullptr, nullptr, &peak);
  if (shift_ == HistogramShift::kAzimuth)
    peak.y = 0;
  cv::Mat shifted(hist.size(), CV_32F);
  for (int r = 0; r < inclination_bins_; ++r)
    for (int c = 0; c < azimuth_bins_; ++c)
      shifted.at<float>(r, c) = hist.at<float>((r + peak.y) % inclination_bins_, (c + peak.x) % azimuth_bins_);
  return shifted;
}

void NormalAngleHistogram::writeParameters(cv::FileStorage& fs) const
{
  fs << "inclination_bins" << inclination_bins_ << "azimuth_bins" << azimuth_bins_ << "shift" << int(shift_);
}

HueSaturationHistogram::HueSaturationHistogram(const Params& params, Scaling scaling, float factor)
  : FeatureExtraction(scaling, factor), params_(params)
{
  if (params.hue_bins < 1 || params.saturation_bins < 1 || params.value_bins < 0)
    throw std::invalid_argument("HueSaturationHistogram: bin counts must be positive (value_bins >= 0)");
}

cv::Mat HueSaturationHistogram::extract(const ObjectView& view) const
{
  cv::Mat hsv;
  cv::cvtColor(view.bgr(), hsv, cv::COLOR_BGR2HSV);  // 8-bit: H 0..179, S and V 0..255
  const int value_bins = std::max(params_.value_bins, 1);
  cv::Mat hist = cv::Mat::zeros(rows(), cols(), CV_32F);
  for (int i = 0; i < hsv.rows; ++i)
  {
    const cv::Vec3b& p = hsv.at<cv::Vec3b>(i);
    if (params_.achromatic && (p[1] < params_.min_saturation || p[2] < params_.min_value))
    {
      hist.at<float>(params_.hue_bins, binOf(p[2], 256.0, cols())) += 1.f;
      continue;
    }
    const int value = params_.value_bins > 0 ? binOf(p[2], 256.0, value_bins) : 0;
    hist.at<float>(binOf(p[0], 180.0, params_.hue_bins),
                   binOf(p[1], 256.0, params_.saturation_bins) * value_bins + value) += 1.f;
  }
  return hist;
}

void HueSaturationHistogram::writeParameters(cv::FileStorage& fs) const
{
  fs << "hue_bins" << params_.hue_bins << "saturation_bins" << params_.saturation_bins << "value_bins"
     << params_.value_bins << "achromatic" << int(params_.achromatic) << "min_saturation" << params_.min_saturation
     << "min_value" << params_.min_value;
}

SizeFeatures::SizeFeatures(float factor) : FeatureExtraction(Scaling::kNone, factor)
{
}

cv::Mat SizeFeatures::extract(const ObjectView& view) const
{
  const Eigen::Vector3f& up = view.up();
  const Eigen::Vector3f& along = view.towardsCamera();
  const Eigen::Vector3f across = up.cross(along);
  std::vector<float> height, width, depth;
  for (const auto& p : view.points())
  {
    height.push_back(p.dot(up));
    width.push_back(p.dot(across));
    depth.push_back(p.dot(along));
  }
  return (cv::Mat_<float>(1, 3) << robustExtent(height), robustExtent(width), robustExtent(depth));
}

int FeatureSet::size() const
{
  int total = 0;
  for (const auto& f : features_)
    total += f->size();
  return total;
}

cv::Mat FeatureSet::compute(const ObjectView& view) const
{
  std::vector<cv::Mat> parts;
  for (const auto& f : features_)
    parts.push_back(f->compute(view));
  cv::Mat row;
  cv::hconcat(parts, row);
  return row;
}

void FeatureSet::write(cv::FileStorage& fs, const std::string& name) const
{
  fs << name << "[";
  for (const auto& f : features_)
    f->write(fs);
  fs << "]";
}

FeatureSet FeatureSet::read(const cv::FileNode& node)
{
  if (!node.isSeq() || node.size() == 0)
    throw ModelError("a descriptor list must be a non-empty sequence");
  FeatureSet set;
  for (const auto& entry : node)
    set.add(FeatureExtraction::read(entry));
  return set;
}

cv::Mat histogramToImage(const cv::Mat& histogram, int rows, int cols, int cell)
{
  if (histogram.total() != std::size_t(rows) * cols)
    throw std::invalid_argument("histogramToImage: " + std::to_string(histogram.total()) + " bins are not " +
                                std::to_string(rows) + " x " + std::to_string(cols));
  cv::Mat grid = histogram.reshape(1, rows).clone(), grey;
  grid.convertTo(grid, CV_32F);
  double top = 0;
  cv::minMaxLoc(grid, nullptr, &top);
  grid.convertTo(grey, CV_8U, top > 0 ? 255.0 / top : 0.0);
  cv::Mat image;
  cv::resize(grey, image, cv::Size(cols * cell, rows * cell), 0, 0, cv::INTER_NEAREST);
  return image;
}

}  // namespace kitchen_recognition
