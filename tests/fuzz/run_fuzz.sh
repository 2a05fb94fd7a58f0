#!/usr/bin/env bash
# run_fuzz.sh TARGET [SECONDS] - build one libFuzzer target with clang
# (-fsanitize=fuzzer,address,undefined) and fuzz it for SECONDS (default 60),
# starting from its seed corpus.  TARGET:
#   rtri  tests/fuzz/fuzz_rtri.c: every rtri routine, each batch query bit
#         for bit against the scalar loop (corpus tests/fuzz/corpus)
#   bvh   tests/bvh/fuzz_bvh.c: the BVH's build and query against the
#         brute-force batch (corpus tests/bvh/corpus)
#   mesh  tests/loaders/fuzz_mesh.c: the mesh loaders of tools/mesh.h
#         (corpus tests/loaders/corpus)
# RTRI_FUZZ_FLAGS adds compile flags (e.g. "-mavx2 -mfma" for the AVX2 batch,
# box and leaf paths; the default build takes the portable path); each set of
# flags gets its own build folder, build/fuzz-TARGET[-FLAGS].
# New interesting inputs go to that folder's corpus/ (the repository's corpus
# is only read).  A crash leaves crash-* there and exits non-zero: copy that
# file into the target's corpus and its replay test (fuzz_replay,
# fuzz_bvh_replay) replays it in every build from then on.
set -euo pipefail
cd "$(dirname "$0")/../.."
usage="usage: run_fuzz.sh rtri|bvh|mesh [SECONDS]"
[ $# -ge 1 ] || { echo "$usage" >&2; exit 2; }
target=$1
secs="${2:-60}"
case $target in
rtri) src=tests/fuzz/fuzz_rtri.c corpus=tests/fuzz/corpus max_len=256 timeout=10 ;;
bvh) src=tests/bvh/fuzz_bvh.c corpus=tests/bvh/corpus max_len=1024 timeout=10 ;;
mesh) src=tests/loaders/fuzz_mesh.c corpus=tests/loaders/corpus max_len=2048 timeout=5 ;;
*) echo "$usage" >&2; exit 2 ;;
esac
cc=""
for c in "${CLANG:-}" clang clang-14 clang-15 clang-16 clang-17 clang-18; do
  if [ -n "$c" ] && command -v "$c" >/dev/null 2>&1; then cc="$c"; break; fi
done
if [ -z "$cc" ]; then
  echo "run_fuzz.sh: clang not found (set CLANG=...): skipped" >&2
  exit 0
fi
flags="${RTRI_FUZZ_FLAGS:-}"
dir=build/fuzz-$target
if [ -n "$flags" ]; then dir="$dir-$(printf '%s' "$flags" | tr -c 'a-zA-Z0-9' '_')"; fi
mkdir -p "$dir/corpus"
# shellcheck disable=SC2086 # the flags are words
if ! "$cc" -g -O1 -std=c99 -Wall -Wextra -Wpedantic -Wshadow -Werror $flags \
     -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
     -Iinclude "$src" -o "$dir/fuzz_$target" -lm; then
  echo "run_fuzz.sh: $cc could not build $src (is libclang-rt-*-dev installed?)" >&2
  exit 1
fi
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$dir/fuzz_$target" -max_total_time="$secs" -max_len="$max_len" -timeout="$timeout" \
  -artifact_prefix="$dir/" "$dir/corpus" "$corpus"
