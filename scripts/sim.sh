#!/usr/bin/env bash
# The main job: set-up, then the corridor mission with every node as its own process.
# ./scripts/sim.sh [--scene NAME] [--seed N] [--duration S] [--vision-period S] [--resolution WxH] [--out DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
source "$root/scripts/env.sh"
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
exec python -m corridor_bringup.mission --run-node "$root/scripts/run_node.sh" "$@"
