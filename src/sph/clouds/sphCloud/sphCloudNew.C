/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphModelSelection.H"
#include "sphDictionaryChecks.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The sph dictionary after checking that only model and phase entries
//  are sub-dictionaries
void checkSphDict(const Foam::dictionary& dict)
{
    using namespace Foam;
    wordList subDicts
    ({
        "FoamFile", "water", "equationOfState", "viscosity",
        "densityDiffusion", "wallBoundary", "drag", "sedimentStress",
        "dilatancy", "turbulence", "turbulentDispersion", "particleShifting",
        "threads"
    });
    wordList phases(1, word("water"));
    if (dict.found("phases") && !dict.isDict("phases"))
    {
        phases = dict.get<wordList>("phases");
        subDicts.append(phases);
    }
    SPH::checkEntryKinds(dict, subDicts);

    // Phase properties are dictionaries (models may be a single word)
    for (const word& phaseName : phases)
    {
        if (dict.found(phaseName) && !dict.isDict(phaseName))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << phaseName << "' in dictionary " << dict.name()
                << " is a value; the properties of phase " << phaseName
                << " are a dictionary: " << phaseName << " { rho ...; }" << nl
                << exit(FatalIOError);
        }
    }
}

} // End anonymous namespace

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::sphCloud> Foam::SPH::sphCloud::New
(
    const word& cloudName,
    const fvMesh& mesh,
    const dictionary& dict
)
{
    checkSphDict(dict);

    const word modelType(dict.getOrDefault<word>("cloudType", "singlePhase"));

    Info<< "Selecting SPH cloud type " << modelType << endl;

    autoPtr<sphCloud> cloud
    (
        selectConstructor
        (
            dict, "cloudType", modelType, dictionaryConstructorTablePtr_
        )(cloudName, mesh, dict)
    );

    // A restart state may carry the rates a time scheme reuses: read once
    // the derived cloud has allocated its fields
    if (cloud->restarted())
    {
        cloud->readCarriedRates();
    }
    return cloud;
}

// ************************************************************************* //
