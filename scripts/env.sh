# Source this file: the project's environment (venv, ROS 2 Jazzy, the built workspace).
_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
set +u
[ -f /opt/ros/jazzy/setup.bash ] && source /opt/ros/jazzy/setup.bash
source "$_root/.venv/bin/activate"
source "$_root/install/setup.bash"
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
export FASTRTPS_DEFAULT_PROFILES_FILE="${FASTRTPS_DEFAULT_PROFILES_FILE:-$_root/scripts/fastdds.xml}"
export PYTHONUNBUFFERED=1
# OpenBLAS picks its kernels by CPU, and an AVX-512 machine sums a matrix product in another order
# than an AVX2 one: pinned, a flight's floating point is the same on every x86-64 machine with AVX2
# (the navigation replay reproduces a fixture recorded on another machine bit for bit).
export OPENBLAS_CORETYPE="${OPENBLAS_CORETYPE:-Haswell}"
unset _root
