/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "constantEddyViscosity.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace turbulenceModels
{
    defineTypeNameAndDebug(constantEddyViscosity, 0);
    addToRunTimeSelectionTable
    (
        sphTurbulenceModel, constantEddyViscosity, dictionary
    );
}
}
}


Foam::SPH::turbulenceModels::constantEddyViscosity::constantEddyViscosity
(
    const dictionary& dict,
    const scalar dp
)
:
    nut_(getPositive(dict, "nut"))
{}

// ************************************************************************* //
