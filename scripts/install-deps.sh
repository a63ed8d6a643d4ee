#!/usr/bin/env bash
# Installs every Debian 12 package that the build, the tests and the main job need.
# Idempotent: silent and quick when everything is present. Uses sudo when not root.
set -euo pipefail

# One package list for the whole project; keep it sorted by purpose.
packages=(
  # build
  cmake g++ ninja-build pkg-config git ca-certificates
  # firmware cross build, flashing and the simulator harness
  gcc-avr avr-libc binutils-avr avrdude simavr libsimavr-dev libelf-dev
  # host hardware paths
  libserialport-dev libgpiod-dev libgphoto2-dev
  # vision and reconstruction
  libopencv-dev libjpeg-dev colmap libpcl-dev libeigen3-dev libnanoflann-dev libtbb-dev
  # the turntable bundle adjustment
  libceres-dev
  # meshes: the files (STL, GLB, OBJ, PLY) and the web copy's simplification
  libassimp-dev libmeshoptimizer-dev
  # the report: three.js, inlined into report.html at build time; its animated WebP
  libjs-three libwebp-dev
  # small host libraries
  libcli11-dev libspdlog-dev libfmt-dev libtomlplusplus-dev nlohmann-json3-dev
  # tests, fuzzing and benchmarks; chromium opens the report headless (WebGL on SwiftShader)
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev chromium
  # the format check (scripts/check-format.sh, CTest format.clang_format)
  clang-format
  # mechanics: render the printable parts (MCAD gears) to STL, check they are closed manifolds,
  # read the wiring and BOM tables (~23 MB)
  openscad openscad-mcad admesh libcsv-dev
)

# Node.js for the Khronos glTF validator the mesh tests run (npm's gltf-validator): Debian's,
# unless the machine has its own.
command -v npm >/dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "install-deps: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# An empty package list means apt-get update never ran on this machine.
if ! compgen -G "/var/lib/apt/lists/*_Packages" >/dev/null; then
  "${sudo_cmd[@]}" apt-get update -qq
fi
# One call, no recommends: libpcl-dev alone would pull in gigabytes of optional packages.
if ! "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/install-deps.log 2>&1; then
  # A stale package list gives 404s; refresh once and retry.
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/install-deps.log 2>&1 || {
    tail -n 30 /tmp/install-deps.log >&2
    echo "install-deps: apt-get install failed (full log: /tmp/install-deps.log)" >&2
    exit 1
  }
fi
echo "install-deps: done"
