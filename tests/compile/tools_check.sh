#!/bin/sh
# The function bodies are ordinary lines of rtri.h, so the tools see them:
#   gdb    a breakpoint on rtri_watertight_f and the steps after it report
#          lines inside that function's body in rtri.h
#   gcov   per-line counts for the header (many lines, not one)
#   ctags  every public function, with the pass macros given as -D (the
#          command docs/design.md gives)
# usage: tools_check.sh gdb|gcov|ctags <C compiler> <source dir> <work dir>
# Exit 77 (CTest: skipped) when the tool is not installed.
set -u
tool=$1 cc=$2 src=$3 out=$4
hdr=$src/include/rtri.h
mkdir -p "$out" && cd "$out" || exit 1
command -v "$tool" >/dev/null 2>&1 || { echo "$tool not found: skipped"; exit 77; }
case $tool in
gdb)
    $cc -std=c99 -O0 -g -I"$src/include" "$src/tests/compile/tools_prog.c" -o prog -lm || exit 1
    start=$(grep -n '^RTRI__API int RTRI__FN(rtri_watertight)(' "$hdr" | cut -d: -f1)
    end=$(awk -v s="$start" 'NR > s && /^}/ { print NR; exit }' "$hdr")
    gdb -batch -nx -ex 'break rtri_watertight_f' -ex run -ex next -ex 'info line' -ex step -ex 'info line' ./prog > gdb.txt 2>&1
    cat gdb.txt
    # the breakpoint, then the line after one "next", then (after "step") a line of rtri__wt_test_f
    bp=$(sed -n 's/.*rtri_watertight_f (.*at .*rtri\.h:\([0-9]*\)$/\1/p' gdb.txt | head -1)
    lines=$(sed -n 's/^Line \([0-9]*\) of ".*rtri\.h".*/\1/p' gdb.txt)
    nxt=$(echo "$lines" | sed -n 1p) stp=$(echo "$lines" | sed -n 2p)
    sstart=$(grep -n '^RTRI__API int RTRI__FN(rtri__wt_test)(' "$hdr" | cut -d: -f1)
    send=$(awk -v s="$sstart" 'NR > s && /^}/ { print NR; exit }' "$hdr")
    echo "rtri_watertight_f: lines $start-$end; breakpoint at $bp, next at $nxt; rtri__wt_test_f: $sstart-$send, step at $stp"
    [ -n "$bp" ] && [ -n "$nxt" ] && [ -n "$stp" ] || { echo "FAIL: gdb reported no rtri.h lines"; exit 1; }
    [ "$bp" -gt "$start" ] && [ "$bp" -lt "$end" ] && [ "$nxt" -gt "$bp" ] && [ "$nxt" -lt "$end" ] &&
        [ "$stp" -gt "$sstart" ] && [ "$stp" -lt "$send" ] || { echo "FAIL: not inside the bodies"; exit 1; }
    echo "ok: gdb steps line by line through the header" ;;
gcov)
    $cc -std=c99 -O0 --coverage -I"$src/include" "$src/tests/compile/tools_prog.c" -o prog -lm || exit 1
    rm -f ./*.gcda && ./prog || exit 1
    gcov -o . prog-tools_prog.gcda > gcov.txt 2>&1 || gcov tools_prog.c > gcov.txt 2>&1
    [ -f rtri.h.gcov ] || { cat gcov.txt; echo "FAIL: no rtri.h.gcov"; exit 1; }
    run=$(grep -c '^ *[0-9][0-9]*\*\{0,1\}:' rtri.h.gcov)
    never=$(grep -c '^ *#####:' rtri.h.gcov)
    echo "rtri.h: $run lines executed, $never executable lines not executed"
    [ "$run" -ge 100 ] || { echo "FAIL: per-line coverage expected"; exit 1; }
    echo "ok: gcov counts the header line by line" ;;
ctags)
    ctags -x --c-kinds=f -D 'RTRI__FN(n)=n##_f' -D 'RTRI__TYPE(n)=n##f' -D 'RTRI__API=static' \
        -D 'RTRI__KERNEL=static' -D 'RTRI__REAL=float' -o - "$hdr" > tags.txt 2>/dev/null
    bad=0
    for f in rtri_vec3_f rtri_ray_f rtri_hit_point_f rtri_hit_distance_f rtri_moller_f rtri_plane_prepare_f \
             rtri_plane_f rtri_watertight_f rtri_batch_error rtri_batch_bytes_f rtri_batch_build_f \
             rtri_batch_free_f rtri_batch_moller_f rtri_batch_plane_f rtri_batch_watertight_f; do
        grep -q "^$f " tags.txt || { echo "FAIL: ctags misses $f"; bad=1; }
    done
    [ $bad = 0 ] && echo "ok: ctags lists every public function ($(wc -l < tags.txt) tags)"
    exit $bad ;;
*) echo "unknown tool $tool"; exit 1 ;;
esac
