# kitchen_perception_LIBRARIES also holds the nodelets, which link roscpp; ROS-free code of
# other packages links kitchen_perception_LIBRARY, the library alone (the first of LIBRARIES),
# and command-line tools kitchen_perception_TOOLS_LIBRARY (tool_util.h, the third).
list(GET kitchen_perception_LIBRARIES 0 kitchen_perception_LIBRARY)
list(GET kitchen_perception_LIBRARIES 2 kitchen_perception_TOOLS_LIBRARY)
