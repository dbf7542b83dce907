#!/bin/bash
# runAllrunWith.sh <name> "<Allrun options>" [entry=value ...]: the tutorial's
# Allrun in a copy $RUNDIR (default /tmp/tankRuns)/<name>, with the binaries of
# $SPH_BUILD (default this tree; the Allwmake line skipped) and the copy's
# constant/sphProperties entries set first (foamDictionary -entry -set), so
# that both the settling and the measured run have them (the Allrun's
# settling changes only the viscosity).  Particles every 0.05 s, as the Allrun.
set -e
name=$1 opts=$2; shift 2
src="$(cd "$(dirname "$0")/../../.." && pwd)"
build=${SPH_BUILD:-$src}
mkdir -p "${RUNDIR:=/tmp/tankRuns}"; cd "$RUNDIR"
rm -rf $name && cp -r $src/tutorials/water/hydrostaticTank $name && cd $name
rm -rf 0 VTK results.csv log.* images
sed -i -e 's|^\.\./\.\./\.\./Allwmake .*|true|' \
       -e "s|source \.\./\.\./\.\./etc/bashrc|source $build/etc/bashrc|" \
       -e "s|^sphHydrostaticCheck|/usr/bin/python3 $src/bin/sphHydrostaticCheck|" Allrun
set +e; source $build/etc/bashrc > /dev/null 2>&1; set -e
for kv in "$@"; do
    foamDictionary -entry "${kv%%=*}" -set "${kv#*=}" constant/sphProperties > /dev/null
done
export OMP_NUM_THREADS=1
uptime > log.uptime
./Allrun $opts
uptime >> log.uptime
