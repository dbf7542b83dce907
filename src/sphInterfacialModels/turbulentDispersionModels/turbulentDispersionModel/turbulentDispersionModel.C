/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "turbulentDispersionModel.H"
#include "sphModelSelection.H"
#include "sphDictionaryChecks.H"

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(turbulentDispersionModel, 0);
    defineRunTimeSelectionTable(turbulentDispersionModel, dictionary);
}
}


Foam::autoPtr<Foam::SPH::turbulentDispersionModel>
Foam::SPH::turbulentDispersionModel::New(const dictionary& sphDict)
{
    const dictionary dict
    (
        modelDictOrDefault(sphDict, "turbulentDispersion", "none")
    );
    const word modelType(dict.get<word>("type"));

    Info<< "    turbulentDispersion " << modelType << nl;

    return autoPtr<turbulentDispersionModel>
    (
        selectConstructor
        (
            dict, "turbulentDispersion", modelType,
            dictionaryConstructorTablePtr_
        )(dict)
    );
}

// ************************************************************************* //
