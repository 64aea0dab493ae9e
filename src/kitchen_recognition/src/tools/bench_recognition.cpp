// bench_recognition: recognition time per object and per frame (every object
// of a camera view) on one core, clouds preloaded so that only the
// recogniser is timed.
#include "tool_common.h"

#include "kitchen_recognition/dataset.h"
#include "kitchen_recognition/recogniser.h"

#include <opencv2/core/utility.hpp>

#include <iostream>
#include <sstream>

using namespace kitchen_recognition;

int main(int argc, char** argv)
{
  const tools::Args args(argc, argv,
                         "--dataset DIR --models MODEL_DIR --json OUT [--views N] [--repeat R]\n"
                         "  --views N   camera views to time (default 60)\n"
                         "  --repeat R  passes over them (default 3; the first warms the caches)",
                         { "dataset", "models", "json", "views", "repeat" });
  const std::size_t max_views = std::size_t(args.number("views", 60));
  const int repeat = int(args.number("repeat", 3));
  args.required("json");
  cv::setNumThreads(1);
  try
  {
    const Recogniser recogniser = Recogniser::load(args.required("models"));
    std::vector<DatasetView> views = readDataset(args.required("dataset"));
    if (views.size() > max_views)
      views.resize(max_views);
    std::vector<Cloud::Ptr> clouds;
    for (const auto& v : views)
      clouds.push_back(loadCloud(v));

    std::vector<double> per_object, per_frame;
    for (int pass = 0; pass < repeat; ++pass)
      for (std::size_t v = 0; v < views.size(); ++v)
      {
        const double frame_start = tools::nowMs();
        for (const auto& object : views[v].objects)
        {
          const double start = tools::nowMs();
          try
          {
            recogniser.recognise(*clouds[v], object.indices, views[v].up);
          }
          catch (const InputError&)
          {
            continue;  // too small to recognise: not timed
          }
          if (pass > 0 || repeat == 1)
            per_object.push_back(tools::nowMs() - start);
        }
        if (pass > 0 || repeat == 1)
          per_frame.push_back(tools::nowMs() - frame_start);
      }
    const tools::Timing object = tools::summarise(per_object), frame = tools::summarise(per_frame);
    std::cout << "bench_recognition: method " << recogniser.method() << ", " << views.size() << " views, "
              << object.count << " timed objects, one core\n"
              << "  per object: mean " << cv::format("%.2f", object.mean_ms) << " ms, p95 "
              << cv::format("%.2f", object.p95_ms) << " ms\n"
              << "  per frame:  mean " << cv::format("%.2f", frame.mean_ms) << " ms, p95 "
              << cv::format("%.2f", frame.p95_ms) << " ms (" << cv::format("%.1f", double(object.count) / frame.count)
              << " objects per frame)\n";
    std::ostringstream text;
    tools::Json json(text);
    json.beginObject().key("models").value(args.required("models")).key("method").value(recogniser.method());
    json.key("views").value(views.size()).key("objects").value(object.count).key("threads").value(1);
    tools::writeTiming(json, "per_object_ms", object);
    tools::writeTiming(json, "per_frame_ms", frame);
    json.endObject();
    kitchen_perception::tools::writeFile(args.required("json"), text.str() + "\n");
  }
  catch (const std::exception& e)
  {
    return tools::reportFailure("bench_recognition", e);
  }
  return 0;
}
