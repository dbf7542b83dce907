/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sedimentStressModel.H"
#include "sphDictionaryChecks.H"
#include "sphModelSelection.H"
#include "unitConversion.H"

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(sedimentStressModel, 0);
    defineRunTimeSelectionTable(sedimentStressModel, dictionary);
}
}

const Foam::Enum<Foam::SPH::sedimentStressModel::regularisationType>
Foam::SPH::sedimentStressModel::regularisationNames
({
    { regularisationType::pressureScaled, "pressureScaled" },
    { regularisationType::Papanastasiou, "Papanastasiou" },
    { regularisationType::cap, "cap" },
});

constexpr Foam::scalar Foam::SPH::sedimentStressModel::DsmallDefault;


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::SPH::sedimentStressModel::capViscosity
(
    const scalar mu
) const
{
    return min(mu, nuMax_*sediment_.rho());
}


Foam::scalar Foam::SPH::sedimentStressModel::shearViscosity
(
    const scalar tau,
    const scalar magD
) const
{
    if (!(tau > 0))
    {
        return 0;
    }

    const scalar D = mag(magD);
    switch (regularisation_)
    {
        case regularisationType::pressureScaled:
        {
            // tau/sqrt(|D|^2 + Dsmall^2): tau/Dsmall at rest
            return capViscosity(tau/sqrt(sqr(D) + sqr(Dsmall_)));
        }
        case regularisationType::Papanastasiou:
        {
            // tau (1 - exp(-|D|/Dsmall))/|D|, by expm1 (exact as |D| -> 0,
            // where it tends to tau/Dsmall)
            const scalar x = D/Dsmall_;
            const scalar factor = x > SMALL ? -expm1(-x)/x : 1 - 0.5*x;
            return capViscosity(tau*factor/Dsmall_);
        }
        case regularisationType::cap:
        {
            // tau/|D| >= muCap, written without the division (|D| may be 0)
            const scalar muCap = nuMax_*sediment_.rho();
            return tau >= muCap*D ? muCap : tau/D;
        }
    }
    return 0;
}


void Foam::SPH::sedimentStressModel::readViscosityRegularisation()
{
    const word name
    (
        dict_.getOrDefault<word>
        (
            "viscosityRegularisation",
            regularisationNames[regularisationType::pressureScaled]
        )
    );
    if (!regularisationNames.found(name))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'viscosityRegularisation' in " << dict_.name()
            << " is " << name << nl
            << "    valid: " << regularisationNames.sortedToc() << nl
            << exit(FatalIOError);
    }
    regularisation_ = regularisationNames[name];

    if (regularisation_ == regularisationType::cap)
    {
        if (dict_.found("Dsmall"))
        {
            // Dsmall would be ignored without a word
            FatalIOErrorInFunction(dict_)
                << "Entry 'Dsmall' in " << dict_.name() << " applies to"
                << " viscosityRegularisation pressureScaled or Papanastasiou,"
                << " but viscosityRegularisation is cap" << nl
                << "    remove Dsmall, or choose another"
                << " viscosityRegularisation" << nl << exit(FatalIOError);
        }
        Dsmall_ = 0;
        nuMax_ = getPositiveOrDefault(dict_, "nuMax", 1);
    }
    else
    {
        Dsmall_ = getPositiveOrDefault(dict_, "Dsmall", DsmallDefault);
        // An optional ceiling only: none unless given
        nuMax_ = getPositiveOrDefault(dict_, "nuMax", VGREAT);
    }
}


Foam::scalar Foam::SPH::sedimentStressModel::readBounded
(
    const dictionary& dict,
    const word& keyword,
    const scalar deflt,
    const scalar minValue,
    const scalar maxValue,
    const bool minInclusive,
    const bool maxInclusive
)
{
    if (dict.found(keyword))
    {
        return getBounded
        (
            dict, keyword, minValue, maxValue, minInclusive, maxInclusive
        );
    }

    // Check the default with the same bounds and message, as an entry of
    // a dictionary named after this one with ":default" appended
    dictionary withDefault;
    withDefault.name() = dict.name() + ":default";
    withDefault.add(keyword, deflt);

    return getBounded
    (
        withDefault, keyword, minValue, maxValue, minInclusive, maxInclusive
    );
}


Foam::scalar Foam::SPH::sedimentStressModel::readFrictionAngle
(
    const dictionary& dict,
    const scalar defaultDegrees
)
{
    return degToRad
    (
        getBoundedOrDefault(dict, "phi", defaultDegrees, 0, 90, false, false)
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::sedimentStressModel::sedimentStressModel
(
    const dictionary& dict,
    const phase& sediment,
    const phase& water
)
:
    dict_(dict),
    sediment_(sediment),
    water_(water),
    alphaMinFriction_
    (
        readBounded
        (
            dict, "alphaMinFriction", 0.5, 0, sediment.alphaMax(), true, false
        )
    ),
    Fr_(getPositiveOrDefault(dict, "Fr", 0.05)),
    // eta >= 1 keeps (alpha - alphaMinFriction)^(eta - 1) of the modulus
    // finite at alphaMinFriction
    eta_(getBoundedOrDefault(dict, "eta", 2, 1, VGREAT)),
    p_(getPositiveOrDefault(dict, "p", 5)),
    alphaDeltaMin_
    (
        readBounded
        (
            dict, "alphaDeltaMin", 0.01, 0, sediment.alphaMax(), false, false
        )
    ),
    alphaStiff_(GREAT),
    modulusStiff_(0),
    pressureStiff_(0),
    regularisation_(regularisationType::pressureScaled),
    Dsmall_(DsmallDefault),
    nuMax_(VGREAT),
    dilatancy_(nullptr),
    dilatant_(false)
{
    setStiffnessLimit();
    readViscosityRegularisation();
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::sedimentStressModel>
Foam::SPH::sedimentStressModel::New
(
    const dictionary& sphDict,
    const phase& sediment,
    const phase& water
)
{
    const dictionary dict
    (
        modelDictOrDefault(sphDict, "sedimentStress", "none")
    );
    const word modelType(dict.get<word>("type"));

    Info<< "    sedimentStress " << modelType << nl;

    autoPtr<sedimentStressModel> model
    (
        selectConstructor
        (
            dict, "sedimentStress", modelType, dictionaryConstructorTablePtr_
        )(dict, sediment, water)
    );
    if (model->active())
    {
        Info<< "    viscosityRegularisation "
            << regularisationNames[model->regularisation_];
        if (model->regularisation_ != regularisationType::cap)
        {
            Info<< ", Dsmall " << model->Dsmall_ << " 1/s";
        }
        if (model->nuMax_ < VGREAT)
        {
            Info<< ", nuMax " << model->nuMax_ << " m2/s";
        }
        Info<< nl;
    }

    // The dilatancy refers to the model's friction law (an error for a
    // model without one)
    model->dilatancy_ = dilatancyModel::New
    (
        sphDict, sediment, modelType, model->frictionNumberType(),
        model->alphaMinFriction_
    );
    model->dilatant_ = model->dilatancy_->active();
    return model;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::sedimentStressModel::setStiffnessLimit()
{
    if (!dict_.found("maxStressWaveSpeed"))
    {
        return;
    }
    const scalar c = getPositive(dict_, "maxStressWaveSpeed");
    const scalar modulus = sediment_.rho()*sqr(c);

    // The law's modulus rises monotonically from 0 at alphaMinFriction to
    // its largest value where the denominator is held (alphaMax -
    // alphaDeltaMin); no limit where it never reaches rho^s c^2
    scalar lo = alphaMinFriction_;
    scalar hi = sediment_.alphaMax() - alphaDeltaMin_;
    if (hi <= lo || JohnsonJacksonModulus(hi) <= modulus)
    {
        Info<< "    maxStressWaveSpeed " << c
            << ": never reached below alphaMax - alphaDeltaMin (no limit)"
            << nl;
        return;
    }
    for (label iter = 0; iter < 100; ++iter)
    {
        const scalar mid = 0.5*(lo + hi);
        (JohnsonJacksonModulus(mid) < modulus ? lo : hi) = mid;
    }
    alphaStiff_ = 0.5*(lo + hi);
    modulusStiff_ = modulus;
    pressureStiff_ = JohnsonJacksonPressure(alphaStiff_);

    Info<< "    maxStressWaveSpeed " << c << ": compaction law linear above"
        << " alpha " << alphaStiff_ << " (P^s " << pressureStiff_
        << " Pa, slope " << modulusStiff_ << " Pa)" << nl;
}


Foam::scalar Foam::SPH::sedimentStressModel::compactionPressure
(
    const scalar alphaS
) const
{
    if (alphaS > alphaStiff_)
    {
        return pressureStiff_ + modulusStiff_*(alphaS - alphaStiff_);
    }
    return JohnsonJacksonPressure(alphaS);
}


Foam::scalar Foam::SPH::sedimentStressModel::compactionModulus
(
    const scalar alphaS
) const
{
    if (alphaS > alphaStiff_)
    {
        return modulusStiff_;
    }
    return JohnsonJacksonModulus(alphaS);
}


Foam::scalar Foam::SPH::sedimentStressModel::packingAtPressure
(
    const scalar P,
    const scalar guess
) const
{
    // pressure() is 0 at alphaMinFriction and rises monotonically above
    // it (the law, its capped denominator and its linear continuation):
    // Newton from guess inside a bracket that shrinks, bisection where
    // the step leaves it
    if (P <= 0)
    {
        return alphaMinFriction_;
    }
    scalar lo = alphaMinFriction_, hi = GREAT;
    scalar a = max(guess, alphaMinFriction_ + SMALL);
    for (label iter = 0; iter < 60; ++iter)
    {
        const scalar f = pressure(a) - P;
        if (mag(f) <= 1e-10*P)
        {
            return a;
        }
        (f < 0 ? lo : hi) = a;
        const scalar slope = pressureModulus(a);
        scalar next = slope > 0 ? a - f/slope : 0.5*(lo + hi);
        if (!(next > lo && next < hi))
        {
            next = hi < GREAT ? 0.5*(lo + hi) : 2*a - lo;
        }
        if (hi - lo < 1e-14)
        {
            return next;
        }
        a = next;
    }
    return a;
}


Foam::scalar Foam::SPH::sedimentStressModel::consolidationModulus
(
    const scalar e,
    const scalar Ps,
    const scalar pe,
    const scalar pc
) const
{
    if (!dilatancy_->swelling())
    {
        return pressureModulus(e);
    }
    // the compaction curve's tangent at the effective stress the grains
    // carry, over kappa/lambda below the preconsolidation stress
    const scalar sigma = max(Ps - pe, scalar(0));
    return
        dilatancyModel::swellingModulus
        (
            pressureModulus(packingAtPressure(sigma, e)),
            sigma,
            pc,
            dilatancy_->swellingRatio()
        );
}


Foam::scalar Foam::SPH::sedimentStressModel::JohnsonJacksonPressure
(
    const scalar alphaS
) const
{
    // 0 below alphaMinFriction (the formula's +0 there, without its two
    // pow calls: most particles of a scene are clear water)
    if (alphaS <= alphaMinFriction_)
    {
        return 0;
    }

    // twoPhaseEulerFoam's JohnsonJackson::frictionalPressure
    return
        Fr_*pow(max(alphaS - alphaMinFriction_, scalar(0)), eta_)
       /pow(max(sediment_.alphaMax() - alphaS, alphaDeltaMin_), p_);
}


Foam::scalar Foam::SPH::sedimentStressModel::JohnsonJacksonModulus
(
    const scalar alphaS
) const
{
    // Explicitly 0 below alphaMinFriction, as the source gives for eta > 1
    if (alphaS <= alphaMinFriction_)
    {
        return 0;
    }

    // twoPhaseEulerFoam's JohnsonJackson::frictionalPressurePrime: the exact
    // derivative below alphaMax - alphaDeltaMin; above it the denominator is
    // held at alphaDeltaMin^(p+1) but (alphaMax - alpha) of the numerator is
    // not.  Clamped >= 0 for the stress wave speed (never active while
    // eta (alphaMax - alpha) + p (alpha - alphaMinFriction) >= 0, e.g. for
    // the default coefficients at any alpha <= 1).
    const scalar alphaMax = sediment_.alphaMax();
    const scalar excess = alphaS - alphaMinFriction_;

    return max
    (
        Fr_
       *(
            eta_*pow(excess, eta_ - 1)*(alphaMax - alphaS)
          + p_*pow(excess, eta_)
        )
       /pow(max(alphaMax - alphaS, alphaDeltaMin_), p_ + 1),
        scalar(0)
    );
}

// ************************************************************************* //
