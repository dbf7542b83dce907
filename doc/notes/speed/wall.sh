#!/bin/bash
# Wall-time particle-steps/s of the dsph dam break (a copy of the
# benchmark's case, threads fixed), 1 and 2 threads alternately, REPEAT
# pairs, with the 1-min load before each run.  Loaded machine: the figures
# are marked with the load they ran under.
# Usage: wall.sh [DP] [REPEAT]     (DP default 0.000255134: 1e5 particles)
set -e
top=$(cd "$(dirname "$0")/../../.." && pwd)
dp=${1:-0.000255134}; repeat=${2:-3}
bench=${BENCHRUN:-$top/benchmarks/performance/run}
# TREES: the builds to compare, run in turn at each thread count (default
# this tree; e.g. TREES="$HOME/main $top")
trees=${TREES:-$top}
set +e; source "$top/etc/bashrc" > /dev/null 2>&1; set -e
c=$top/runs/wall/$dp
rm -rf "$c"; mkdir -p "$(dirname "$c")"; cp -r "$bench/damBreak2D_dsph_$dp" "$c"
rm -rf $c/0.[0-9]* $c/[1-9]* $c/VTK $c/log.* $c/constant/polyMesh
foamDictionary -entry threads -set fixed $c/constant/sphProperties > /dev/null
for r in $(seq $repeat); do
    for t in 1 2; do
        for tree in $trees; do
            (
            set +e; source "$tree/etc/bashrc" > /dev/null 2>&1; set -e
            [ -d $c/constant/polyMesh ] || blockMesh -case $c > $c/log.blockMesh 2>&1
            [ -f $c/log.setFields ] || setFields -case $c > $c/log.setFields 2>&1
            load=$(cut -d' ' -f1 /proc/loadavg)
            OMP_NUM_THREADS=$t sphSedimentFoam -case $c > $c/log.run 2>&1
            rate=$(awk '/particle-steps per second/ {print $4}' $c/log.run)
            echo "$(git -C $tree rev-parse --short HEAD) dp $dp threads $t particle-steps/s $rate load $load"
            rm -rf $c/0.[0-9]* $c/[1-9]*
            )
        done
    done
done
