/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    The per-pair functions of none, inline: the pair loops compiled for
    this model (singlePhaseCloud::sumWaterTermsWith) inline them.

\*---------------------------------------------------------------------------*/

inline Foam::scalar Foam::SPH::densityDiffusionModels::none::rate
(
    const sphPair& pair,
    const scalar rho0,
    const scalar c0,
    const vector& g
) const
{
    return 0;
}


inline Foam::scalar Foam::SPH::densityDiffusionModels::none::rateXY
(
    const sphPair&,
    const scalar,
    const scalar,
    const vector&
) const
{
    return 0;
}


// ************************************************************************* //
