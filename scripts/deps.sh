#!/usr/bin/env bash
# Installs the Debian 12 packages Slalom Studio needs; does nothing when all are present.
#   bash scripts/deps.sh          what building and running the programs needs (scripts/run.sh)
#   bash scripts/deps.sh --test   that, and what the tests need (scripts/test.sh, CI)
#
# Programs the tests run, and where each comes from (keep this list whole when a test starts another):
#   slalom, slalom-bench      built by the project
#   xvfb-run                  xvfb (with xauth): the GUI tests and ctest under a virtual display
#   node                      nodejs + npm: tests/tools/node reads our glTF (gltf-validator), KML (togeojson)
#                             and JUnit XML (junit2json, fast-xml-parser)
#   git                       git: the --version test compares the revision with the checkout's
#   script                    bsdutils (Essential): the progress tests give the CLI a terminal
#   cpack, dpkg-deb           cmake and dpkg (Essential): the installed_deb test builds and unpacks the .deb;
#   dpkg-shlibdeps, strip     dpkg-dev and binutils (build-essential): cpack's Depends and stripping
#   file                      file: cpack runs it to find the binaries whose libraries make the Depends
#   gzip                      gzip (Essential): the build compresses the man page
#   desktop-file-validate     desktop-file-utils: the installed_deb test checks the menu entry
#   sh, env, cmake, ctest     the base system and cmake
set -euo pipefail
case "${1:-}" in
  "") with_tests=0 ;;
  --test) with_tests=1 ;;
  *) echo "usage: scripts/deps.sh [--test]" >&2; exit 2 ;;
esac

packages=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-charts-dev libgl-dev libegl-dev libgl1-mesa-dri libegl-mesa0
  libxkbcommon-dev libeigen3-dev libassimp-dev zlib1g-dev liboctomap-dev nlohmann-json3-dev
)
if ((with_tests)); then
  # OMPL is the tests' and benchmarks' reference planner, never linked by the product.
  packages+=(
    libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth desktop-file-utils file
    libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  )
  command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if ((with_tests)); then
  node_tools="$(dirname "$0")/../tests/tools/node"
  # npm records what it installed in node_modules/.package-lock.json: reinstall when the lock file is newer.
  if [ ! -f "$node_tools/node_modules/.package-lock.json" ] || [ "$node_tools/package-lock.json" -nt "$node_tools/node_modules/.package-lock.json" ]; then
    (cd "$node_tools" && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
