#!/bin/bash
# sweepI.sh RESOLUTION ALPHA... : application I (tutorials/sediment/
# submergedCollapse) with dilatancy PailhaPouliquen on the stiff law
# (setDilatancy.sh), the column packed at each ALPHA, run by the tutorial's
# Allrun -resolution RESOLUTION in tutorials/sediment/runI_<res>_<alpha>;
# prints the toe at 0.2 s and the slopes.  Extra setDilatancy options in
# $SETDIL_OPTS.
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/../../../tutorials/sediment" || exit 1
res=$1; shift
for alpha in "$@"
do
    d=runI_${res}_$alpha${LABEL:+_$LABEL}
    rm -rf "$d"; mkdir "$d"
    cp -r submergedCollapse/{0.orig,Allrun,Allclean,constant,system} "$d"/
    "$here/setDilatancy.sh" "$d" "$alpha" $SETDIL_OPTS > /dev/null
    [ -n "$END_TIME" ] && foamDictionary -entry endTime -set "$END_TIME" "$d/system/controlDict" > /dev/null
    (cd "$d" && ./Allrun -resolution "$res" > log.Allrun.out 2>&1)
    toe0=$(awk '!/^#/ && $1 == 0 {print $4}' "$d/postProcessing/sphSedimentMeasure/measures.dat")
    toe2=$(awk '!/^#/ && $1 == 0.2 {print $4}' "$d/postProcessing/sphSedimentMeasure/measures.dat")
    dp=$(awk -v n="$res" 'BEGIN { print 0.08/n }')
    slopes=$(grep deposit_slope "$d/results.csv" | cut -d, -f3,6 | tr '\n' ' ')
    steps=$(awk '/^ *steps/ {print $2}' "$d/log.sphSedimentFoam")
    echo "alpha $alpha: toe $toe0 -> $toe2 m at 0.2 s ($(awk -v a="$toe0" -v b="$toe2" -v d="$dp" 'BEGIN { printf "%.2f", (b - a)/d }') dp); slope t,deg: $slopes; steps $steps"
done
