#!/bin/bash
# runFrozen.sh NAME [Allrun options]
# Diagnostic: application II with a bed of mixture particles that cannot
# fail (the dense 0.62 setting of runCase.sh, no dilatancy, sedimentStress
# mus 10, mu2 11: a friction angle of 84 deg), in
# tutorials/sediment/sw_NAME: separates the bed surface being mixture
# particles from the bed moving, against the rigid step (wall particles).
set -e
here=$(cd "$(dirname "$0")/../../.." && pwd)
name=$1; shift
d=$here/tutorials/sediment/sw_$name
rm -rf "$d"; mkdir -p "$d"
cp -r "$here/tutorials/sediment/siltedDamBreak"/{0.orig,Allrun,Allclean,constant,system} "$d"/
"$here/doc/notes/dilatantII/setDilatancy.sh" "$d" 0.62 noDilatancy > /dev/null
foamDictionary -entry sedimentStress.mus -set 10 "$d/constant/sphProperties" > /dev/null
foamDictionary -entry sedimentStress.mu2 -set 11 "$d/constant/sphProperties" > /dev/null
cd "$d"
echo "II $name frozen bed 0.62 mus 10 ($*); $(git -C "$here" rev-parse --short HEAD); start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" > run.info
OMP_NUM_THREADS=1 ./Allrun "$@" > run.Allrun.txt 2>&1 || echo "Allrun exit $?" >> run.info
echo "end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> run.info
