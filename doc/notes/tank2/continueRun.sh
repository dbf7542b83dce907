#!/bin/bash
# continueRun.sh <name> <from> <t0> <t1> [entry=value ...]: continue the tank
# run $RUNDIR/<from> (default RUNDIR /tmp/tankRuns) from its restart state of
# time t0 to t1 in $RUNDIR/<name>, particles every 0.05 s (as the Allrun),
# with constant/sphProperties entries set (foamDictionary -entry -set), e.g.
#   continueRun.sh L40 A40 5 10 particleShifting=Lind
# then sphHydrostaticCheck -start t0 (results.csv: the continued times only).
# The restart is exact (doc/notes/tank.md, A40s8), so a continuation of the
# Allrun's run from its settled state with the tutorial's settings repeats
# the Allrun's measured run.  Binaries: $SPH_BUILD (default this tree).
set -e
name=$1 from=$2 t0=$3 t1=$4; shift 4
src=$(cd "$(dirname "$0")/../../.." && pwd)
set +e; source ${SPH_BUILD:-$src}/etc/bashrc > /dev/null 2>&1; set -e
export OMP_NUM_THREADS=1
cd ${RUNDIR:=/tmp/tankRuns} && rm -rf $name && mkdir $name && cd $name
cp -r ../$from/{constant,system,0} . && cp -r ../$from/$t0 .
mkdir VTK && cp ../$from/VTK/walls.vtp VTK/
python3 - ../$from/VTK/sphCloud.vtp.series $t0 <<'PY'
import json, sys, shutil, os
s = json.load(open(sys.argv[1])); t0 = float(sys.argv[2])
s["files"] = [f for f in s["files"] if f["time"] <= t0 + 1e-9]
for f in s["files"]:
    shutil.copy(os.path.join(os.path.dirname(sys.argv[1]), f["name"]), "VTK/")
json.dump(s, open("VTK/sphCloud.vtp.series", "w"), indent=1)
PY
for kv in "$@"; do
    foamDictionary -entry "${kv%%=*}" -set "${kv#*=}" constant/sphProperties > /dev/null
done
foamDictionary -entry writeInterval -set 0.05 system/controlDict > /dev/null
foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
foamDictionary -entry endTime -set $t1 system/controlDict > /dev/null
uptime > log.uptime
sphSedimentFoam > log.sphSedimentFoam 2>&1
uptime >> log.uptime
dp=$(foamDictionary -entry dp -value constant/sphProperties)
/usr/bin/python3 "$src"/bin/sphHydrostaticCheck -depth 0.1 -dp $dp -start $t0 > log.check 2>&1
