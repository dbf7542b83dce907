/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    The per-pair functions of MolteniColagrossi, inline: the pair loops compiled for
    this model (singlePhaseCloud::sumWaterTermsWith) inline them.

\*---------------------------------------------------------------------------*/

inline Foam::scalar Foam::SPH::densityDiffusionModels::MolteniColagrossi::rate
(
    const sphPair& pair,
    const scalar rho0,
    const scalar c0,
    const vector& g
) const
{
    const scalar Vb = pair.mB/pair.rhoB;
    return
        delta_*h_*c0*Vb*2*(pair.rhoA - pair.rhoB)*pair.r2*pair.F
       /(pair.r2 + eta2_);
}


inline Foam::scalar
Foam::SPH::densityDiffusionModels::MolteniColagrossi::rateXY
(
    const sphPair& pair,
    const scalar rho0,
    const scalar c0,
    const vector& g
) const
{
    // No vector product: rate() itself
    return MolteniColagrossi::rate(pair, rho0, c0, g);
}


// ************************************************************************* //
