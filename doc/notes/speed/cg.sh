#!/bin/bash
# Instruction counts (callgrind Ir, load-independent) of the dsph dam
# break's time loop (Foam::SPH::sphCloud::evolve), 1 OpenMP thread, the
# benchmark's cases (benchmarks/performance/run/damBreak2D_dsph_DP, made by
# `BENCH_SETTINGS=dsph benchmarks/performance/Allrun damBreak2D`) copied to
# runs/cgDsph-NAME/DP with threads fixed; 20 steps (the benchmark's endTime).
# WRITE=1: one write at the end (the restart state: the bitwise comparison;
# binary). Prints Ir, steps, fluid particles, Ir per particle-step.
# BENCHRUN: where the benchmark's cases are (default: this tree's);
# TREE: the build that runs (default: this tree; e.g. a clone of main).
# Usage: cg.sh NAME [DP ...]    (DP default 0.000255134: 1e5 particles;
#                                 0.000816429: 1e4, 8.07203e-05: 1e6)
set -e
top=$(cd "$(dirname "$0")/../../.." && pwd)
name=$1; shift
dps=${*:-0.000255134}
bench=${BENCHRUN:-$top/benchmarks/performance/run}
tree=${TREE:-$top}
set +e; source "$tree/etc/bashrc" > /dev/null 2>&1; set -e
for dp in $dps; do
    src=$bench/damBreak2D_dsph_$dp; c=$top/runs/cgDsph-$name/$dp
    rm -rf "$c"; mkdir -p "$(dirname "$c")"; cp -r "$src" "$c"
    rm -rf $c/0.[0-9]* $c/[1-9]* $c/VTK $c/log.* $c/constant/polyMesh
    foamDictionary -entry threads -set fixed $c/constant/sphProperties > /dev/null
    if [ -n "$WRITE" ]; then
        endTime=$(foamDictionary -entry endTime -value $c/system/controlDict)
        foamDictionary -entry writeInterval -set "$endTime" $c/system/controlDict > /dev/null
        foamDictionary -entry writeFormat -set binary $c/system/controlDict > /dev/null
    fi
    blockMesh -case $c > $c/log.blockMesh 2>&1
    setFields -case $c > $c/log.setFields 2>&1
    load0=$(cut -d' ' -f1 /proc/loadavg)
    OMP_NUM_THREADS=1 valgrind --tool=callgrind $CGOPTS \
        --toggle-collect='Foam::SPH::sphCloud::evolve(double)' \
        --callgrind-out-file=$c/callgrind.out \
        sphSedimentFoam -case $c > $c/log.sphSedimentFoam 2>&1
    load1=$(cut -d' ' -f1 /proc/loadavg)
    ir=$(callgrind_annotate $c/callgrind.out 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
    steps=$(awk '/^    steps/ {print $2}' $c/log.sphSedimentFoam)
    nf=$(awk '/^    fluid particles/ {print $3; exit}' $c/log.sphSedimentFoam)
    echo "$name $(git -C $tree rev-parse --short HEAD) dp $dp fluid $nf Ir $ir steps $steps per-particle-step $(awk -v i=$ir -v s=$steps -v n=$nf 'BEGIN {printf "%.1f", i/(s*n)}') load $load0-$load1"
done
