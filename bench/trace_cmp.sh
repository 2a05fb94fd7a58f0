#!/bin/sh
# trace_cmp.sh - two copies of rtri.h against Embree, each in a trace_ab
# binary of its own (bench/trace_ab.c without -DTA_BASE), the two binaries
# run alternately ROUNDS times; prints per mesh and ray set the median over
# the rounds of each copy's "x embree" median and their ratio (B / A: > 1,
# B is faster).  Why not trace_ab's own "x base": two identical copies
# linked into one binary differ by up to 4% there (code placement), a bias
# the same copy in a binary of its own does not have; Embree, the same code
# in both, is the yardstick.  Not part of the CMake build; needs gcc and
# libembree3.
#   bench/trace_cmp.sh DIR_A DIR_B [ROUNDS [MESH...]]
# DIR_A, DIR_B: directories holding an rtri.h (e.g. include, and one with
# `git show REV:include/rtri.h > DIR/rtri.h`); ROUNDS 3; MESH as trace_ab's
# (default: data/meshes/spot.obj).  Flags: $CFLAGS or -O3 -march=native.
set -e
here=$(cd "$(dirname "$0")/.." && pwd)
a=$(cd "$1" && pwd)
b=$(cd "$2" && pwd)
rounds=${3:-3}
[ $# -ge 3 ] && shift 3 || shift $#
meshes=${*:-$here/data/meshes/spot.obj}
flags=${CFLAGS:--O3 -march=native}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for side in a b; do
    eval dir=\$$side
    gcc -std=c99 $flags -ffp-contract=off -DTA_OBJECT=cur -I"$dir" -c "$here/bench/trace_ab.c" -o "$work/$side.o"
    gcc -std=c99 $flags -ffp-contract=off -I"$here/include" -I"$here/tools" -I"$here/bench" \
        "$here/bench/trace_ab.c" "$work/$side.o" -o "$work/ab_$side" -lembree3 -lm
done
i=0
while [ $i -lt "$rounds" ]; do
    for side in a b; do
        # "MESH SET rtri T ns embree T ns x embree MEDIAN [...]": field 11
        "$work/ab_$side" --reps 11 $meshes | awk -v s=$side '{ n = split($1, p, "/"); print s, p[n], $2, $11 }' >> "$work/out"
    done
    i=$((i + 1))
done
awk '
    { key = $2 " " $3; if (!(key in seen)) { seen[key] = 1; order[++n] = key } v[key, $1, ++c[key, $1]] = $4 }
    function median(key, s,    k, m, t, i, j, x) {
        m = c[key, s]
        for (i = 1; i <= m; i++) x[i] = v[key, s, i]
        for (i = 2; i <= m; i++) for (j = i; j > 1 && x[j - 1] > x[j]; j--) { t = x[j]; x[j] = x[j - 1]; x[j - 1] = t }
        return m % 2 ? x[(m + 1) / 2] : (x[m / 2] + x[m / 2 + 1]) / 2
    }
    END {
        printf "%-34s %8s %8s %7s\n", "mesh set", "A", "B", "B/A"
        for (i = 1; i <= n; i++) {
            ma = median(order[i], "a"); mb = median(order[i], "b")
            printf "%-34s %8.3f %8.3f %7.3f\n", order[i], ma, mb, mb / ma
        }
    }' "$work/out"
