#!/bin/bash
# Copy of the side-by-side tutorial in runs/NAME/submergedCollapse (three
# levels below the worktree, as Allrun's relative paths need), the SPH
# case's sphProperties entries set by key=value (foamDictionary paths,
# e.g. sedimentStress/maxStressWaveSpeed=3), then
#   Allrun -threads 1 -noBuild -noRender -endTime T [-sphOnly]
# With TPEF=<dir of an earlier copy> the twoPhaseEulerFoam run of that copy
# is reused (-sphOnly).  Usage: run.sh NAME ENDTIME [key=value ...]
set -e
top=$(cd "$(dirname "$0")/../../.." && pwd)
name=$1; endTime=$2; shift 2
dir=$top/runs/$name/submergedCollapse
rm -rf "$top/runs/$name"; mkdir -p "$top/runs/$name"
cp -r "$top/tutorials/compareTwoPhaseEulerFoam/submergedCollapse" "$dir"
(cd "$dir" && ./Allclean > /dev/null)
set +e; source "$top/etc/bashrc"; set -e
for kv in "$@"; do
    foamDictionary -entry "${kv%%=*}" -set "${kv#*=}" \
        "$dir/sphSedimentFoam/constant/sphProperties" > /dev/null
done
extra=
if [ -n "$TPEF" ]; then
    cp -r "$TPEF/twoPhaseEulerFoam/." "$dir/twoPhaseEulerFoam/"
    grep "^twoPhaseEulerFoam," "$TPEF/timing.csv" > /dev/null && \
        { echo "case,wall_s,cpu_s,endTime,threads"; grep "^twoPhaseEulerFoam," "$TPEF/timing.csv"; } > "$dir/timing.csv"
    extra=-sphOnly
fi
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
OMP_NUM_THREADS=1 "$dir/Allrun" -threads 1 -noBuild -noRender -endTime "$endTime" $extra
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
log=$dir/sphSedimentFoam/log.sphSedimentFoam
grep -E "^    (steps|wall time)" "$log"
grep -o "deltaT = [^ ]* ([^)]*)" "$log" | sed "s/deltaT = [^ ]* //" | sort | uniq -c
