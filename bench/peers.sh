#!/usr/bin/env bash
# Side-by-side benchmark against lacam3, MAPF-LNS2's lns and TACKLE, built from the source
# folders you name (docs/peers.md: how to get them). Resumable; --help for the options.
#   bench/peers.sh --lacam3 DIR --lns DIR --tackle DIR [--out /tmp/lagat-peers] [--times 10,30,60]
set -euo pipefail
PY=python3; [[ -x /usr/bin/python3 ]] && PY=/usr/bin/python3
exec "$PY" "$(dirname "$0")/peers.py" "$@"
