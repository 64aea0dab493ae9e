// Shared by the command-line tools: option parsing, timing statistics and the exit status.
#pragma once

#include <exception>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace kitchen_recognition
{
namespace tools
{
/// "--key value" and "--flag" options. Unknown options, missing values and
/// missing required options exit with the usage text (status 2).
class Options
{
public:
  /// `valued` and `flags` list the accepted option names without "--".
  /// `lists` are valued options that take one or more values ("--bags a.bag b.bag").
  Options(int argc, char** argv, const std::string& usage, const std::set<std::string>& valued,
          const std::set<std::string>& flags = {}, const std::set<std::string>& lists = {});
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  std::string get(const std::string& key) const;  ///< exits when missing
  std::string get(const std::string& key, const std::string& fallback) const;
  double number(const std::string& key, double fallback) const;  ///< exits when not a number
  /// Values of a list option (empty when not given).
  std::vector<std::string> list(const std::string& key) const;
  [[noreturn]] void fail(const std::string& message) const;

private:
  std::string program_;
  std::string usage_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> lists_;
};

/// Mean and 95th percentile of durations in milliseconds.
struct Timing
{
  double mean_ms = 0;
  double p95_ms = 0;
  std::size_t count = 0;
};
Timing summarise(std::vector<double> milliseconds);

/// Monotonic clock in milliseconds.
double nowMs();

/// Prints "<program>: <what>" as the one stderr line of a tool stopped by `e` and returns
/// its exit status: 2 for input it cannot use (std::invalid_argument, the base of both
/// kitchen_recognition's and kitchen_perception's InputError: a malformed PCD file, say),
/// 1 for any other failure.
int reportFailure(const std::string& program, const std::exception& e);

}  // namespace tools
}  // namespace kitchen_recognition
