#!/usr/bin/env bash
# The test command: set-up, lint (ruff), then every unit test (src/*/test) and integration test (tests/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
source "$root/scripts/env.sh"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
cd "$root"
ruff check --quiet .
# pytest holds a ROS domain of the machine's pool (ROS_DOMAIN_ID if set, else a free one), so
# no flight on this machine shares its graph; the sim.sh runs it starts take domains of their own.
exec python -m corridor_bringup.domain_pool python -m pytest -q -p no:cacheprovider src/*/test tests "$@"
