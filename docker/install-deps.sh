#!/usr/bin/env bash
# Installs every Debian 12 package that vlpg-nav's build, tests and benchmarks need.
# The README, .ci/run and docker/Dockerfile all call this one script.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git ca-certificates
  libeigen3-dev zlib1g-dev libxxhash-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libnlopt-cxx-dev
  libsqlite3-dev sqlite3
  libboost-dev libboost-system-dev
  nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-format clang-tidy
  clang-14 libfuzzer-14-dev libclang-rt-14-dev
  docker-compose
  libfaiss-dev libopenblas-dev liblapack-dev
  chromium nodejs
  wrk
)
# npm for the dashboard's browser tests; a nodejs build that bundles npm (NodeSource) conflicts
# with Debian's npm package, so it is asked for only when no npm is on the PATH.
command -v npm > /dev/null || packages+=(npm)
# Runtime-only mode for the slim Docker stage: VLPG_DEPS=runtime.
if [[ "${VLPG_DEPS:-build}" == "runtime" ]]; then
  packages=(ca-certificates libopencv-core406 libopencv-imgproc406 libopencv-imgcodecs406
            libnlopt-cxx0 libsqlite3-0 curl)
fi

sudo_cmd=()
if [[ "$(id -u)" -ne 0 ]]; then sudo_cmd=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all ${#packages[@]} packages present"
fi
