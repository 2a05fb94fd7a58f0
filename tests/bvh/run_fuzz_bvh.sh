#!/usr/bin/env bash
# run_fuzz_bvh.sh [SECONDS] - build fuzz_bvh.c with clang and libFuzzer
# (-fsanitize=fuzzer,address,undefined) and fuzz the BVH's build and query
# for SECONDS (default 60) from tests/bvh/corpus.  RTRI_FUZZ_FLAGS adds
# compile flags (e.g. "-mavx2 -mfma" for the AVX2 box tests).  New inputs go
# to build/fuzz-bvh*/corpus; a crash leaves crash-* there and exits non-zero
# (copy it into tests/bvh/corpus/ and fuzz_bvh_replay replays it).
set -euo pipefail
cd "$(dirname "$0")/../.."
secs="${1:-60}"
cc=""
for c in "${CLANG:-}" clang clang-14 clang-15 clang-16 clang-17 clang-18; do
  if [ -n "$c" ] && command -v "$c" >/dev/null 2>&1; then cc="$c"; break; fi
done
if [ -z "$cc" ]; then
  echo "run_fuzz_bvh.sh: clang not found (set CLANG=...)" >&2
  exit 1
fi
flags="${RTRI_FUZZ_FLAGS:-}"
dir=build/fuzz-bvh
if [ -n "$flags" ]; then dir="build/fuzz-bvh-$(printf '%s' "$flags" | tr -c 'a-zA-Z0-9' '_')"; fi
mkdir -p "$dir/corpus"
# shellcheck disable=SC2086 # the flags are words
"$cc" -g -O1 -std=c99 -Wall -Wextra -Wpedantic -Wshadow -Werror $flags \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -Iinclude tests/bvh/fuzz_bvh.c -o "$dir/fuzz_bvh" -lm
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$dir/fuzz_bvh" -max_total_time="$secs" -max_len=1024 -timeout=10 \
  -artifact_prefix="$dir/" "$dir/corpus" tests/bvh/corpus
