#!/bin/bash
# The saturated default bitwise against main (doc/notes/wet.md section 4): run in
# a folder holding satMain/ and satWet/, two copies of tutorials/sediment/barrierDam
# with poreWater saturated, endTime 0.05, writeInterval 0.05 (0 from 0.orig).
# MAIN_TREE: the clone of main to compare with (its etc/bashrc sets its build).
: "${MAIN_TREE:?set MAIN_TREE to the main clone}"
export OMP_NUM_THREADS=1
branch="$(cd "$(dirname "$0")"/../../.. && pwd)"
(cd satMain && source "$MAIN_TREE"/etc/bashrc >/dev/null 2>&1; blockMesh > log.blockMesh 2>&1; setFields > log.setFields 2>&1; sphSedimentFoam > log.sphSedimentFoam 2>&1)
(cd satWet && source "$branch"/etc/bashrc >/dev/null 2>&1; blockMesh > log.blockMesh 2>&1; setFields > log.setFields 2>&1; sphSedimentFoam > log.sphSedimentFoam 2>&1)
for f in satMain/0.05/uniform/sphState/sphCloud/*
do
    cmp -s "$f" "satWet/${f#satMain/}" && echo "same $(basename "$f")" || echo "DIFFER $(basename "$f")"
done
