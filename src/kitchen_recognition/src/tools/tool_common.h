// Shared by the command-line tools: timing statistics, the confusion matrix in the
// reports and the exit status. Options and the JSON writer are kitchen_perception's
// (kitchen_perception/tool_util.h), shared with its tools.
#pragma once

#include "kitchen_recognition/evaluation.h"

#include <kitchen_perception/tool_util.h>

#include <exception>
#include <string>
#include <vector>

namespace kitchen_recognition
{
namespace tools
{
using kitchen_perception::tools::Args;
using kitchen_perception::tools::Json;

/// Mean and 95th percentile (kitchen_diagnostics::percentile) of durations in milliseconds.
struct Timing
{
  double mean_ms = 0;
  double p95_ms = 0;
  std::size_t count = 0;
};
/// All zero for no durations.
Timing summarise(const std::vector<double>& milliseconds);
/// {"mean": ..., "p95": ...} under `key`.
void writeTiming(Json& json, const std::string& key, const Timing& timing);

/// Monotonic clock in milliseconds.
double nowMs();
/// CPU time of this thread in milliseconds (the figures are one-core figures
/// on a shared machine).
double cpuMs();

/// The matrix's keys of every report: classes, columns, confusion (row-normalised),
/// counts, per_class_accuracy (of the classes with samples) and mean_class_accuracy.
void writeMatrix(Json& json, const ConfusionMatrix& matrix);
/// `title`, the table, the per-class and the mean per-class accuracy on stdout.
void printMatrix(const std::string& title, const ConfusionMatrix& matrix);

/// Prints "<program>: <what>" as the one stderr line of a tool stopped by `e` and returns
/// its exit status: 2 for input it cannot use (std::invalid_argument, the base of
/// kitchen_perception's InputError: a malformed PCD file, say), 1 for any other failure.
int reportFailure(const std::string& program, const std::exception& e);

}  // namespace tools
}  // namespace kitchen_recognition
