/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "Smagorinsky.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace turbulenceModels
{
    defineTypeNameAndDebug(Smagorinsky, 0);
    addToRunTimeSelectionTable(sphTurbulenceModel, Smagorinsky, dictionary);
}
}
}


Foam::SPH::turbulenceModels::Smagorinsky::Smagorinsky
(
    const dictionary& dict,
    const scalar dp
)
:
    lengthSqr_
    (
        sqr
        (
            getBoundedOrDefault(dict, "Cs", 0.12, 0, 1, false, true)
           *getBoundedOrDefault(dict, "delta", 1, 0, 10, false, true)*dp
        )
    )
{}


Foam::scalar Foam::SPH::turbulenceModels::Smagorinsky::nut
(
    const symmTensor& D
) const
{
    return lengthSqr_*sqrt(2*magSqr(D));
}

// ************************************************************************* //
