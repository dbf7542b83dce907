/*---------------------------------------------------------------------------*\
Description
    Least-squares slope dP^s/dy of the contact pressure, and the mean
    alpha^s, over the sediment-holding particles of a horizontal slab
    yLo < y < yHi (test/mixture [bed], [unsaturated]: a bed at rest carries
    its weight when dP^s/dy equals the weight per unit volume the skeleton
    bears: the submerged one, or the bulk one of an unsaturated bed).
\*---------------------------------------------------------------------------*/

#ifndef contactStressGradient_H
#define contactStressGradient_H

#include "mixtureCloud.H"
#include "Tuple2.H"

namespace Foam
{
namespace SPHtest
{

inline Tuple2<scalar, scalar> contactStressGradient
(
    const SPH::mixtureCloud& c,
    const scalar yLo,
    const scalar yHi
)
{
    scalar n = 0, sy = 0, sp = 0, syy = 0, syp = 0, sa = 0;
    for (label i = 0; i < c.nFluid(); ++i)
    {
        const scalar y = c.x()[i].y();
        if (y <= yLo || y >= yHi || c.alphaS()[i] <= 0) continue;
        const scalar p = c.Ps()[i];
        n += 1; sy += y; sp += p; syy += y*y; syp += y*p; sa += c.alphaS()[i];
    }
    const scalar slope = (n*syp - sy*sp)/max(n*syy - sy*sy, VSMALL);
    return Tuple2<scalar, scalar>(slope, sa/max(n, scalar(1)));
}

} // End namespace SPHtest
} // End namespace Foam

#endif
