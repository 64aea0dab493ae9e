# The kitchen system over several hosts (ROS multi-machine): a ROS master, one
# container per camera pipeline, and the core (simulated kitchen, dispatcher,
# A2SN action recognition). Every container runs the image of docker/Dockerfile.
# On real hosts, put each service on its machine (e.g. a swarm placement or one
# compose file per host) and replace source:=sim by source:=kinect2.
#   docker compose -f docker/compose.yaml up --build
x-ros: &ros
  image: kitchen:latest
  environment: &ros-env
    ROS_MASTER_URI: http://master:11311
  depends_on: [master]
  restart: on-failure

services:
  master:
    image: kitchen:latest
    build:
      context: ..
      dockerfile: docker/Dockerfile
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: master
    command: roscore
    # a new master gets the running nodes' registrations from core's master_watchdog
    restart: always

  core:
    <<: *ros
    hostname: core
    environment:
      <<: *ros-env
      ROS_HOSTNAME: core
    command: roslaunch kitchen_bringup core.launch source:=sim task:=coffee

  cam1:
    <<: *ros
    hostname: cam1
    environment:
      <<: *ros-env
      ROS_HOSTNAME: cam1
    command: roslaunch kitchen_bringup camera_pipeline.launch camera:=cam1 source:=sim

  cam2:
    <<: *ros
    hostname: cam2
    environment:
      <<: *ros-env
      ROS_HOSTNAME: cam2
    command: roslaunch kitchen_bringup camera_pipeline.launch camera:=cam2 source:=sim

  cam3:
    <<: *ros
    hostname: cam3
    environment:
      <<: *ros-env
      ROS_HOSTNAME: cam3
    command: roslaunch kitchen_bringup camera_pipeline.launch camera:=cam3 source:=sim
