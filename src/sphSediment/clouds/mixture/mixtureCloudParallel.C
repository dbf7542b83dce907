/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    Parallel runs of mixtureCloud: the sediment fields travel with their
    particles between processors and are copied into the halo
    (sphCloudParallel.C).  Every per-particle field of the cloud must be
    listed here (a field sized to the particles but missing would not
    follow the halo's insertion and removal).

\*---------------------------------------------------------------------------*/

#include "mixtureCloud.H"

// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::SPH::mixtureCloud::particleFields(particleFieldRefs& f)
{
    singlePhaseCloud::particleFields(f);

    for
    (
        scalarField* s
      : {
            &alphaS_, &V0_, &sedVol_, &waterMass_, &dalphaSdt_, &dsedVoldt_,
            &alphaS0_, &sedVol0_, &partialDensity_, &V_, &Ps_, &muS_,
            &beta_, &shearRate_, &packing_, &dpackingdt_, &packing0_,
            &poreExcess_, &dporeExcessdt_, &poreExcess0_,
            &consolidationCoeff_, &preconsolidation_, &preconsolidation0_,
            &wetting_, &dwettingdt_, &wetting0_, &wetLength_, &wetLengthNext_
        }
    )
    {
        f.scalars.append(s);
    }
    for (vectorField* v : {&Us_, &dUsdt_, &Us0_, &shearPull_})
    {
        f.vectors.append(v);
    }
}

// ************************************************************************* //
