/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "wallBoundary.H"
#include "sphModelSelection.H"
#include "sphDictionaryChecks.H"

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(wallBoundary, 0);
    defineRunTimeSelectionTable(wallBoundary, dictionary);
}
}


const Foam::Enum<Foam::SPH::wallBoundary::slipType>
Foam::SPH::wallBoundary::slipTypeNames
({
    { slipType::noSlip, "noSlip" },
    { slipType::freeSlip, "freeSlip" },
});


Foam::SPH::wallBoundary::wallBoundary
(
    const dictionary& dict,
    const scalar contactDistanceDefault
)
:
    slip_(slipTypeNames.getOrDefault("slip", dict, slipType::noSlip)),
    contactDistance_
    (
        getBoundedOrDefault
        (
            dict, "contactDistance", contactDistanceDefault, 0, 1, true, true
        )
    )
{}


Foam::autoPtr<Foam::SPH::wallBoundary> Foam::SPH::wallBoundary::New
(
    const dictionary& sphDict
)
{
    const dictionary dict
    (
        modelDictOrDefault(sphDict, "wallBoundary", "dummyParticles")
    );
    const word modelType(dict.get<word>("type"));

    Info<< "    wallBoundary " << modelType << nl;

    return autoPtr<wallBoundary>
    (
        selectConstructor
        (
            dict, "wallBoundary", modelType, dictionaryConstructorTablePtr_
        )(dict)
    );
}

// ************************************************************************* //
