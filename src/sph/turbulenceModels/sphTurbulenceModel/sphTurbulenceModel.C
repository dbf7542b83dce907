/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphTurbulenceModel.H"
#include "sphModelSelection.H"
#include "sphDictionaryChecks.H"

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(sphTurbulenceModel, 0);
    defineRunTimeSelectionTable(sphTurbulenceModel, dictionary);
}
}


Foam::autoPtr<Foam::SPH::sphTurbulenceModel>
Foam::SPH::sphTurbulenceModel::New
(
    const dictionary& sphDict,
    const scalar dp
)
{
    const dictionary dict(modelDictOrDefault(sphDict, "turbulence", "laminar"));
    const word modelType(dict.get<word>("type"));

    Info<< "    turbulence " << modelType << nl;

    return autoPtr<sphTurbulenceModel>
    (
        selectConstructor
        (
            dict, "turbulence", modelType, dictionaryConstructorTablePtr_
        )(dict, dp)
    );
}

// ************************************************************************* //
