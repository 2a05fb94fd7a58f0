#!/bin/sh
# trace_cmp.sh - how much faster copy B of rtri.h traces than copy A, on the
# bench's three ray sets (bench/trace_ab.c), measured in one process per run
# with both copies linked in, in both slot orders: binary 1 has A as trace_ab's
# "cur" copy and B as its "base", binary 2 the other way round.  Each run
# gives the median over repetitions of the per-repetition ratio of the two
# copies' times ("x base"); the binaries run alternately ROUNDS times; the
# script prints per mesh and ray set B's speed over A (> 1: B is faster) as
# each slot order measured it (medians over the rounds) and their geometric
# mean.  Why both orders: a copy's speed depends on where the linker put it
# (two identical copies in one binary differ by up to 4%); that bias flips
# sign with the order and cancels in the mean, while the two orders agreeing
# says the measure is sound.  Why one process: comparing each copy's ratio to
# Embree from separate binaries (this script's first form) moved by up to 18%
# between runs of identical copies on a VM whose speed drifts (docs/bench.md).
# Not part of the CMake build; needs gcc and libembree3.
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
for order in 1 2; do
    if [ $order = 1 ]; then cur=$a; base=$b; else cur=$b; base=$a; fi
    gcc -std=c99 $flags -ffp-contract=off -DTA_OBJECT=cur -I"$cur" -c "$here/bench/trace_ab.c" -o "$work/cur$order.o"
    gcc -std=c99 $flags -ffp-contract=off -DTA_OBJECT=base -I"$base" -c "$here/bench/trace_ab.c" -o "$work/base$order.o"
    gcc -std=c99 $flags -ffp-contract=off -DTA_BASE -I"$here/include" -I"$here/tools" -I"$here/bench" \
        "$here/bench/trace_ab.c" "$work/cur$order.o" "$work/base$order.o" -o "$work/ab$order" -lembree3 -lm
done
i=0
while [ $i -lt "$rounds" ]; do
    for order in 1 2; do
        # "MESH SET rtri T ns embree T ns x embree M [..] x base M [..] differ N hits N": the median after "base"
        "$work/ab$order" --reps 7 $meshes |
            awk -v o=$order '{ n = split($1, p, "/"); for (i = 1; i < NF; i++) if ($i == "base") print o, p[n], $2, $(i + 1) }' >> "$work/out"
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
        # order 1: "x base" = t_B / t_A is A over B; order 2: t_A / t_B is B over A
        printf "%-34s %9s %9s %7s\n", "mesh set", "B/A (1)", "B/A (2)", "B/A"
        for (i = 1; i <= n; i++) {
            q1 = 1 / median(order[i], 1); q2 = median(order[i], 2)
            printf "%-34s %9.3f %9.3f %7.3f\n", order[i], q1, q2, sqrt(q1 * q2)
        }
    }' "$work/out"
