# Source this file: the project's environment (venv, ROS 2 Jazzy, the built workspace).
_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
set +u
[ -f /opt/ros/jazzy/setup.bash ] && source /opt/ros/jazzy/setup.bash
source "$_root/.venv/bin/activate"
source "$_root/install/setup.bash"
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
export FASTRTPS_DEFAULT_PROFILES_FILE="${FASTRTPS_DEFAULT_PROFILES_FILE:-$_root/scripts/fastdds.xml}"
export PYTHONUNBUFFERED=1
unset _root
