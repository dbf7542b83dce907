#!/bin/bash
# runCase.sh NAME ALPHA RATIO [Allrun options]
# Application II (tutorials/sediment/siltedDamBreak) copied to
# tutorials/sediment/sw_NAME (not committed) with the dense dilatant
# setting of doc/notes/drained/runCase.sh (dilatancy PailhaPouliquen on the
# stiff law of doc/notes/dilatantII/setDilatancy.sh, the bed packed at
# ALPHA, porePressure consolidation) and dilatancy.swellingRatio RATIO
# (none: the keyword absent, the drained modulus), run by the tutorial's
# Allrun with the options given (1 OpenMP thread); WRITE=dt in the
# environment sets the write interval (default the tutorial's 0.05 s).
set -e
here=$(cd "$(dirname "$0")/../../.." && pwd)
name=$1; alpha=$2; ratio=$3; shift 3
d=$here/tutorials/sediment/sw_$name
rm -rf "$d"; mkdir -p "$d"
cp -r "$here/tutorials/sediment/siltedDamBreak"/{0.orig,Allrun,Allclean,constant,system} "$d"/
"$here/doc/notes/dilatantII/setDilatancy.sh" "$d" "$alpha" > /dev/null
foamDictionary -entry dilatancy.porePressure -add consolidation "$d/constant/sphProperties" > /dev/null
if [ "$ratio" != none ]
then
    foamDictionary -entry dilatancy.swellingRatio -add "$ratio" "$d/constant/sphProperties" > /dev/null
fi
if [ -n "$WRITE" ]
then
    foamDictionary -entry writeInterval -set "$WRITE" "$d/system/controlDict" > /dev/null
fi
cd "$d"
echo "II $name alpha $alpha swellingRatio $ratio ($*); $(git -C "$here" rev-parse --short HEAD); start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" > run.info
OMP_NUM_THREADS=1 ./Allrun "$@" > run.Allrun.txt 2>&1 || echo "Allrun exit $?" >> run.info
echo "end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> run.info
