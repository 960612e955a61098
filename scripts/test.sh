#!/usr/bin/env bash
# Every test: the full build with its tests (GUI tests under xvfb-run), then planning/ and scene/ again
# under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh --test
jobs=$(nproc)

# RelWithDebInfo without the debug info: keeps the clean 2-core CI build short.
# -O2: GCC 12 at -O3 raises a false -Wrestrict inside libstdc++ (GCC PR 105329), which -Werror stops on.
opt=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" -DSLALOM_WERROR=ON)
cmake -S . -B build/test -G Ninja "${opt[@]}" >/dev/null
cmake --build build/test -j "$jobs"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir build/test --output-on-failure -j "$jobs"

# The sanitizer pass: -O1 (ASan's advice; builds faster), no ui/, the test code itself not instrumented,
# and of the CLI's tests only those that feed it bad input (tests/CMakeLists.txt): memory errors show on the
# same code paths in planning's and scene's own tests, and the course-flying CLI suites took half of this
# pass (9.4 min of a CI run when it still flew the stress courses). It also leaves out one lattice test
# that checks A* against Dijkstra at the F-16's thin layers (the first pass runs it; 16 s there).
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" -DSLALOM_WERROR=ON \
  -DSLALOM_BUILD_UI=OFF -DSLALOM_SANITIZE=ON >/dev/null
cmake --build build/asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/asan --output-on-failure -j "$jobs" -E '^GlobalSearch\.AStarMatchesDijkstraWithAShallowClimbLimit$'
