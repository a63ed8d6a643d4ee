#!/usr/bin/env bash
# Checks that every tracked C and C++ source (*.h *.hpp *.c *.cpp) is formatted as .clang-format
# says: clang-format --dry-run --Werror, then names the files that are not and how to fix them.
# CTest runs it as format.clang_format (label unit). CLANG_FORMAT picks the program.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null; then
  echo "check-format: $clang_format not found (Debian package clang-format; scripts/install-deps.sh installs it)" >&2
  exit 1
fi
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "check-format: $root is not a git work tree (the files to check are git's tracked ones)" >&2
  exit 1
fi

# Nothing in the tree is vendored. A vendored folder would be left out here with a pathspec
# such as ':(exclude)third_party/'.
exclude=()
files=()
while IFS= read -r -d '' f; do
  # A file deleted in the work tree but still in the index is skipped.
  if [ -f "$f" ]; then files+=("$f"); fi
done < <(git ls-files -z -- '*.h' '*.hpp' '*.c' '*.cpp' "${exclude[@]}")
if [ ${#files[@]} -eq 0 ]; then
  echo "check-format: no C or C++ files tracked" >&2
  exit 1
fi

# One run over every file; each place that is off is reported as
# FILE:LINE:COL: error: code should be clang-formatted [-Wclang-format-violations]
status=0
report=$("$clang_format" --dry-run --Werror "${files[@]}" 2>&1) || status=$?
if [ "$status" -eq 0 ]; then
  echo "check-format: all ${#files[@]} files are formatted as .clang-format says ($("$clang_format" --version))"
  exit 0
fi
off=$(grep -E '^[^:]+:[0-9]+:[0-9]+: error: .*\[-Wclang-format-violations\]' <<<"$report" \
  | cut -d: -f1 | sort | uniq -c | awk '{printf "  %s (%d place%s)\n", $2, $1, $1 == 1 ? "" : "s"}' || true)
if [ -z "$off" ]; then
  # Not a formatting difference: a bad .clang-format, an unreadable file, ...
  echo "$report" >&2
  echo "check-format: $clang_format failed (exit status $status) without naming a file that is off" >&2
  exit 1
fi
echo "check-format: $(wc -l <<<"$off") of ${#files[@]} files are not formatted as .clang-format says:"
echo "$off"
echo "Fix each with: clang-format -i FILE   (see the changes first with: clang-format FILE | diff FILE -)"
echo "Every file at once: git ls-files -z -- '*.h' '*.hpp' '*.c' '*.cpp' | xargs -0 clang-format -i"
exit 1
