# Sourced first by every script in scripts/: the opening they share, then the ROS helpers of the
# ones that run the whole system. Needs nothing but bash and coreutils, so that scripts/setup runs
# on a machine with nothing installed.
#   script_start NAME    $script_name for messages, $root (the workspace), and Debian's Python:
#                        ROS Python never runs on a pyenv/venv python3 earlier on PATH
#   fail MESSAGE         "NAME: MESSAGE" on stderr, exit 1
#   require_root WHY     fail unless root
#   parse_options ARGS   the script's options from $option_kind (option -> flag, value, file:
#                        an existing file, or path: absolute, need not exist), each into the
#                        variable named after it (--first-seed -> $first_seed); at most
#                        $max_arguments other arguments into $arguments; -h/--help prints $help
#   ros_workspace        set up (when devel/ is missing or older than the C++ sources) and source it
#   ros_own_master       ROS_MASTER_URI on a free port, in $port: never disturb (or depend on)
#                        a running ROS system
#   quiet_launch_end     stderr filter: drops blank lines and roslaunch's banner for the node
#                        whose normal end stops the launch (required="true")

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

script_start() {
  script_name=$1
  export PATH=/usr/sbin:/usr/bin:/sbin:/bin:$PATH
  unset PYTHONHOME PYTHONPATH VIRTUAL_ENV
}

fail() {
  echo "$script_name: $*" >&2
  exit 1
}

require_root() {
  [ "$(id -u)" -eq 0 ] || fail "needs root ($1)"
}

parse_options() {
  declare -p option_kind >/dev/null 2>&1 || declare -gA option_kind=()   # a script without options
  arguments=()
  while [ $# -gt 0 ]; do
    local option=$1
    case "$option" in
      -h|--help) printf '%s\n' "$help"; exit 0 ;;
      --*) [ -n "${option_kind[$option]:-}" ] || fail "unknown option '$option' (see --help)" ;;
      *) [ "${#arguments[@]}" -lt "${max_arguments:-0}" ] || fail "unexpected argument '$option' (see --help)"
         arguments+=("$option"); shift; continue ;;
    esac
    local kind=${option_kind[$option]} name=${option#--}
    name=${name//-/_}
    if [ "$kind" = flag ]; then
      printf -v "$name" true
      shift
      continue
    fi
    [ $# -ge 2 ] || fail "$option needs a value"
    case "$kind" in
      file) [ -f "$2" ] || fail "$option: file '$2' not found"
            printf -v "$name" '%s' "$(realpath "$2")" ;;
      path) printf -v "$name" '%s' "$(realpath -m "$2")" ;;
      value) printf -v "$name" '%s' "$2" ;;
      *) fail "option $option is declared as '$kind' (flag, value, file or path)" ;;
    esac
    shift 2
  done
}

ros_workspace() {
  if [ ! -f "$root/devel/setup.bash" ] || [ -n "$(find "$root/src" -newer "$root/devel/setup.bash" -name '*.cpp' -print -quit)" ]; then
    "$root/scripts/setup"
  fi
  # devel/setup.bash reads unset variables: source it without -u, then restore the caller's setting.
  local nounset=0
  [[ $- == *u* ]] && nounset=1
  set +u
  # shellcheck disable=SC1091
  source "$root/devel/setup.bash"
  [ "$nounset" -eq 0 ] || set -u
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
