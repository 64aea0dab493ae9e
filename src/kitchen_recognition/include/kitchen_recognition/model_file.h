// Strict reading of the recogniser's model files. cv::FileNode gives 0 or "" for a missing
// key or a value of another type and ignores keys it is not asked for, so a damaged or
// misspelt file would load as a different model without a word.
#pragma once

#include <opencv2/core.hpp>

#include <initializer_list>
#include <string>
#include <vector>

namespace kitchen_recognition
{
namespace model_file
{
/// `path` opened for cv::FileStorage::READ or WRITE. Throws ModelError "<path> is missing
/// or unreadable", "cannot read <path>: ..." or "cannot write <path>..." (checked before
/// OpenCV opens it: OpenCV would log a line of its own on stderr for a missing file).
cv::FileStorage open(const std::string& path, int mode);
/// Throws ModelError "<where>: unknown key '<k>' (known: ...)" for the first key of `map`
/// not in `known`, or "<where>: expected a map" when `map` is not one.
void checkKeys(const cv::FileNode& map, std::initializer_list<const char*> known, const std::string& where);
/// The value of `key`; ModelError "<where>: '<key>' must be ..." when it is missing or of another type.
int readInt(const cv::FileNode& map, const char* key, const std::string& where);
double readReal(const cv::FileNode& map, const char* key, const std::string& where);  ///< an integer is fine
std::string readString(const cv::FileNode& map, const char* key, const std::string& where);
std::vector<std::string> readNames(const cv::FileNode& map, const char* key, const std::string& where);  ///< a list of strings
}  // namespace model_file
}  // namespace kitchen_recognition
