#!/bin/bash
# One line per run copy: wave front at 0.1 ... 0.6 s (measures.dat), what
# has left the reservoir by 0.3 and 0.6 s (gateFlux.py: clear water, bed
# particles, sediment volume [m2], momentum [kg/s per m]), the bed's mean
# u^s within 0.10 m of the gate at 0.1 s, the bed height at x = 1.515 m at
# 0.2 s (bedProfiles.dat), steps.
# Usage: summary.sh CASE...
here=$(cd "$(dirname "$0")" && pwd)
printf "%-22s | %-47s | %-31s | %-31s | %-7s | %-6s | %s\n" run "wave front 0.1/0.2/0.3/0.4/0.5/0.6 s" "out by 0.3 s: clear bed Vs M" "out by 0.6 s: clear bed Vs M" "uBed10" "h_gate" steps
for c in "$@"
do
    m=$c/postProcessing/sphSedimentMeasure/measures.dat
    [ -f "$m" ] || continue
    fr=$(awk 'NR>2 && $1>0 && ($1*10)-int($1*10+1e-6)<1e-6 {printf "%s/", $2}' "$m")
    fl=$(/usr/bin/python3 "$here/gateFlux.py" "$c" 2>/dev/null)
    f3=$(echo "$fl" | awk '$1=="0.300" {printf "%s %s %s %s", $2, $3, $4, $5}')
    f6=$(echo "$fl" | awk '$1=="0.600" {printf "%s %s %s %s", $2, $3, $4, $5}')
    u1=$(echo "$fl" | awk '$1=="0.100" {print $9}')
    hg=$(/usr/bin/python3 "$here/../dilatantII/bedHeights.py" "$c" 0.2 1.515 2>/dev/null | awk '/^x=/ {print $NF}')
    st=$(grep -m1 "^    steps " "$c/log.sphSedimentFoam" | awk '{print $2}')
    printf "%-22s | %-47s | %-31s | %-31s | %-7s | %-6s | %s\n" "$(basename $c)" "${fr%/}" "$f3" "$f6" "$u1" "$hg" "$st"
done
