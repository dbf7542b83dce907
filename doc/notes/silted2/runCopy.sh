#!/bin/bash
# Run a copy of tutorials/sediment/siltedDamBreak with one switch changed.
# Usage: runCopy.sh NAME ENDTIME [Allrun options] -- [foamDictionary edits]
#   an edit is FILE:ENTRY=VALUE (set) or FILE:ENTRY=- (remove), FILE
#   relative to the case (constant/sphProperties, system/controlDict, ...);
#   the copy is tutorials/sediment/s2_NAME (not committed).
# Example: runCopy.sh noDiffusion 0.6 -- constant/sphProperties:densityDiffusion/type=none
set -e
here=$(cd "$(dirname "$0")/../../.." && pwd)
name=$1; endTime=$2; shift 2
opts=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do opts+=("$1"); shift; done
[ "$1" = "--" ] && shift
case=$here/tutorials/sediment/s2_$name
rm -rf "$case"; mkdir -p "$case"
cp -r "$here"/tutorials/sediment/siltedDamBreak/{0.orig,Allrun,Allclean,constant,system} "$case"/
for e in "$@"
do
    file=${e%%:*}; rest=${e#*:}; entry=${rest%%=*}; value=${rest#*=}
    if [ "$value" = "-" ]
    then
        foamDictionary -entry "$entry" -remove "$case/$file" > /dev/null
    else
        foamDictionary -entry "$entry" -set "$value" "$case/$file" > /dev/null
    fi
done
cd "$case"
OMP_NUM_THREADS=1 ./Allrun -endTime "$endTime" "${opts[@]}" > run.Allrun.txt 2>&1 || echo "Allrun failed (see run.Allrun.txt)"
echo "$name: $* (${opts[*]})" > run.switch.txt
grep -A7 "SPH summary" log.sphSedimentFoam >> run.switch.txt || true
