#!/usr/bin/env bash
# Installs heavesim's build dependencies from Debian 12 packages when missing.
# Idempotent: does nothing (and needs no network) when everything is present.
set -euo pipefail
PKGS=(g++ cmake make libsundials-dev libeigen3-dev libsuitesparse-dev
      libboost-program-options-dev libgtest-dev libgmock-dev libbenchmark-dev libyaml-cpp-dev
      nlohmann-json3-dev gnuplot-nox
      parallel)  # GNU parallel: the sweep-shard test (app/tests, CliSweep.ShardsThroughGnuParallel)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
