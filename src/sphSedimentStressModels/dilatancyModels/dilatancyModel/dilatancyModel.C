/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "dilatancyModel.H"
#include "sphDictionaryChecks.H"
#include "sphModelSelection.H"

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(dilatancyModel, 0);
    defineRunTimeSelectionTable(dilatancyModel, dictionary);
}
}

const Foam::Enum<Foam::SPH::dilatancyModel::porePressureType>
Foam::SPH::dilatancyModel::porePressureNames
({
    {porePressureType::contact, "contact"},
    {porePressureType::consolidation, "consolidation"},
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::dilatancyModel::dilatancyModel
(
    const dictionary& dict,
    const numberType number
)
:
    dict_(dict),
    number_(number),
    consolidation_(readPorePressure(dict) == porePressureType::consolidation),
    swellingRatio_(readSwellingRatio(dict, consolidation_))
{}


Foam::scalar Foam::SPH::dilatancyModel::readSwellingRatio
(
    const dictionary& dict,
    const bool consolidation
)
{
    if (!dict.found("swellingRatio"))
    {
        return 0;
    }
    if (!consolidation)
    {
        FatalIOErrorInFunction(dict)
            << "swellingRatio in " << dict.name() << " needs porePressure"
            << " consolidation (the modulus of the excess pore pressure),"
            << " but porePressure is contact" << nl
            << "    valid: porePressure consolidation; swellingRatio in"
            << " (0, 1], or no swellingRatio" << nl
            << exit(FatalIOError);
    }
    // kappa/lambda: the swelling line is never softer than the loading one
    return getBounded(dict, "swellingRatio", 0, 1, false, true);
}


Foam::SPH::dilatancyModel::porePressureType
Foam::SPH::dilatancyModel::readPorePressure(const dictionary& dict)
{
    const word name
    (
        dict.getOrDefault<word>
        (
            "porePressure", porePressureNames[porePressureType::contact]
        )
    );
    if (!porePressureNames.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown porePressure " << name << " in " << dict.name() << nl
            << "    valid: " << porePressureNames.sortedToc() << nl
            << exit(FatalIOError);
    }
    return porePressureNames[name];
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::dilatancyModel> Foam::SPH::dilatancyModel::New
(
    const dictionary& sphDict,
    const phase& sediment,
    const word& stressType,
    const numberType number,
    const scalar alphaMinFriction
)
{
    const dictionary dict(modelDictOrDefault(sphDict, "dilatancy", "none"));
    const word modelType(dict.get<word>("type"));

    if (modelType != "none" && number == numberType::none)
    {
        // The law refers the packing to the number of a friction law
        FatalIOErrorInFunction(sphDict)
            << "dilatancy " << modelType << " in " << sphDict.name()
            << " needs a friction coefficient of the inertial or viscous"
            << " number, but sedimentStress is " << stressType << nl
            << "    set sedimentStress muI or muIv, or dilatancy none" << nl
            << exit(FatalIOError);
    }

    autoPtr<dilatancyModel> model
    (
        selectConstructor
        (
            dict, "dilatancy", modelType, dictionaryConstructorTablePtr_
        )(dict, sediment, number, alphaMinFriction)
    );
    if (model->active())
    {
        Info<< "    dilatancy " << modelType << ", porePressure "
            << (model->consolidation() ? "consolidation" : "contact");
        if (model->swelling())
        {
            Info<< ", swellingRatio " << model->swellingRatio();
        }
        Info<< nl;
    }
    else if (model->consolidation())
    {
        FatalIOErrorInFunction(dict)
            << "porePressure consolidation in " << dict.name()
            << " needs a dilatancy model, but dilatancy is none" << nl
            << "    valid: dilatancy { type PailhaPouliquen; porePressure"
            << " consolidation; }, or porePressure contact" << nl
            << exit(FatalIOError);
    }
    return model;
}

// ************************************************************************* //
