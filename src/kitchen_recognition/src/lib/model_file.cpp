#include "kitchen_recognition/model_file.h"
#include "kitchen_recognition/object_view.h"

#include <algorithm>
#include <filesystem>

namespace kitchen_recognition
{
namespace model_file
{
cv::FileStorage open(const std::string& path, int mode)
{
  const bool reading = mode == cv::FileStorage::READ;
  if (reading && !std::filesystem::is_regular_file(path))
    throw ModelError(path + " is missing or unreadable");
  cv::FileStorage fs;
  try
  {
    fs.open(path, mode);
  }
  catch (const cv::Exception& e)
  {
    throw ModelError((reading ? "cannot read " : "cannot write ") + path + ": " + e.what());
  }
  if (!fs.isOpened())
    throw ModelError(reading ? path + " is missing or unreadable" : "cannot write " + path);
  return fs;
}

void checkKeys(const cv::FileNode& map, std::initializer_list<const char*> known, const std::string& where)
{
  if (!map.isMap())
    throw ModelError(where + ": expected a map");
  for (const std::string& key : map.keys())
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; }))
    {
      std::string names;
      for (const char* k : known)
        names += (names.empty() ? "" : ", ") + std::string(k);
      throw ModelError(where + ": unknown key '" + key + "' (known: " + names + ")");
    }
}

int readInt(const cv::FileNode& map, const char* key, const std::string& where)
{
  if (!map[key].isInt())
    throw ModelError(where + ": '" + key + "' must be an integer");
  return int(map[key]);
}

double readReal(const cv::FileNode& map, const char* key, const std::string& where)
{
  if (!map[key].isInt() && !map[key].isReal())
    throw ModelError(where + ": '" + key + "' must be a number");
  return double(map[key]);
}

std::string readString(const cv::FileNode& map, const char* key, const std::string& where)
{
  if (!map[key].isString())
    throw ModelError(where + ": '" + key + "' must be a string");
  return std::string(map[key]);
}
std::vector<std::string> readNames(const cv::FileNode& map, const char* key, const std::string& where)
{
  const cv::FileNode list = map[key];
  std::vector<std::string> names;
  if (list.isSeq())
    for (const cv::FileNode& item : list)
      if (item.isString())
        names.push_back(std::string(item));
  if (!list.isSeq() || names.size() != list.size())
    throw ModelError(where + ": '" + key + "' must be a list of names");
  return names;
}
}  // namespace model_file
}  // namespace kitchen_recognition
