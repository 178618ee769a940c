#!/usr/bin/env bash
# Installs the Debian packages lagat needs, only those that are missing.
# Idempotent; runs as root or through sudo.
#   scripts/install-deps.sh            build + test dependencies
#   scripts/install-deps.sh --slurm    also Slurm and munge (scripts/slurm/local-cluster.sh,
#                                      tests/cluster/slurm_test.sh, which calls it)
#   scripts/install-deps.sh --peers    also what bench/peers.sh needs: Boost for MAPF-LNS2
#                                      and TACKLE, GNU time for peak RSS (docs/peers.md)
set -euo pipefail

PKGS=(
  cmake g++ make pkg-config git clang-format
  clang libclang-rt-14-dev
  libtorch-dev libopenblas0-pthread
  libhdf5-dev libeigen3-dev libtbb-dev
  libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev libxxhash-dev
  libgtest-dev
  python3 python3-h5py python3-numpy python3-matplotlib
  python3-dev pybind11-dev python3-pytest python3-venv python3-setuptools python3-wheel
)
case "${1:-}" in
  --slurm) PKGS=(slurmctld slurmd slurm-client munge) ;;
  --peers) PKGS+=(libboost-program-options-dev libboost-filesystem-dev libboost-system-dev time) ;;
  "") ;;
  *) echo "usage: $0 [--slurm|--peers]" >&2; exit 64 ;;
esac

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1
  fi
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
