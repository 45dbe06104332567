#!/usr/bin/env bash
# run_node.sh PKG EXE [ARGS...]: 'ros2 run PKG EXE ARGS' when the ros2 CLI exists,
# otherwise the very executable it would run, found through the ament index.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 PKG EXE [ARGS...]" >&2; exit 2; }
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
pkg="$1"; exe="$2"; shift 2
if command -v ros2 >/dev/null 2>&1; then
  exec ros2 run "$pkg" "$exe" "$@"
fi
prefix="$(python -c 'import sys; from ament_index_python.packages import get_package_prefix; print(get_package_prefix(sys.argv[1]))' "$pkg" 2>/dev/null)" \
  || { echo "error: package '$pkg' not found in the ament index" >&2; exit 1; }
[ -x "$prefix/lib/$pkg/$exe" ] || { echo "error: no executable '$exe' in package '$pkg' ($prefix/lib/$pkg)" >&2; exit 1; }
exec "$prefix/lib/$pkg/$exe" "$@"
