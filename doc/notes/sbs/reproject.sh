#!/bin/bash
# reproject.sh SRC DST [smoothingLength]: project a finished sphSedimentFoam
# run's particles onto the mesh again with sphMeshFields' kernel projection
# (doc/notes/sbs.md, the measurement of the side-by-side).
#
# For each write time T of SRC (a sphSedimentFoam case) the run is restarted
# from T's restart state (T/uniform/sphState) for ONE step with the
# function object's projection set to kernel, and the fields it writes one
# step later (dt ~1.2e-4 s) are copied into DST/T, a copy of SRC.  One step
# moves the particles by u dt < 0.1 mm, 1/50 of a cell.
set -e
src=$1; dst=$2; hp=${3:-}
rm -rf "$dst"; cp -r "$src" "$dst"
scratch=$(mktemp -d)
cp "$src/../sceneProperties" "$scratch/"
for T in $(foamListTimes -case "$src" -noZero); do
    rm -rf "$scratch/c"; mkdir -p "$scratch/c"
    cp -r "$src/constant" "$src/system" "$src/$T" "$scratch/c/"
    rm -rf "$scratch/c/constant/polyMesh"; cp -r "$src/constant/polyMesh" "$scratch/c/constant/"
    cd_=$scratch/c/system/controlDict
    foamDictionary -entry startFrom -set startTime $cd_ > /dev/null
    foamDictionary -entry startTime -set $T $cd_ > /dev/null
    foamDictionary -entry endTime -set "$(awk -v t=$T 'BEGIN { print t + 1e-5 }')" $cd_ > /dev/null
    foamDictionary -entry writeControl -set timeStep $cd_ > /dev/null
    foamDictionary -entry writeInterval -set 1 $cd_ > /dev/null
    foamDictionary -entry functions/meshFields/projection -set kernel $cd_ > /dev/null
    [ -n "$hp" ] && foamDictionary -entry functions/meshFields/smoothingLength -set $hp $cd_ > /dev/null
    foamDictionary -entry functions/bed -remove $cd_ > /dev/null
    OMP_NUM_THREADS=1 sphSedimentFoam -case "$scratch/c" > "$scratch/log.$T" 2>&1 \
        || { tail "$scratch/log.$T"; exit 1; }
    out=$(foamListTimes -case "$scratch/c" -latestTime | tail -1)
    for f in alpha.sediment alpha.water U.sediment U.water p sphParticleCount; do
        cp "$scratch/c/$out/$f" "$dst/$T/$f"
    done
    echo "t = $T: kernel projection of the state one step later ($out)"
done
rm -rf "$scratch"
