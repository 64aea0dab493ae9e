# kitchen_perception_LIBRARIES also holds the nodelets, which link roscpp; ROS-free code of
# other packages links kitchen_perception_LIBRARY, the library alone (the first of LIBRARIES).
list(GET kitchen_perception_LIBRARIES 0 kitchen_perception_LIBRARY)
