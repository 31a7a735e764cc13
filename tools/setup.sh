#!/usr/bin/env bash
# Installs every Debian 12 package this project needs. Idempotent: when all
# packages are present it only runs dpkg-query and exits (well under a second).
set -euo pipefail

PACKAGES=(
  bazel-bootstrap bazel-rules-java bazel-rules-proto bazel-skylib
  libmujoco-dev libceres-dev libompl-dev libabsl-dev libprotobuf-dev
  protobuf-compiler libeigen3-dev libgtest-dev libbenchmark-dev
  libtorch-dev libopenblas0-pthread libyaml-cpp-dev nlohmann-json3-dev
  libpng-dev libtbb-dev libstb-dev python3-matplotlib
  slurm-wlm munge
  clang-14 libclang-rt-14-dev  # bazel --config=fuzz (tools/libfuzz.sh)
)

missing=()
for pkg in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  if [[ "$status" != "install ok installed" ]]; then
    missing+=("$pkg")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "setup: installing ${#missing[@]} missing package(s): ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
