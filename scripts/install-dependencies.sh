#!/usr/bin/env bash
# Installs the Debian 12 packages CapsuleFT needs, only those missing.
# Idempotent: a second run installs nothing and needs no network.
set -euo pipefail

packages=(
  cmake g++ make ccache pkg-config
  libdeal.ii-dev      # deal.II 9.4 with Trilinos, p4est, PETSc, MPI, HDF5
  libeigen3-dev libgtest-dev libhdf5-dev libfftw3-dev liblapack-dev
  openmpi-bin
  procps              # pkill in the kill-and-resume test
  python3 python3-matplotlib python3-numpy
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all packages present."
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "install-dependencies: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
