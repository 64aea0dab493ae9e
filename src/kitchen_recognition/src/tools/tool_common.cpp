#include "tool_common.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <stdexcept>

namespace kitchen_recognition
{
namespace tools
{
Options::Options(int argc, char** argv, const std::string& usage, const std::set<std::string>& valued,
                 const std::set<std::string>& flags, const std::set<std::string>& lists)
  : program_(argc > 0 ? argv[0] : "tool"), usage_(usage)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help")
    {
      std::cout << "usage: " << program_ << " " << usage_ << "\n";
      std::exit(0);
    }
    if (arg.rfind("--", 0) != 0)
      fail("unexpected argument '" + arg + "'");
    const std::string key = arg.substr(2);
    if (lists.count(key))
    {
      while (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0)
        lists_[key].push_back(argv[++i]);
      if (lists_[key].empty())
        fail("option " + arg + " needs a value");
      values_[key] = lists_[key].front();
    }
    else if (flags.count(key))
      values_[key] = "1";
    else if (valued.count(key))
    {
      if (i + 1 >= argc)
        fail("option " + arg + " needs a value");
      values_[key] = argv[++i];
    }
    else
      fail("unknown option " + arg);
  }
}

std::string Options::get(const std::string& key) const
{
  const auto it = values_.find(key);
  if (it == values_.end())
    fail("option --" + key + " is required");
  return it->second;
}

std::string Options::get(const std::string& key, const std::string& fallback) const
{
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

std::vector<std::string> Options::list(const std::string& key) const
{
  const auto it = lists_.find(key);
  return it == lists_.end() ? std::vector<std::string>() : it->second;
}

double Options::number(const std::string& key, double fallback) const
{
  const auto it = values_.find(key);
  if (it == values_.end())
    return fallback;
  char* end = nullptr;
  const double value = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0')
    fail("option --" + key + " expects a number, got '" + it->second + "'");
  return value;
}

void Options::fail(const std::string& message) const
{
  std::cerr << program_ << ": " << message << "\nusage: " << program_ << " " << usage_ << "\n";
  std::exit(2);
}

Timing summarise(std::vector<double> milliseconds)
{
  Timing t;
  t.count = milliseconds.size();
  if (milliseconds.empty())
    return t;
  t.mean_ms = std::accumulate(milliseconds.begin(), milliseconds.end(), 0.0) / double(milliseconds.size());
  const std::size_t k = std::min(milliseconds.size() - 1, std::size_t(0.95 * double(milliseconds.size())));
  std::nth_element(milliseconds.begin(), milliseconds.begin() + k, milliseconds.end());
  t.p95_ms = milliseconds[k];
  return t;
}

double nowMs()
{
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

int reportFailure(const std::string& program, const std::exception& e)
{
  std::cerr << program << ": " << e.what() << "\n";
  return dynamic_cast<const std::invalid_argument*>(&e) ? 2 : 1;
}

}  // namespace tools
}  // namespace kitchen_recognition
