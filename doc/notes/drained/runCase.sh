#!/bin/bash
# runCase.sh II|I NAME ALPHA PORE [Allrun options]
# A copy of tutorials/sediment/siltedDamBreak (II) or submergedCollapse (I)
# in tutorials/sediment/dr_NAME (not committed) with dilatancy
# PailhaPouliquen on the stiff law (doc/notes/dilatantII/setDilatancy.sh:
# alphaMax 0.64, Fr 1000 Pa; K 4.09, alphaC 0.585, b 0.31), the sediment
# packed at ALPHA, dilatancy.porePressure PORE (contact | consolidation),
# run by the tutorial's Allrun with the options given (1 OpenMP thread).
set -e
here=$(cd "$(dirname "$0")/../../.." && pwd)
app=$1; name=$2; alpha=$3; pore=$4; shift 4
case $app in
    II) tut=siltedDamBreak ;;
    I) tut=submergedCollapse ;;
    *) echo "II or I"; exit 1 ;;
esac
d=$here/tutorials/sediment/dr_$name
rm -rf "$d"; mkdir -p "$d"
cp -r "$here/tutorials/sediment/$tut"/{0.orig,Allrun,Allclean,constant,system} "$d"/
"$here/doc/notes/dilatantII/setDilatancy.sh" "$d" "$alpha" > /dev/null
foamDictionary -entry dilatancy.porePressure -add "$pore" "$d/constant/sphProperties" > /dev/null
cd "$d"
echo "$app $name alpha $alpha porePressure $pore ($*); $(git -C "$here" rev-parse --short HEAD); start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" > run.info
OMP_NUM_THREADS=1 ./Allrun "$@" > run.Allrun.txt 2>&1 || echo "Allrun exit $?" >> run.info
echo "end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> run.info
