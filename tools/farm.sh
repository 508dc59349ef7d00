#!/usr/bin/env bash
# Runs a manifest of bakes and renders (format: farm/MANIFEST.md) as Slurm array jobs or on this
# machine, and tells where each task stands:
#
#   tools/farm.sh submit MANIFEST [--engine slurm|local] [--jobs N]
#   tools/farm.sh status MANIFEST [--json] [--wait] [--interval S]
#   tools/farm.sh cancel MANIFEST
#
# Exit codes: 0 done, 1 a task failed, 2 usage, 3 bad input (nothing submitted), 4 Slurm unreachable
# or refusing (nothing submitted), 5 (status) still running. See README.md, "Many bakes and renders".
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# The system's Python (the tasks' runners use it too): a pyenv shim would put its own Python first on
# PATH, and the Blender the tasks start would then load that Python's library instead of its own.
python=/usr/bin/python3
[[ -x $python ]] || python=$(command -v python3)
PYTHONPATH="$root/farm${PYTHONPATH:+:$PYTHONPATH}" exec "$python" -m dancevo_farm "$@"
