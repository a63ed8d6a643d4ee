#!/usr/bin/env bash
# `scanhost reconstruct` as a user meets Ctrl-C, SIGTERM and a full disk, on the real binary:
# an interrupt stops the stage at once, says "interrupted" and exits 130; a full disk is named
# as such; the scan folder is never changed; a folder scanhost did not make is never touched.
# Usage: reconstruct_hostile_test.sh SCANHOST WORKDIR scan|signals|foreign-out|full-disk
set -u
scanhost=$1
work=$2
mode=$3
fail() {
  echo "FAIL: $*"
  [ -f "$work/run.log" ] && tail -n 20 "$work/run.log"
  exit 1
}
digest() { (cd "$1" && sha256sum scan.json journal.jsonl images/*); }

if [ "$mode" = scan ]; then
  rm -rf "$work"
  mkdir -p "$work"
  "$scanhost" scan --sim --images 24 --sim-width 640 --sim-height 480 --no-reconstruct \
    --out "$work/scan" >"$work/scan.log" 2>&1 || fail "the simulated scan failed: $(tail -n 5 "$work/scan.log")"
  digest "$work/scan" >"$work/scan.sha256"
  exit 0
fi
before=$(cat "$work/scan.sha256")

# Starts a reconstruction, waits for `marker` in its output, sends `signal`; checks the outcome.
interrupt_at() {
  local marker=$1 signal=$2
  "$scanhost" reconstruct "$work/scan" >"$work/run.log" 2>&1 &
  local pid=$!
  for _ in $(seq 1 600); do
    grep -q -- "$marker" "$work/run.log" && break
    kill -0 $pid 2>/dev/null || fail "reconstruct ended before '$marker'"
    sleep 0.1
  done
  grep -q -- "$marker" "$work/run.log" || fail "no '$marker' within 60 s"
  local sent=$(date +%s%N)
  kill -s "$signal" $pid
  wait $pid
  local status=$?
  local took_ms=$(( ($(date +%s%N) - sent) / 1000000 ))
  [ $status -eq 130 ] || fail "SIG$signal at '$marker': exit status $status, not 130"
  grep -q "scanhost reconstruct: interrupted" "$work/run.log" || fail "SIG$signal at '$marker': not said"
  [ $took_ms -lt 10000 ] || fail "SIG$signal at '$marker': took $took_ms ms to stop"
  [ "$(digest "$work/scan")" = "$before" ] || fail "SIG$signal at '$marker': the scan folder changed"
  echo "SIG$signal at '$marker': exit 130 after $took_ms ms, scan folder unchanged"
}
if [ "$mode" = signals ]; then
  interrupt_at "features: colmap" INT  # COLMAP is running: it is ended, not waited for
  interrupt_at "mvs: view 1/" TERM     # our own PatchMatch: stopped between sweeps
  exit 0
fi

if [ "$mode" = foreign-out ]; then
  # A COLMAP project of the user's given as --out: refused, not one file of it touched.
  project="$work/colmap-project"
  rm -rf "$project"
  mkdir -p "$project/sparse/0" "$project/masks"
  echo "the user's own" >"$project/database.db"
  echo "model" >"$project/sparse/0/cameras.bin"
  project_before=$(cd "$project" && find . -type f | sort | xargs sha256sum)
  "$scanhost" reconstruct "$work/scan" --out "$project" >"$work/run.log" 2>&1
  status=$?
  [ $status -eq 1 ] || fail "foreign --out: exit status $status, not 1"
  grep -q "holds files that scanhost did not write" "$work/run.log" || fail "foreign --out: not said"
  [ "$(cd "$project" && find . -type f | sort | xargs sha256sum)" = "$project_before" ] ||
    fail "foreign --out: the folder was changed"
  echo "foreign --out: refused, its files untouched"
  exit 0
fi

# A disk that fills: the scan copied onto a tmpfs with little room to spare.
if ! command -v mount >/dev/null || [ "$(id -u)" != 0 ]; then
  echo "SKIP: the full-disk case needs root to mount a tmpfs"
  exit 77
fi
rm -rf "$work/small"
mkdir -p "$work/small"
scan_files=(scan.json journal.jsonl images)
size_kb=$(( $(cd "$work/scan" && du -sck "${scan_files[@]}" | tail -n 1 | cut -f1) + 1024 ))
if ! mount -t tmpfs -o size=${size_kb}k tmpfs "$work/small" 2>"$work/mount.log"; then
  echo "SKIP: cannot mount a tmpfs here: $(cat "$work/mount.log")"
  exit 77
fi
trap 'umount "$work/small"' EXIT
mkdir "$work/small/scan"
(cd "$work/scan" && cp -a "${scan_files[@]}" "$work/small/scan/")
"$scanhost" reconstruct "$work/small/scan" >"$work/run.log" 2>&1
status=$?
[ $status -eq 1 ] || fail "full disk: exit status $status, not 1"
grep -q "the disk holding .* is full" "$work/run.log" || fail "full disk: not said"
grep -q "corrupt" "$work/run.log" && fail "full disk: called corrupt images"
[ "$(digest "$work/small/scan")" = "$before" ] || fail "full disk: the scan folder changed"
echo "full disk: exit 1, '$(grep -o 'the disk holding [^:]*' "$work/run.log" | head -n 1)'"
