#!/usr/bin/env bash
# Campaigns: set-up, then every flight of a spec's grid, in parallel on a Dask cluster.
# ./scripts/campaign.sh SPEC.yaml [--workers N] [--address ADDR] [--out DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
source "$root/scripts/env.sh"
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
exec python -m corridor_bringup.campaign --root "$root" "$@"
