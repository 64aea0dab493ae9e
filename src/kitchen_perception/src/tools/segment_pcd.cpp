// segment_pcd: plane, surface and object segmentation of one PCD file
// (organized or not), without ROS. See kUsage.
#include "kitchen_perception/pipeline.h"
#include "kitchen_perception/pcd_file.h"
#include "kitchen_perception/tool_util.h"
#include "cloud_overlay.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <iostream>

namespace kp = kitchen_perception;

namespace
{
const char* kUsage =
    "usage: segment_pcd FILE.pcd --json OUT [--png OUT.png [--png-levels N]] [--params YAML]\n"
    "  Segments one cloud in its own frame: the dominant support plane's normal is \"up\".\n"
    "  An unorganized cloud is projected onto the pixel grid of a camera first: at the\n"
    "  origin in a sensor frame, else above the points (a world frame, z up). JSON:\n"
    "  {\"plane\": [a,b,c,d], \"objects\": [{\"indices\" (into the file's points),\n"
    "  \"centroid\", \"dimensions\", \"center\", \"orientation\" [x,y,z,w]}]}. --png: the objects\n"
    "  coloured on the cloud's image; --png-levels: N levels per colour channel (2..256, default\n"
    "  256; 8 makes a picture a quarter of the size, for documentation).";

/// `image` with `levels` levels per channel, each the middle of its band.
cv::Mat posterized(const cv::Mat& image, int levels)
{
  if (levels < 2 || levels > 256)
    throw std::runtime_error("--png-levels must be 2..256, got " + std::to_string(levels));
  const int band = 256 / levels;
  cv::Mat lut(1, 256, CV_8U);
  for (int k = 0; k < 256; ++k)
    lut.at<uchar>(k) = static_cast<uchar>(std::min(255, k / band * band + band / 2));
  cv::Mat out;
  cv::LUT(image, lut, out);
  return out;
}

void writeVector(kp::tools::Json& j, const char* key, const Eigen::Vector3f& v)
{
  j.key(key).array(std::vector<double>{ v.x(), v.y(), v.z() });
}
}  // namespace

int main(int argc, char** argv)
{
  return kp::tools::runTool("segment_pcd", [&] {
    const kp::tools::Args args(argc, argv);
    if (args.positional.size() != 1 || !args.has("json"))
    {
      std::cerr << kUsage << "\n";
      return 2;
    }
    kp::PipelineParams params = kp::PipelineParams::sensorFrame();
    if (args.has("params"))
      params.load(args.get("params"));
    const kp::Cloud::Ptr cloud = kp::loadPcd(args.positional[0]);
    kp::Pipeline pipeline(params);
    const kp::PipelineResult result = pipeline.run(cloud);
    if (result.planes.empty())
      throw kp::InputError("no support plane found");

    std::ofstream out(args.get("json"));
    if (!out)
      throw std::runtime_error(args.get("json") + ": cannot write");
    kp::tools::Json j(out);
    const kp::PlaneCoefficients& plane = result.planes.front().coefficients;
    j.beginObject().key("plane").array(std::vector<double>{ plane[0], plane[1], plane[2], plane[3] });
    j.key("objects").beginArray();
    for (const kp::Object& o : result.objects)
    {
      const Eigen::Quaternionf q = o.box.orientation();
      j.beginObject().key("indices").array(o.indices);
      writeVector(j, "centroid", o.centroid);
      writeVector(j, "dimensions", o.box.dimensions);
      writeVector(j, "center", o.box.center);
      j.key("orientation").array(std::vector<double>{ q.x(), q.y(), q.z(), q.w() });
      j.endObject();
    }
    j.endArray().endObject();
    out << "\n";
    const int levels = args.has("png-levels") ? std::stoi(args.get("png-levels")) : 256;
    if (args.has("png") &&
        !cv::imwrite(args.get("png"), posterized(kp::tools::overlayAnyCloud(*cloud, result.objects), levels),
                     { cv::IMWRITE_PNG_COMPRESSION, 9 }))
      throw std::runtime_error(args.get("png") + ": cannot write");
    std::cerr << "segment_pcd: " << result.objects.size() << " objects\n";
    return 0;
  });
}
