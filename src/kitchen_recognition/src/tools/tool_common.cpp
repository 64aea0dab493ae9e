#include "tool_common.h"

#include <kitchen_diagnostics/statistics.h>

#include <chrono>
#include <ctime>
#include <iostream>
#include <stdexcept>

namespace kitchen_recognition
{
namespace tools
{
Timing summarise(const std::vector<double>& milliseconds)
{
  Timing t;
  t.count = milliseconds.size();
  if (milliseconds.empty())
    return t;
  t.mean_ms = kitchen_diagnostics::mean(milliseconds);
  t.p95_ms = kitchen_diagnostics::percentile(milliseconds, 0.95);
  return t;
}

void writeTiming(Json& json, const std::string& key, const Timing& timing)
{
  json.key(key).beginObject().key("mean").value(timing.mean_ms).key("p95").value(timing.p95_ms).endObject();
}

double nowMs()
{
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

double cpuMs()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

void writeMatrix(Json& json, const ConfusionMatrix& matrix)
{
  const cv::Mat rates = matrix.rates();
  json.key("classes").array(matrix.classes()).key("columns").array(matrix.columns());
  json.key("confusion").beginArray();
  for (int r = 0; r < rates.rows; ++r)
    json.array(cv::Mat_<double>(rates.row(r)));
  json.endArray().key("counts").beginArray();
  for (int r = 0; r < rates.rows; ++r)
  {
    json.beginArray();
    for (int c = 0; c < rates.cols; ++c)
      json.value(matrix.count(r, c));
    json.endArray();
  }
  json.endArray().key("per_class_accuracy").beginObject();
  const std::vector<double> accuracy = matrix.perClassAccuracy();
  for (std::size_t c = 0; c < accuracy.size(); ++c)
    if (matrix.total(int(c)) > 0)  // a class with no sample (not in the scene) has no accuracy
      json.key(matrix.classes()[c]).value(accuracy[c]);
  json.endObject().key("mean_class_accuracy").value(matrix.meanClassAccuracy());
}

void printMatrix(const std::string& title, const ConfusionMatrix& matrix)
{
  std::cout << title << "\n" << matrix.table() << "per-class accuracy:";
  const std::vector<double> accuracy = matrix.perClassAccuracy();
  for (std::size_t c = 0; c < accuracy.size(); ++c)
    if (matrix.total(int(c)) > 0)
      std::cout << " " << matrix.classes()[c] << " " << cv::format("%.3f", accuracy[c]);
  std::cout << "\nmean per-class accuracy: " << cv::format("%.4f", matrix.meanClassAccuracy()) << "\n";
}

int reportFailure(const std::string& program, const std::exception& e)
{
  std::cerr << program << ": " << e.what() << "\n";
  return dynamic_cast<const std::invalid_argument*>(&e) ? 2 : 1;
}

}  // namespace tools
}  // namespace kitchen_recognition
