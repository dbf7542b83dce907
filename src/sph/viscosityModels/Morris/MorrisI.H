/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    The per-pair functions of Morris, inline: the pair loops compiled for
    this model (singlePhaseCloud::sumWaterTermsWith) inline them.

\*---------------------------------------------------------------------------*/

inline Foam::vector Foam::SPH::viscosityModels::Morris::acceleration
(
    const sphPair& pair,
    const scalar
) const
{
    // r_ab . grad_a W_ab = r^2 F
    return
        (pair.mB*4*nu_*pair.r2*pair.F/((pair.rhoA + pair.rhoB)*(pair.r2 + eta2_)))
       *pair.uab;
}


inline Foam::vector Foam::SPH::viscosityModels::Morris::accelerationXY
(
    const sphPair& pair,
    const scalar
) const
{
    const scalar k =
        pair.mB*4*nu_*pair.r2*pair.F/((pair.rhoA + pair.rhoB)*(pair.r2 + eta2_));
    return vector(k*pair.uab.x(), k*pair.uab.y(), 0);
}


// ************************************************************************* //
