#!/usr/bin/env bash
# The main job: installs what is missing, builds scanhost and the firmware in build/ (Release),
# then scans 80 evenly spaced images and reconstructs the cleaned, coloured point cloud. With a
# board plugged in (`scanhost ports` marks it) it scans the real turntable; otherwise the built-in
# simulator (`--sim`: the firmware core on a virtual turntable, the virtual camera on the bunny).
# Extra arguments go to `scanhost scan` (e.g. --camera opencv --camera-source 0).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSCANNER_BUILD_TESTS=OFF >/tmp/scanner-configure.log 2>&1 \
  || { cat /tmp/scanner-configure.log; exit 1; }
cmake --build build
build/host/scanhost selfcheck
# A dated folder under scans/ unless the arguments name one (--out DIR or --resume DIR).
folder=(--out "scans/scan-$(date +%Y%m%d-%H%M%S)")
for arg in "$@"; do
  case "$arg" in --out | --out=* | --resume | --resume=*) folder=() ;; esac
done
mkdir -p scans
if build/host/scanhost ports | grep -q "likely board"; then
  exec build/host/scanhost scan --images 80 "${folder[@]}" "$@"
fi
echo "scan.sh: no board plugged in: scanning the built-in simulator"
exec build/host/scanhost scan --sim --images 80 "${folder[@]}" "$@"
