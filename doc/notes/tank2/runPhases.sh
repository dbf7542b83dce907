#!/bin/bash
# runPhases.sh <name> <H/dp> <settleTime> [settling entry=value ...] -- [measured entry=value ...]
# The Allrun's procedure (tutorials/water/hydrostaticTank) in $RUNDIR (default
# /tmp/tankRuns)/<name> at H/dp, with particles every 0.05 s: a settling run of
# settleTime s with the tutorial's constant/sphProperties, artificial viscosity
# alpha 0.01 and the settling entries set; then 5 s more from its restart state
# with the tutorial's sphProperties and the measured entries set;
# sphHydrostaticCheck -start settleTime (results.csv).  Binaries: $SPH_BUILD
# (default this tree).  E.g. the Allrun -coarse with Lind's shifting in the
# settling only:
#   runPhases.sh SL20 20 5 'particleShifting={ type Lind; }' --
set -e
name=$1 res=$2 settle=$3; shift 3
settleSet=(); measSet=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do settleSet+=("$1"); shift; done
[ "$1" = "--" ] && shift
measSet=("$@")
. "$(dirname "$0")/../tank/prepareTank.sh"
prepareTank $name $res
foamDictionary -entry writeInterval -set 0.05 system/controlDict > /dev/null
blockMesh > log.blockMesh 2>&1
setFields > log.setFields 2>&1
cp constant/sphProperties constant/sphProperties.run
foamDictionary -entry viscosity -set "{ type artificial; alpha 0.01; }" constant/sphProperties > /dev/null
for kv in "${settleSet[@]}"; do
    foamDictionary -entry "${kv%%=*}" -set "${kv#*=}" constant/sphProperties > /dev/null
done
foamDictionary -entry endTime -set $settle system/controlDict > /dev/null
uptime > log.uptime
sphSedimentFoam > log.settle 2>&1
cp constant/sphProperties.run constant/sphProperties
for kv in "${measSet[@]}"; do
    foamDictionary -entry "${kv%%=*}" -set "${kv#*=}" constant/sphProperties > /dev/null
done
foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
foamDictionary -entry endTime -set $((settle + 5)) system/controlDict > /dev/null
sphSedimentFoam > log.sphSedimentFoam 2>&1
uptime >> log.uptime
/usr/bin/python3 "$src"/bin/sphHydrostaticCheck -depth 0.1 -dp $dp -start $settle > log.check 2>&1
tail -2 log.check
