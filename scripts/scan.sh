#!/usr/bin/env bash
# The main job: installs what is missing, builds scanhost and the firmware in build/, and runs it.
# Until the capture and reconstruction issues land this is `scanhost selfcheck`, which reports
# which parts of the scanner and which external tools are present.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/tmp/scanner-configure.log 2>&1 \
  || { cat /tmp/scanner-configure.log; exit 1; }
cmake --build build
exec build/host/scanhost selfcheck "$@"
