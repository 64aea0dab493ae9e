#include "kitchen_perception/pcd_file.h"

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>

namespace kitchen_perception
{
namespace
{
bool isOne(const pcl::PCLPointField& f, std::uint8_t type)
{
  return f.datatype == type && f.count == 1;
}

/// PCL's reader crashes on some garbage (random bytes: SIGSEGV), so the header's shape is
/// checked first: comments and the PCD keywords, up to the DATA line.
void checkHeader(const std::string& path)
{
  static const std::set<std::string> keywords = { "VERSION", "FIELDS", "SIZE",   "TYPE", "COUNT",
                                                  "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA" };
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int n = 0; n < 64 && std::getline(in, line); ++n)
  {
    if (line.empty() || line[0] == '#')
      continue;
    std::string keyword = line.substr(0, std::min<std::size_t>(line.find_first_of(" \t\r"), 24));
    if (keyword == "DATA")
      return;
    if (!keywords.count(keyword))
    {
      for (char& c : keyword)
        c = std::isprint(static_cast<unsigned char>(c)) ? c : '?';
      throw InputError(path + ": not a PCD file: unknown header line '" + keyword + "'");
    }
  }
  throw InputError(path + ": not a PCD file: no DATA line in its header");
}
}  // namespace

Cloud::Ptr loadPcd(const std::string& path, std::vector<std::uint32_t>* labels)
{
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw InputError(path + ": no such PCD file");
  if (std::filesystem::file_size(path, error) == 0)
    throw InputError(path + ": empty file");
  checkHeader(path);
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // our own one-line errors only
  pcl::PCLPointCloud2 blob;
  if (pcl::PCDReader().read(path, blob) < 0)
    throw InputError(path + ": not a valid PCD file (bad header, or data truncated)");
  // PCL only warns when binary_compressed data holds fewer points than the header says, and
  // keeps the header's width and height: converting that cloud would read past its data.
  if (blob.data.size() < std::size_t(blob.row_step) * blob.height)
    throw InputError(path + ": not a valid PCD file (the data holds fewer points than the header says)");
  if (blob.width * blob.height == 0)
    throw InputError(path + ": the cloud has no points");
  using pcl::PCLPointField;
  for (const char* name : { "x", "y", "z" })
  {
    const PCLPointField* f = findField(blob.fields, name);
    if (!f || !isOne(*f, PCLPointField::FLOAT32))
      throw InputError(path + ": needs one float32 (F 4, COUNT 1) field '" + name + "'");
  }
  for (const char* name : { "rgb", "rgba" })
    if (const PCLPointField* f = findField(blob.fields, name))
      if (!isOne(*f, PCLPointField::UINT32) && !(isOne(*f, PCLPointField::FLOAT32) && f->name == "rgb"))
        throw InputError(path + ": field '" + name + "' must be one uint32 (rgb may be float32)");
  const PCLPointField* label = findField(blob.fields, "label");
  if (label && !isOne(*label, PCLPointField::UINT32))
    throw InputError(path + ": field 'label' must be one uint32 (U 4, COUNT 1)");

  Cloud::Ptr cloud(new Cloud);
  pcl::fromPCLPointCloud2(blob, *cloud);
  if (labels)
  {
    labels->clear();
    if (label)
    {
      pcl::PointCloud<pcl::Label> l;
      pcl::fromPCLPointCloud2(blob, l);
      for (const pcl::Label& p : l)
        labels->push_back(p.label);
    }
  }
  return cloud;
}

}  // namespace kitchen_perception
