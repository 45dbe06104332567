#!/usr/bin/env bash
# The test command: set-up, then every unit test (src/*/test) and integration test (tests/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
source "$root/scripts/env.sh"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$(( ($$ % 100) + 1 ))}"
cd "$root"
exec python -m pytest -q -p no:cacheprovider src/*/test tests "$@"
