#!/bin/bash
# setDilatancy.sh CASE ALPHA [referenceWater] [noDilatancy]
# A copy of a sediment tutorial with dilatancy PailhaPouliquen on the stiff
# compaction law of tutorials/sediment/dilatantCollapse (alphaMax 0.64,
# alphaMinFriction 0.5, Fr 1000 Pa, eta 2, p 5; K 4.09, alphaC 0.585,
# b 0.31), the sediment's initial packing ALPHA in system/setFieldsDict
# (the tutorial's 0.53 replaced), contactPacking referenceWater if named.
set -e
case=$1; alpha=$2; shift 2
d=$case/constant/sphProperties
foamDictionary -entry sediment.alphaMax -set 0.64 $d > /dev/null
foamDictionary -entry sedimentStress.alphaMinFriction -add 0.5 $d > /dev/null
foamDictionary -entry sedimentStress.Fr -add 1000 $d > /dev/null
foamDictionary -entry sedimentStress.eta -add 2 $d > /dev/null
foamDictionary -entry sedimentStress.p -add 5 $d > /dev/null
foamDictionary -entry dilatancy -add "{ type PailhaPouliquen; K 4.09; alphaC 0.585; b 0.31; }" $d > /dev/null
for opt in "$@"
do
    case $opt in
        referenceWater) foamDictionary -entry contactPacking -add referenceWater $d > /dev/null ;;
        noDilatancy) foamDictionary -entry dilatancy -set none $d > /dev/null ;;
    esac
done
water=$(awk -v a="$alpha" 'BEGIN { printf "%.10g", 1 - a }')
sed -i -e "s/volScalarFieldValue alpha.water 0.47/volScalarFieldValue alpha.water $water/" \
       -e "s/volScalarFieldValue alpha.sediment 0.53/volScalarFieldValue alpha.sediment $alpha/" \
       $case/system/setFieldsDict
grep -n "alpha.sediment $alpha" $case/system/setFieldsDict
