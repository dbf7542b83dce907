/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    The wetting rule of the unsaturated pore state (mixtureCloud.H,
    "Unsaturated pore state"): the rate at which a saturated neighbour b
    wets an unsaturated particle a, Green and Ampt's (1911) sharp front
    without suction head,
        d omega_a/dt = v_ab/l_ab,
        v_ab = (k_a/alpha^f_a) (h_b - z_a)/(L_b + l_ab),
        l_ab = max(|r_ab|, dp),
    with frontSpeed = k_a/alpha^f_a, head = h_b - z_a (> 0, else no
    wetting), L_b the neighbour's wetted length; the particle wetted from b
    gets L_a = L_b + l_ab.

    Why l_ab = max(|r_ab|, dp) and not |r_ab|: a particle stands for its
    cell of width dp, and the front that wets it crosses that cell; on the
    lattice (|r_ab| = dp) the rule's crossing times add up to
    (n/(K H)) dp^2 k(k+1)/2 for the k-th particle behind a head H, Green
    and Ampt's time for the front to pass the particle's far edge.  With
    |r_ab| the rate of a free-water neighbour (L_b = 0) grows as
    1/|r_ab|^2 where the water particle presses into the dry particle's
    cell, which the particles' pressures set, not the sand's permeability:
    in the barrier dam (doc/notes/wet.md) 45 % of the wetting events by
    free water came from a neighbour closer than 0.8 dp (10 % closer than
    0.5 dp: four times the lattice's rate).

SourceFiles
    (inline)

\*---------------------------------------------------------------------------*/

#ifndef greenAmptFront_H
#define greenAmptFront_H

#include "scalar.H"

namespace Foam
{
namespace SPH
{

//- The distance the front crosses from b to a: at least the particle's width
inline scalar greenAmptCrossing(const scalar r, const scalar dp)
{
    return r > dp ? r : dp;
}

//- d omega_a/dt from the neighbour b (0 for a head <= 0), bounded by GREAT
inline scalar greenAmptRate
(
    const scalar frontSpeed,
    const scalar head,
    const scalar wetLengthB,
    const scalar r,
    const scalar dp
)
{
    if (!(head > 0)) return 0;
    const scalar l = greenAmptCrossing(r, dp);
    const scalar rate = frontSpeed*head/((wetLengthB + l)*l);
    return rate < GREAT ? rate : GREAT;
}

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
