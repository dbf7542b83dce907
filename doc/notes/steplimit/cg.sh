#!/bin/bash
# Instruction count of the side-by-side's SPH step (load-independent):
# the tutorial's SPH case copied to runs/cg-NAME, run to ENDTIME (default
# 2e-3 s) under valgrind --tool=callgrind, collecting the time loop only
# (Foam::SPH::sphCloud::evolve), 1 OpenMP thread.  key=value arguments set
# sphProperties entries (foamDictionary paths).  The single-phase twin
# (the same particles as water only):
#   cg.sh single 2e-3 cloudType=singlePhase 'seedFields=(alpha.water alpha.sediment)'
# Prints Ir total, steps and Ir per step.  CGOPTS: more valgrind options
# (e.g. --dump-instr=yes --dump-line=yes with a -g build, for lines).
# Usage: cg.sh NAME [ENDTIME] [key=value ...]
set -e
top=$(cd "$(dirname "$0")/../../.." && pwd)
name=$1; endTime=${2:-2e-3}; shift 2 || shift 1
src=$top/tutorials/compareTwoPhaseEulerFoam/submergedCollapse
dir=$top/runs/cg-$name/submergedCollapse
rm -rf "$top/runs/cg-$name"; mkdir -p "$dir"
cp "$src/sceneProperties" "$dir/"; cp -r "$src/system" "$dir/"
cp -r "$src/sphSedimentFoam" "$dir/sph"
c=$dir/sph
set +e; source "$top/etc/bashrc"; set -e
foamDictionary -entry endTime -set "$endTime" $c/system/controlDict > /dev/null
foamDictionary -entry functions -remove $c/system/controlDict > /dev/null
# WRITE=1: one write, at the end (its restart state, binary: the bitwise
# comparison; the write is inside the collected time loop)
[ -n "$WRITE" ] && foamDictionary -entry writeInterval -set "$endTime" $c/system/controlDict > /dev/null
for kv in "$@"; do
    foamDictionary -entry "${kv%%=*}" -set "${kv#*=}" $c/constant/sphProperties > /dev/null
done
cp -r $c/0.orig $c/0
blockMesh -case $c > $c/log.blockMesh 2>&1
setFields -case $c > $c/log.setFields 2>&1
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
OMP_NUM_THREADS=1 valgrind --tool=callgrind $CGOPTS \
    --toggle-collect='Foam::SPH::sphCloud::evolve(double)' \
    --callgrind-out-file=$c/callgrind.out \
    sphSedimentFoam -case $c > $c/log.sphSedimentFoam 2>&1
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
ir=$(callgrind_annotate $c/callgrind.out 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
steps=$(awk '/^    steps/ {print $2}' $c/log.sphSedimentFoam)
echo "$name: Ir $ir, steps $steps, per step $(awk -v i=$ir -v s=$steps 'BEGIN {printf "%.4g", i/s}')"
