#!/bin/bash
# The adaptive thread count's mechanism on a loaded machine (doc/notes/threads.md):
# tutorials/water/damBreak (3200 particles) to endTime 0.05 s with
#   doc/notes/threads/demo.sh MODE THREADS yes      one competing `yes`
#   doc/notes/threads/demo.sh MODE THREADS pinned   the run's threads all on
#                                                   core 0 (taskset -c 0)
# MODE: adaptive | fixed.  Prints the time loop's wall time, the 1-min load
# before and after, the count changes and the summary's threads line.
cd "$(dirname "$0")/../../.." || exit 1
source etc/bashrc > /dev/null 2>&1
mode=$1 threads=$2 how=$3
run=test/run/threadsDemo
if [ ! -d "$run/constant/polyMesh" ]
then
    rm -rf "$run" && mkdir -p "$run"
    cp -r tutorials/water/damBreak/{system,constant} "$run"
    cp -r tutorials/water/damBreak/0.orig "$run/0"
    foamDictionary -entry endTime -set 0.05 "$run/system/controlDict" > /dev/null
    foamDictionary -entry functions -set "{}" "$run/system/controlDict" > /dev/null
    blockMesh -case "$run" > "$run/log.blockMesh" 2>&1
    setFields -case "$run" > "$run/log.setFields" 2>&1
fi
rm -rf "$run"/VTK "$run"/0.[0-9]*
foamDictionary -entry threads -set "$mode" "$run/constant/sphProperties" > /dev/null
log=$run/log.$how.$mode.$threads
pid=
prefix=()
case $how in
    yes) yes > /dev/null & pid=$! ;;
    pinned) prefix=(taskset -c 0) ;;
    *) echo "Usage: $0 adaptive|fixed THREADS yes|pinned"; exit 1 ;;
esac
l0=$(cut -d' ' -f1 /proc/loadavg)
OMP_NUM_THREADS=$threads "${prefix[@]}" sphSedimentFoam -case "$run" > "$log" 2>&1
l1=$(cut -d' ' -f1 /proc/loadavg)
[ -n "$pid" ] && kill "$pid" && wait "$pid" 2> /dev/null
echo "$how, $mode, $threads threads: loop $(awk '/wall time \[s\]/ {print $4}' "$log") s, load $l0-$l1"
grep '^Threads ' "$log"
grep 'OpenMP threads' "$log"
