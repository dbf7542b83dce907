/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    The per-pair functions of artificial, inline: the pair loops compiled for
    this model (singlePhaseCloud::sumWaterTermsWith) inline them.

\*---------------------------------------------------------------------------*/

inline Foam::vector Foam::SPH::viscosityModels::artificial::acceleration
(
    const sphPair& pair,
    const scalar c0
) const
{
    const scalar uDotR = pair.uab & pair.rab;
    if (uDotR >= 0)
    {
        return Zero;
    }
    const scalar mu = h_*uDotR/(pair.r2 + eta2_);
    const scalar Pi = -alpha_*c0*mu/(0.5*(pair.rhoA + pair.rhoB));
    return (-pair.mB*Pi*pair.F)*pair.rab;
}


inline Foam::vector Foam::SPH::viscosityModels::artificial::accelerationXY
(
    const sphPair& pair,
    const scalar c0
) const
{
    // acceleration() term by term without the z products (+-0 terms of
    // its sums: the same values, the zero's sign aside)
    const scalar uDotR =
        pair.uab.x()*pair.rab.x() + pair.uab.y()*pair.rab.y();
    if (uDotR >= 0)
    {
        return Zero;
    }
    const scalar mu = h_*uDotR/(pair.r2 + eta2_);
    const scalar Pi = -alpha_*c0*mu/(0.5*(pair.rhoA + pair.rhoB));
    const scalar k = -pair.mB*Pi*pair.F;
    return vector(k*pair.rab.x(), k*pair.rab.y(), 0);
}


// ************************************************************************* //
