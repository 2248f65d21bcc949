#!/usr/bin/env bash
# Installs the Debian packages this project needs, and only those that are missing.
# Idempotent: a second run installs nothing and does not touch apt. Called by `make setup`.
set -euo pipefail

packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libsuitesparse-dev libhdf5-dev hdf5-tools libgsl-dev libyaml-cpp-dev libssl-dev
  nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  slurm-wlm munge    # the cluster suite (tests/slurm) runs a one-node Slurm; clusters run srun
  lammps             # tests/interchange and tests/stages check the data files against real LAMMPS (~30 s)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi

echo "setup: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: these packages are missing and installing them needs root: ${missing[*]}" >&2
  echo "setup: run 'sudo make setup' once, or install them with apt-get" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
