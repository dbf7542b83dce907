/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    The per-pair functions of Fourtakas, inline: the pair loops compiled for
    this model (singlePhaseCloud::sumWaterTermsWith) inline them.

\*---------------------------------------------------------------------------*/

inline Foam::scalar Foam::SPH::densityDiffusionModels::Fourtakas::rate
(
    const sphPair& pair,
    const scalar rho0,
    const scalar c0,
    const vector& g
) const
{
    const scalar Vb = pair.mB/pair.rhoB;
    const scalar hydrostatic = rho0*(g & pair.rab)/sqr(c0);
    return
        delta_*h_*c0*Vb*2*(pair.rhoA - pair.rhoB - hydrostatic)*pair.r2*pair.F
       /(pair.r2 + eta2_);
}


inline Foam::scalar Foam::SPH::densityDiffusionModels::Fourtakas::rateXY
(
    const sphPair& pair,
    const scalar rho0,
    const scalar c0,
    const vector& g
) const
{
    // rate() with g.r_ab summed over x and y (its z term an exact +-0)
    const scalar Vb = pair.mB/pair.rhoB;
    const scalar gDotR = g.x()*pair.rab.x() + g.y()*pair.rab.y();
    const scalar hydrostatic = rho0*gDotR/sqr(c0);
    return
        delta_*h_*c0*Vb*2*(pair.rhoA - pair.rhoB - hydrostatic)*pair.r2*pair.F
       /(pair.r2 + eta2_);
}


// ************************************************************************* //
