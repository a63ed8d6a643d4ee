#!/usr/bin/env bash
# The test command: installs what is missing, builds everything (host with ASan/UBSan, warnings
# as errors, the AVR firmware) in build-test/, and runs every CTest test.
#   bash scripts/test.sh            every test (what CI runs)
#   bash scripts/test.sh --quick    the unit tests only (label unit; tests/CMakeLists.txt says
#                                   what each label means): a couple of minutes once built
# Any other argument goes to ctest as it is, e.g. -R Scan, -L integration, -LE e2e.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
ctest_args=()
for arg in "$@"; do
  case "$arg" in
    --quick) ctest_args+=(-L '^unit$') ;;
    *) ctest_args+=("$arg") ;;
  esac
done
bash scripts/install-deps.sh
cmake -S . -B build-test -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSCANNER_SANITIZE=ON -DSCANNER_WERROR=ON >/tmp/scanner-configure-test.log 2>&1 \
  || { cat /tmp/scanner-configure-test.log; exit 1; }
cmake --build build-test
# The Khronos glTF validator for the mesh tests, from the npm registry; they skip without it.
validator=build-test/npm/node_modules/gltf-validator/index.js
if [ ! -f "$validator" ] && command -v npm >/dev/null; then
  npm install --prefix build-test/npm --no-audit --no-fund gltf-validator@2.0.0-dev.3.10 \
    >/tmp/scanner-npm.log 2>&1 || echo "test.sh: gltf-validator not installed (/tmp/scanner-npm.log)"
fi
# Two cores: one test per core; the long end-to-end tests carry their own timeouts.
ctest --test-dir build-test --output-on-failure -j 2 "${ctest_args[@]}"
