# Sourced by the scripts that run the whole system (demo, soak, screenshot): sets the
# workspace up if needed, enters its ROS environment, and gives the run a master of its own.
#   ros_workspace ROOT   set up (when devel/ is missing or older than the C++ sources) and source it
#   ros_own_master       ROS_MASTER_URI on a free port, in $port: never disturb (or depend on)
#                        a running ROS system
#   quiet_launch_end     stderr filter: drops blank lines and roslaunch's banner for the node
#                        whose normal end stops the launch (required="true")

ros_workspace() {
  local root=$1
  if [ ! -f "$root/devel/setup.bash" ] || [ -n "$(find "$root/src" -newer "$root/devel/setup.bash" -name '*.cpp' -print -quit)" ]; then
    "$root/scripts/setup"
  fi
  export PATH=/usr/sbin:/usr/bin:/sbin:/bin:$PATH
  unset PYTHONHOME PYTHONPATH VIRTUAL_ENV
  set +u
  source "$root/devel/setup.bash"
  set -u
  export ROS_HOME=${ROS_HOME:-$root/build/ros_home}
}

ros_own_master() {
  port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI=http://localhost:$port
}

quiet_launch_end() {
  local esc=$'\e'
  grep --line-buffered -v -E "^\s*\$|REQUIRED process \[[a-z_]+(monitor|snapshot)-[0-9]+\] has died|process has finished cleanly|^log file: .*(monitor|snapshot)-[0-9]+|^Initiating shutdown!|^($esc\[[0-9;]*m)?=+($esc\[0m)?\$"
}
