#!/bin/sh
# bvh_runs.sh - the BVH section of rtri_bench run N times, one process after
# another, and each cell's "x Embree" (the median over a run's repetitions
# of Embree default's time over the kernel's, rtri_bench's own measure) given
# as the median over the runs, with the runs' lowest and highest.  Why: on a
# shared VM a process can run in a slow phase of the machine for its whole
# life (docs/bench.md, "Slow phases"), which moves single cells of one run by
# up to 0.3-0.5; the median over runs spread over minutes is the number that
# repeats.  Every run must exit 0 (its checks: no REAL disagreement, no bit
# difference from the brute force); the first that does not stops the script
# with its status.
#   bench/bvh_runs.sh N [rtri_bench options...]
# The binary: $RTRI_BENCH, or build/release/bench/rtri_bench.  The kernels
# listed: $KERNELS (default "rtri_bvh_avx2_f rtri_bvh_avx512_f"; names as in
# rtri_bench's table).  The runs' CSV files and output stay in $OUT_DIR
# (default: a new temporary directory, printed).
set -e
here=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:?usage: bvh_runs.sh N [rtri_bench options...]}
shift
case $runs in '' | *[!0-9]*) echo "bvh_runs.sh: N must be a positive number" >&2; exit 2 ;; esac
[ "$runs" -ge 1 ] || { echo "bvh_runs.sh: N must be at least 1" >&2; exit 2; }
bench=${RTRI_BENCH:-$here/build/release/bench/rtri_bench}
kernels=${KERNELS:-rtri_bvh_avx2_f rtri_bvh_avx512_f}
out=${OUT_DIR:-$(mktemp -d)}
mkdir -p "$out"
[ -x "$bench" ] || { echo "bvh_runs.sh: no rtri_bench at $bench (build it, or set RTRI_BENCH)" >&2; exit 2; }
i=1
while [ "$i" -le "$runs" ]; do
    echo "run $i of $runs: $bench --only bvh --no-plot --csv $out/run$i.csv $*" >&2
    status=0
    "$bench" --only bvh --no-plot --csv "$out/run$i.csv" "$@" > "$out/run$i.out" 2> "$out/run$i.err" || status=$?
    if [ "$status" -ne 0 ]; then
        echo "bvh_runs.sh: run $i exited with status $status (output in $out/run$i.out, $out/run$i.err)" >&2
        exit "$status"
    fi
    i=$((i + 1))
done
head -n 1 "$out/run1.out"
echo "x Embree default, median over $runs runs of rtri_bench --only bvh $* [lowest .. highest run]; outputs in $out"
# CSV columns: 1 section, 2 scene ("mesh set", no comma), 3 kernel, 13
# mrays_s, 29 x_embree
cat "$out"/run*.csv | awk -F, -v kernels="$kernels" -v runs="$runs" '
    function median(key, n,    a, i, j, t) {
        for (i = 1; i <= n; i++) a[i] = v[key, i];
        for (i = 2; i <= n; i++)
            for (j = i; j > 1 && a[j - 1] > a[j]; j--) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t; }
        lo = a[1]; hi = a[n];
        return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2;
    }
    BEGIN { nk = split(kernels, k, " ") }
    $1 == "bvh" {
        scene = $2; gsub(/"/, "", scene);
        if (scene !~ / (primary|diffuse|shadow)$/) next;
        if (!(scene in seen)) { seen[scene] = 1; order[++ns] = scene }
        key = scene SUBSEP $3;
        n[key]++; v[key, n[key]] = $29 + 0;
    }
    END {
        printf "%-44s", "mesh set";
        for (j = 1; j <= nk; j++) printf "  %-24s", k[j];
        printf "\n";
        for (i = 1; i <= ns; i++) {
            printf "%-44s", order[i];
            for (j = 1; j <= nk; j++) {
                key = order[i] SUBSEP k[j];
                if (n[key] != runs) { printf "  %-24s", "-"; continue }
                m = median(key, n[key]);
                printf "  %4.2f [%4.2f .. %4.2f]      ", m, lo, hi;
            }
            printf "\n";
        }
    }'
