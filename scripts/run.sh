#!/usr/bin/env bash
# The main job: build, then plan and fly the default course, export its mission and render it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DSLALOM_BUILD_TESTS=OFF >/dev/null
cmake --build build/release --target slalom slalom-studio
course=assets/courses/default.course.json
out=out/default
mkdir -p "$out"
status=0
./build/release/app/slalom plan "$course" --out "$out" || status=$?
if ./build/release/app/slalom help | grep -q '^  render'; then
  ./build/release/app/slalom render "$course" --out "$out/view.png" --size 1280x720
fi
echo "results in $out/ (slalom plan exit status $status)"
exit "$status"
