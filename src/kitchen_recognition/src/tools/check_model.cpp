// check_model: loads a recogniser model directory as the nodelet does and prints its method
// and classes. The scripts that take a --models directory check it with this before they
// start the system: a model missing a file is then one line, not cameras that never start.
#include "tool_common.h"

#include "kitchen_recognition/recogniser.h"

#include <iostream>

using namespace kitchen_recognition;

int main(int argc, char** argv)
{
  const tools::Args args(argc, argv, "--models MODEL_DIR\n  --models MODEL_DIR  a train_recogniser output",
                         { "models" });
  const std::string dir = args.required("models");
  try
  {
    const Recogniser recogniser = Recogniser::load(dir);
    std::cout << "check_model: " << dir << ": " << recogniser.method() << ", " << recogniser.labels().size()
              << " classes:";
    for (const std::string& label : recogniser.labels())
      std::cout << " " << label;
    std::cout << "\n";
  }
  catch (const std::exception& e)
  {
    return tools::reportFailure("check_model", e);
  }
  return 0;
}
