# The kitchen system over several hosts (ROS multi-machine): a ROS master, one
# container per camera pipeline with its own camera (simulated here: each renders
# its camera at the core's /clock, so that the clouds never leave the container),
# and the core (ground truth and clock, dispatcher, A2SN action recognition).
# Every container runs the image of docker/Dockerfile. The same layout as
# scripts/multihost, which runs it in network namespaces (`scripts/multihost
# --layout` prints its commands; test_multihost.py checks that both agree).
# On real hosts, put each service on its machine (a swarm placement, or this file
# per machine with only its service and `network_mode: host`, every host naming
# the others in /etc/hosts) and replace source:=sim by source:=kinect2 with
# kinect2_bridge on each camera host.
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
    hostname: master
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
    command: roslaunch kitchen_bringup core.launch cameras_apart:=true source:=sim task:=coffee seed:=3

  cam1:
    <<: *ros
    hostname: cam1
    environment:
      <<: *ros-env
      ROS_HOSTNAME: cam1
    command: roslaunch kitchen_bringup camera_pipeline.launch camera:=cam1 input_here:=true source:=sim task:=coffee seed:=3

  cam2:
    <<: *ros
    hostname: cam2
    environment:
      <<: *ros-env
      ROS_HOSTNAME: cam2
    command: roslaunch kitchen_bringup camera_pipeline.launch camera:=cam2 input_here:=true source:=sim task:=coffee seed:=3

  cam3:
    <<: *ros
    hostname: cam3
    environment:
      <<: *ros-env
      ROS_HOSTNAME: cam3
    command: roslaunch kitchen_bringup camera_pipeline.launch camera:=cam3 input_here:=true source:=sim task:=coffee seed:=3
