#!/usr/bin/env bash
# run_fuzz.sh [SECONDS] - build fuzz_rtri.c with clang and libFuzzer
# (-fsanitize=fuzzer,address,undefined) and fuzz every rtri routine for
# SECONDS (default 60), starting from the seed corpus in tests/fuzz/corpus.
# RTRI_FUZZ_FLAGS adds compile flags (e.g. "-mavx2 -mfma" for the batch
# queries' AVX2 path; the default build takes the portable path); each set of
# flags gets its own build folder.
# New interesting inputs go to build/fuzz/corpus (the repository's corpus is
# only read).  A crash leaves build/fuzz/crash-* and exits non-zero: copy that
# file into tests/fuzz/corpus/ and the fuzz_replay CTest test replays it in
# every build from then on.
set -euo pipefail
cd "$(dirname "$0")/../.."
secs="${1:-60}"
cc=""
for c in "${CLANG:-}" clang clang-14 clang-15 clang-16 clang-17 clang-18; do
  if [ -n "$c" ] && command -v "$c" >/dev/null 2>&1; then cc="$c"; break; fi
done
if [ -z "$cc" ]; then
  echo "run_fuzz.sh: clang not found (set CLANG=...): skipped" >&2
  exit 0
fi
flags="${RTRI_FUZZ_FLAGS:-}"
dir=build/fuzz
if [ -n "$flags" ]; then dir="build/fuzz-$(printf '%s' "$flags" | tr -c 'a-zA-Z0-9' '_')"; fi
mkdir -p "$dir/corpus"
# shellcheck disable=SC2086 # the flags are words
if ! "$cc" -g -O1 -std=c99 -Wall -Wextra -Wpedantic -Wshadow -Werror $flags \
     -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
     -Iinclude tests/fuzz/fuzz_rtri.c -o "$dir/rtri_fuzz" -lm; then
  echo "run_fuzz.sh: $cc could not build the libFuzzer target (is libclang-rt-*-dev installed?)" >&2
  exit 1
fi
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$dir/rtri_fuzz" -max_total_time="$secs" -max_len=256 -timeout=10 \
  -artifact_prefix="$dir/" "$dir/corpus" tests/fuzz/corpus
