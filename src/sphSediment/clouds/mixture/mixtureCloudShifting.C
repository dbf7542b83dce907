/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    Particle shifting of mixtureCloud: the field correction to a particle's
    shifted position (mixtureCloud.H, Description).  The shift itself and
    the pass around it are sphCloud's (sphCloudShifting.C).

\*---------------------------------------------------------------------------*/

#include "mixtureCloud.H"

// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::SPH::mixtureCloud::correctShiftedFields
(
    const vectorField& dr,
    const scalarField& V
)
{
    if (!hasSediment())
    {
        singlePhaseCloud::correctShiftedFields(dr, V);
        return;
    }

    // Every gradient at the unshifted state, before any field changes
    const label nOwned = nOwnedFluid();
    const vectorField duf(shiftIncrements(u_, dr, V, nOwned));
    const vectorField dus(shiftIncrements(Us_, dr, V, nOwned));
    const scalarField drho(shiftIncrements(rho_, dr, V, nOwned));
    const scalar alphaMax = sediment_->alphaMax();

    // Dilatancy: the structural packing is a property of the grain network
    // at the particle's place, carried to its shifted place like u and U^s
    if (packing_.size())
    {
        const scalarField dpacking(shiftIncrements(packing_, dr, V, nOwned));
        for (label i = 0; i < nOwned; ++i)
        {
            packing_[i] =
                min(max(packing_[i] + dpacking[i], scalar(0)), alphaMax);
        }
    }
    if (poreExcess_.size())
    {
        // porePressure consolidation: p_e is a field of the place too
        const scalarField dpe(shiftIncrements(poreExcess_, dr, V, nOwned));
        for (label i = 0; i < nOwned; ++i)
        {
            poreExcess_[i] += dpe[i];
        }
    }
    // swellingRatio: sigma'_c, a history of the particle's skeleton (GREAT
    // where it started dense), is kept by the particle, not interpolated

    const bool conservative = conservation_ == conservationType::conservative;

    for (label i = 0; i < nOwned; ++i)
    {
        u_[i] += duf[i];
        Us_[i] += dus[i];

        const scalar rhoNew = rho_[i] + drho[i];
        if (!conservative)
        {
            // Paper form: alpha^s is the carried state, DeltaV follows rho^f
            rho_[i] = rhoNew;
            continue;
        }

        // The particle keeps s and m^f: DeltaV and alpha^s follow rho^f
        const scalar s = sedVol_[i];
        const scalar alphaNew = s/(s + waterMass_[i]/rhoNew);
        if (alphaNew <= alphaMax)
        {
            rho_[i] = rhoNew;
            alphaS_[i] = alphaNew;
        }
    }
}

// ************************************************************************* //
