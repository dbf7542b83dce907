/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "mixtureCloud.H"
#include "greenAmptFront.H"
#include "artificial.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(mixtureCloud, 0);
    addToRunTimeSelectionTable(sphCloud, mixtureCloud, dictionary);
}
}

const Foam::Enum<Foam::SPH::mixtureCloud::dragIntegrationType>
Foam::SPH::mixtureCloud::dragIntegrationNames
({
    { dragIntegrationType::implicit, "implicit" },
    { dragIntegrationType::explicitEuler, "explicit" },
});

const Foam::Enum<Foam::SPH::mixtureCloud::conservationType>
Foam::SPH::mixtureCloud::conservationNames
({
    { conservationType::paper, "paper" },
    { conservationType::conservative, "conservative" },
});

const Foam::Enum<Foam::SPH::mixtureCloud::contactPackingType>
Foam::SPH::mixtureCloud::contactPackingNames
({
    { contactPackingType::compressedWater, "compressedWater" },
    { contactPackingType::referenceWater, "referenceWater" },
});

const Foam::Enum<Foam::SPH::mixtureCloud::poreWaterType>
Foam::SPH::mixtureCloud::poreWaterNames
({
    { poreWaterType::saturated, "saturated" },
    { poreWaterType::unsaturated, "unsaturated" },
});

const Foam::Enum<Foam::SPH::mixtureCloud::dilutedContactType>
Foam::SPH::mixtureCloud::dilutedContactNames
({
    { dilutedContactType::none, "none" },
    { dilutedContactType::reaction, "reaction" },
});

const Foam::Enum<Foam::SPH::mixtureCloud::interfaceViscosityType>
Foam::SPH::mixtureCloud::interfaceViscosityNames
({
    { interfaceViscosityType::viscosityModel, "viscosityModel" },
    { interfaceViscosityType::laminar, "laminar" },
});

const Foam::Enum<Foam::SPH::mixtureCloud::sedimentFluxType>
Foam::SPH::mixtureCloud::sedimentFluxNames
({
    { sedimentFluxType::meanDrift, "meanDrift" },
    { sedimentFluxType::Godunov, "Godunov" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The sph dictionary, once its phases list is checked: (water) or
//  (<sediment> water).  Checked before the base class seeds particles from
//  the phases' alpha fields.
const Foam::dictionary& checkPhases(const Foam::dictionary& dict)
{
    using namespace Foam;
    const wordList phases(dict.get<wordList>("phases"));
    if (phases.empty() || phases.size() > 2 || !phases.found("water"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'phases' in dictionary " << dict.name()
            << " is " << phases << nl
            << "    allowed: (water) or (<sediment> water)" << nl
            << exit(FatalIOError);
    }
    return dict;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::mixtureCloud::mixtureCloud
(
    const word& cloudName,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    singlePhaseCloud(cloudName, mesh, checkPhases(dict)),
    water_(nullptr),
    sediment_(nullptr),
    drag_(nullptr),
    stress_(nullptr),
    dispersion_(nullptr),

    dragIntegration_
    (
        dragIntegrationNames.getOrDefault
        (
            "dragIntegration", dict, dragIntegrationType::implicit
        )
    ),
    conservation_
    (
        conservationNames.getOrDefault
        (
            "sedimentConservation", dict, conservationType::conservative
        )
    ),
    sedimentFlux_
    (
        sedimentFluxNames.getOrDefault
        (
            "sedimentFlux", dict, sedimentFluxType::Godunov
        )
    ),
    contactAtReferenceWater_
    (
        contactPackingNames.getOrDefault
        (
            "contactPacking", dict, contactPackingType::compressedWater
        )
     == contactPackingType::referenceWater
    ),
    dilutedReaction_
    (
        dilutedContactNames.getOrDefault
        (
            "dilutedContact", dict, dilutedContactType::none
        )
     == dilutedContactType::reaction
    ),
    residualAlpha_(1e-6),
    suctionStress_(0),
    laminarInterface_(false),
    clippedVolume_(0),
    maxSoundSpeed_(0),
    maxNuS_(0),
    maxDragRate_(0),
    closures0_(scalar(0))
{
    const wordList phases(dict.get<wordList>("phases"));
    water_.reset(new phase(dict, "water", phase::kind::continuous));

    if (phases.size() == 2)
    {
        const word sedimentName(phases[0] == "water" ? phases[1] : phases[0]);
        sediment_.reset(new phase(dict, sedimentName, phase::kind::dispersed));
        drag_ = dragModel::New(dict, *sediment_, *water_);
        stress_ = sedimentStressModel::New(dict, *sediment_, *water_);
        dispersion_ = turbulentDispersionModel::New(dict);
        if (dispersion_->active() && !turbulence_->active())
        {
            FatalIOErrorInFunction(dict)
                << "turbulentDispersion " << dispersion_->type() << " in "
                << dict.name() << " needs an eddy viscosity, but turbulence"
                << " is " << turbulence_->type() << nl
                << "    set turbulence Smagorinsky, or turbulentDispersion none"
                << nl << exit(FatalIOError);
        }
        if
        (
            conservation_ == conservationType::paper
         && dict.found("sedimentFlux")
        )
        {
            // Eq. (18) has no pairwise flux: a flux named here would be
            // ignored without a word
            FatalIOErrorInFunction(dict)
                << "sedimentFlux " << dict.get<word>("sedimentFlux") << " in "
                << dict.name() << " applies to sedimentConservation"
                << " conservative only, but sedimentConservation is paper" << nl
                << "    remove sedimentFlux, or set sedimentConservation"
                << " conservative" << nl << exit(FatalIOError);
        }
        if (dilutedReaction_ && !stress_->active())
        {
            // The reaction is that of the skeleton's contact stress: named
            // without one it would do nothing without a word
            FatalIOErrorInFunction(dict)
                << "dilutedContact reaction in " << dict.name()
                << " needs a sediment stress model, but sedimentStress is "
                << stress_->type() << nl
                << "    set dilutedContact none, or a sedimentStress model"
                << nl << exit(FatalIOError);
        }
        residualAlpha_ =
            getBoundedOrDefault(dict, "residualAlpha", 1e-6, 0, 0.1, false, true);
        readSuctionStress();
        readInterfaceViscosity();

        Info<< "    dragIntegration "
            << dragIntegrationNames[dragIntegration_] << nl
            << "    sedimentConservation "
            << conservationNames[conservation_] << nl
            << "    sedimentFlux "
            << sedimentFluxNames[sedimentFlux_] << nl
            << "    contactPacking "
            << (contactAtReferenceWater_ ? "referenceWater" : "compressedWater")
            << nl;
        if (dilutedReaction_)
        {
            Info<< "    dilutedContact reaction" << nl;
        }

        if (restarted())
        {
            readSedimentState();
        }
        else
        {
            initialiseSediment();
        }
    }

    Info<< "    sediment fields allocated: " << nSedimentFields() << nl << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::SPH::mixtureCloud::readInterfaceViscosity()
{
    const word mode
    (
        dict_.getOrDefault<word>
        (
            "interfaceViscosity",
            interfaceViscosityNames[interfaceViscosityType::viscosityModel]
        )
    );
    if (!interfaceViscosityNames.found(mode))
    {
        FatalIOErrorInFunction(dict_)
            << "interfaceViscosity " << mode << " in " << dict_.name()
            << " is not a valid choice" << nl
            << "    valid choices: " << interfaceViscosityNames.names() << nl
            << exit(FatalIOError);
    }
    laminarInterface_ =
        interfaceViscosityNames[mode] == interfaceViscosityType::laminar;
    if (!laminarInterface_) return;

    // Named where it would do nothing: an error, not a silent no-op
    if (!stress_->active())
    {
        FatalIOErrorInFunction(dict_)
            << "interfaceViscosity laminar in " << dict_.name()
            << " acts across the grain skeleton's surface (alpha^s >="
            << " alphaMinFriction), but sedimentStress is "
            << stress_->type() << nl
            << "    set interfaceViscosity viscosityModel, or a"
            << " sedimentStress model" << nl << exit(FatalIOError);
    }
    if (viscosity_->type() != viscosityModels::artificial::typeName)
    {
        FatalIOErrorInFunction(dict_)
            << "interfaceViscosity laminar in " << dict_.name()
            << " replaces the artificial viscosity across the skeleton's"
            << " surface, but viscosity is " << viscosity_->type()
            << " (laminar on every pair already)" << nl
            << "    set interfaceViscosity viscosityModel, or viscosity"
            << " artificial" << nl << exit(FatalIOError);
    }
    Info<< "    interfaceViscosity laminar (nu " << water_->nu()
        << " m^2/s across the skeleton's surface, alpha^s "
        << stress_->alphaMinFriction() << ")" << nl;
}


void Foam::SPH::mixtureCloud::readSuctionStress()
{
    // Read at construction, so that a restart has it too
    if (!poreWaterUnsaturated())
    {
        if (dict_.found("suctionStress"))
        {
            // The suction of menisci needs air in the pores: named with a
            // saturated pore state it would do nothing without a word
            FatalIOErrorInFunction(dict_)
                << "suctionStress in " << dict_.name() << " applies to"
                << " poreWater unsaturated only, but poreWater is saturated"
                << nl << "    remove suctionStress, or set poreWater"
                << " unsaturated" << nl << exit(FatalIOError);
        }
        return;
    }
    suctionStress_ = getBoundedOrDefault(dict_, "suctionStress", 0, 0, GREAT);
    if (suctionStress_ > 0 && !stress_->active())
    {
        FatalIOErrorInFunction(dict_)
            << "suctionStress " << suctionStress_ << " in " << dict_.name()
            << " acts on the sediment's friction, but sedimentStress is "
            << stress_->type() << nl
            << "    set suctionStress 0, or a sedimentStress model" << nl
            << exit(FatalIOError);
    }
    if (suctionStress_ > 0)
    {
        Info<< "    suctionStress " << suctionStress_ << " Pa (the"
            << " unsaturated particles' friction at P^s + "
            << suctionStress_ << ")" << nl;
    }
}


void Foam::SPH::mixtureCloud::initialiseSediment()
{
    const label n = x_.size();
    const word fieldName(sediment_->fieldName("alpha"));
    const tmp<scalarField> tcellAlpha(readCellField(fieldName));
    const scalarField& cellAlpha = tcellAlpha();
    const scalar alphaMax = sediment_->alphaMax();

    alphaS_.setSize(n, 0);
    Us_.setSize(n, Zero);
    V0_.setSize(n, pow(dp_, nDim_));
    dalphaSdt_.setSize(n, 0);
    dUsdt_.setSize(n, Zero);
    V_.setSize(n, pow(dp_, nDim_));
    Ps_.setSize(n, 0);
    muS_.setSize(n, 0);
    beta_.setSize(n, 0);
    shearRate_.setSize(n, 0);
    shearPull_.setSize(n, Zero);

    for (label i = 0; i < nFluid_; ++i)
    {
        const label celli =
            seedCells_.size() == nFluid_ ? seedCells_[i] : mesh_.findCell(x_[i]);
        const scalar a = cellAlpha[celli];
        if (a < 0 || a > alphaMax)
        {
            FatalIOErrorInFunction(sediment_->dict())
                << "Initial " << fieldName << " = " << a << " in cell "
                << celli << " at " << x_[i] << nl
                << "    allowed range: [0, alphaMax = " << alphaMax
                << "] (entry 'alphaMax' in " << sediment_->dict().name() << ")"
                << nl << exit(FatalIOError);
        }
        alphaS_[i] = a;
    }

    if (poreWaterUnsaturated())
    {
        initialisePoreState();
    }

    if (stress_->dilatant())
    {
        initialisePacking();
    }

    const word init(dict_.getOrDefault<word>("sedimentInitialisation", "given"));
    if (init == "lithostatic")
    {
        compactUnderOwnWeight();
    }
    else if (init != "given")
    {
        FatalIOErrorInFunction(dict_)
            << "Unknown sedimentInitialisation " << init << " in "
            << dict_.name() << nl << "    valid: (given lithostatic)" << nl
            << exit(FatalIOError);
    }

    if (conservation_ == conservationType::conservative)
    {
        setConservedAmounts();
    }

    Info<< "    sediment " << sediment_->name() << ": volume "
        << sedimentVolume() << " in " << nFluid_ << " particles" << nl;
}


void Foam::SPH::mixtureCloud::initialisePacking()
{
    // The initial alpha^s is the packing of the grains; looser than the
    // contact network's onset it is the onset (the law as it stands)
    const label n = x_.size();
    const scalar alphaContact = stress_->alphaMinFriction();
    packing_.setSize(n, alphaContact);
    dpackingdt_.setSize(n, 0);
    for (label i = 0; i < nFluid_; ++i)
    {
        packing_[i] = max(alphaS_[i], alphaContact);
    }
    if (stress_->dilatancy().consolidation())
    {
        // Drained at the start: no excess pore pressure
        poreExcess_.setSize(n, 0);
        dporeExcessdt_.setSize(n, 0);
        consolidationCoeff_.setSize(n, 0);
        if (stress_->dilatancy().swelling())
        {
            // A skeleton looser than the critical state is normally
            // consolidated at the start (sigma'_c: its first effective
            // stress, advanceFields); a denser one is overconsolidated
            // (dry of critical: Been & Jefferies 1985's state parameter
            // < 0), inside its yield surface at the stresses of a bed:
            // on the swelling line from the start (sigma'_c unbounded)
            const scalar alphaCritical = stress_->dilatancy().alphaEq(0);
            preconsolidation_.setSize(n, 0);
            for (label i = 0; i < nFluid_; ++i)
            {
                if (packing_[i] > alphaCritical)
                {
                    preconsolidation_[i] = GREAT;
                }
            }
            preconsolidation0_ = preconsolidation_;
        }
    }
}


Foam::scalar Foam::SPH::mixtureCloud::poreExcessDrainage(const label a) const
{
    // div(c_v grad p_e), the SPH Laplacian of the dispersion term over the
    // fluid neighbours (walls: no flux); a neighbour without contact
    // network is drained water, p_e = 0 at the skeleton's c_v
    const scalar alphaContact = stress_->alphaMinFriction();
    const scalar eta2 = 0.01*h_*h_;
    kernelPairs& pairs = kernelScratch();
    gatherKernelPairs(a, nFluid_, true, pairs);
    const scalar pA = poreExcess_[a];
    const scalar cA = consolidationCoeff_[a];
    scalar sum = 0;
    for (label k = 0; k < pairs.size(); ++k)
    {
        const label b = pairs.b[k];
        const bool drained = alphaS_[b] < alphaContact;
        const scalar cB = drained ? cA : consolidationCoeff_[b];
        const scalar pB = drained ? 0 : poreExcess_[b];
        sum +=
            V_[b]*(cA + cB)*(pA - pB)*pairs.f[k]*pairs.r2[k]
           /(pairs.r2[k] + eta2);
    }
    return sum;
}


bool Foam::SPH::mixtureCloud::poreWaterUnsaturated() const
{
    const word name
    (
        dict_.getOrDefault<word>
        (
            "poreWater", poreWaterNames[poreWaterType::saturated]
        )
    );
    if (!poreWaterNames.found(name))
    {
        FatalIOErrorInFunction(dict_)
            << "Unknown poreWater " << name << " in " << dict_.name() << nl
            << "    valid: " << poreWaterNames.sortedToc() << nl
            << exit(FatalIOError);
    }
    return poreWaterNames[name] == poreWaterType::unsaturated;
}


void Foam::SPH::mixtureCloud::initialisePoreState()
{
    const label n = x_.size();
    const word fieldName(sediment_->fieldName("unsaturated"));
    const tmp<scalarField> tcellFlag(readCellField(fieldName));
    const scalarField& cellFlag = tcellFlag();

    // omega: 1 saturated (walls and free water included), 0 unsaturated
    wetting_.setSize(n, 1);
    dwettingdt_.setSize(n, 0);
    wetLength_.setSize(n, 0);
    wetLengthNext_.setSize(n, 0);

    const scalar rho0 = eos_->rho0();
    label nUnsat = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        const label celli =
            seedCells_.size() == nFluid_ ? seedCells_[i] : mesh_.findCell(x_[i]);
        const scalar flag = cellFlag[celli];
        if (flag != 0 && flag != 1)
        {
            FatalIOErrorInFunction(dict_)
                << "Initial " << fieldName << " = " << flag << " in cell "
                << celli << " at " << x_[i] << " (poreWater unsaturated in "
                << dict_.name() << ")" << nl
                << "    allowed: 0 (saturated) or 1 (unsaturated)" << nl
                << exit(FatalIOError);
        }
        if (flag == 1 && alphaS_[i] > 0)
        {
            // Atmospheric pore pressure: the held water at its reference
            // density (not the hydrostatic one from the column's top); the
            // particle fills its lattice cell at it
            wetting_[i] = 0;
            rho_[i] = rho0;
            p_[i] = 0;
            m_[i] = rho0*pow(dp_, nDim_);
            ++nUnsat;
        }
    }
    reduce(nUnsat, sumOp<label>());

    Info<< "    poreWater unsaturated: " << nUnsat << " particles with air in"
        << " their pores (" << fieldName << " = 1)" << nl;
}


Foam::label Foam::SPH::mixtureCloud::nUnsaturated() const
{
    label count = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        if (unsaturated(i)) ++count;
    }
    return returnReduce(count, sumOp<label>());
}


void Foam::SPH::mixtureCloud::advanceWetting
(
    const scalar dt,
    const bool fromOld
)
{
    // omega from its start value; a particle reaching 1 is saturated, with
    // the wetted length of the neighbour that wetted it.  Nothing else
    // changes at the switch (its s and m^f are kept: conserved exactly)
    const scalarField& start = fromOld ? wetting0_ : wetting_;
    #pragma omp for schedule(static) nowait
    for (label i = 0; i < nFluid_; ++i)
    {
        if (start[i] >= 1)
        {
            // Saturated: the wetted length of the last evaluation (the
            // shortest path from the free water through saturated sand)
            wetting_[i] = 1;
            wetLength_[i] = wetLengthNext_[i];
            continue;
        }
        const scalar omega = start[i] + dt*dwettingdt_[i];
        if (omega >= 1)
        {
            wetLength_[i] = wetLengthNext_[i];
        }
        wetting_[i] = min(omega, scalar(1));
    }
}


void Foam::SPH::mixtureCloud::compactUnderOwnWeight()
{
    const scalar magG = mag(g_);
    if (magG < VSMALL || !stress_->active()) return;

    const vector up(-g_/magG);
    direction vertical = 0;
    for (direction d = 1; d < vector::nComponents; ++d)
    {
        if (mag(up[d]) > mag(up[vertical])) vertical = d;
    }

    // Top of the sediment in each lattice column
    const point origin(mesh_.bounds().min());
    auto columnOf = [&](const point& x)
    {
        labelVector key;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            key[d] = d == vertical ? 0 : label(floor((x[d] - origin[d])/dp_));
        }
        return key;
    };
    HashTable<scalar, labelVector, Hash<labelVector>> bedTop;
    for (label i = 0; i < nFluid_; ++i)
    {
        if (alphaS_[i] <= 0) continue;
        const labelVector key(columnOf(x_[i]));
        const scalar z = up & x_[i];
        auto iter = bedTop.find(key);
        if (iter.found()) *iter = max(*iter, z); else bedTop.insert(key, z);
    }
    combineColumnTops(bedTop);  // parallel: the columns of all processors

    // Each particle's rank below the top of its column, layers of the
    // lattice's thickness along the vertical
    const scalar layer = dp_*mag(up[vertical]);
    auto rankOf = [&](const label i)
    {
        return label(std::round((bedTop[columnOf(x_[i])] - (up & x_[i]))/layer));
    };
    label maxRank = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        if (alphaS_[i] > 0) maxRank = max(maxRank, rankOf(i));
    }
    reduce(maxRank, maxOp<label>());

    // The compaction that carries the submerged weight of the sediment
    // above, layer by layer from the top: at the centre of layer k
    //     P^s(alpha_k) = g' layer (sum_{j<k} alpha_j + alpha_k/2),
    // g' = (rho^s - rho^f) |g| (the overburden of the layers above, not
    // alpha_k times the depth, which overstates it where alpha^s grows
    // with depth).  Columns are taken as contiguous from their top.
    const scalar submerged = (sediment_->rho() - water_->rho())*magG;
    const scalar alphaTop = sediment_->alphaMax() - 1e-6;

    // With a dilatancy the law acts on the elastic part of the packing:
    // the layers' law at the mean structural packing of the sediment
    // (exact for a uniform initial packing), each particle then keeping
    // its own packing plus the layer's elastic compaction
    scalar shift = 0;
    if (packing_.size())
    {
        scalar sum = 0, count = 0;
        for (label i = 0; i < nFluid_; ++i)
        {
            if (alphaS_[i] <= 0) continue;
            sum += packing_[i] - stress_->alphaMinFriction();
            count += 1;
        }
        reduce(sum, sumOp<scalar>());
        reduce(count, sumOp<scalar>());
        shift = count > 0 ? sum/count : 0;
    }
    // The layers' alpha^s by rank; bulk (poreWater unsaturated): the
    // held water's weight rho^f |g| layer (k + 1/2) carried as well (no
    // buoyancy)
    auto layersLaw = [&](const bool bulk) -> scalarList
    {
        scalarList alphaOfRank(maxRank + 1, scalar(0));
        scalar above = 0;
        forAll(alphaOfRank, k)
        {
            const scalar heldWater =
                bulk ? water_->rho()*magG*layer*(k + 0.5) : 0;
            auto excess = [&](const scalar a) -> scalar
            {
                const scalar P =
                    stress_->compactionPressure(a - shift)
                  - submerged*layer*(above + 0.5*a);
                return bulk ? P - heldWater : P;
            };
            // excess rises monotonically from its negative value at
            // alphaMinFriction
            scalar lo = min(stress_->alphaMinFriction() + shift, alphaTop);
            scalar hi = alphaTop;
            for (label iter = 0; iter < 60; ++iter)
            {
                const scalar mid = 0.5*(lo + hi);
                (excess(mid) < 0 ? lo : hi) = mid;
            }
            alphaOfRank[k] = hi;
            above += hi;
        }
        return alphaOfRank;
    };
    const scalarList alphaOfRank(layersLaw(false));
    const scalarList alphaOfRankBulk
    (
        wetting_.size() ? layersLaw(true) : scalarList()
    );

    // in every particle holding sediment (raised or lowered)
    scalar added = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        if (alphaS_[i] <= 0) continue;
        const label rank = min(max(rankOf(i), 0), maxRank);
        scalar a = unsaturated(i) ? alphaOfRankBulk[rank] : alphaOfRank[rank];
        if (packing_.size())
        {
            const scalar own = packing_[i] - stress_->alphaMinFriction();
            a = min(a + own - shift, sediment_->alphaMax());
        }
        // contactPacking referenceWater: a is the packing at the
        // reference water density; the particle's water starts compressed
        // by its hydrostatic pressure (sphCloud::setHydrostaticDensity)
        if (contactAtReferenceWater_ && !unsaturated(i))
        {
            a = min
            (
                packingAtWaterDensity(a, rho_[i]/eos_->rho0()),
                sediment_->alphaMax()
            );
        }
        added += (a - alphaS_[i])*V0_[i];
        alphaS_[i] = a;
    }
    reduce(added, sumOp<scalar>());

    Info<< "    sedimentInitialisation lithostatic: sediment volume changed by "
        << added << nl;
}


inline __attribute__((always_inline))
Foam::scalar Foam::SPH::mixtureCloud::volume(const label i) const
{
    return
        conservation_ == conservationType::conservative
      ? sedVol_[i] + waterMass_[i]/rho_[i]
      : paperVolume(i);
}


Foam::scalar Foam::SPH::mixtureCloud::paperVolume(const label i) const
{
    // Eq. (12) with constant rho^s: only the water part is compressible
    const scalar a = alphaS_[i];
    const scalar rhoS = sediment_->rho();
    return
        V0_[i]*(a*rhoS + (1 - a)*eos_->rho0())
       /(a*rhoS + (1 - a)*rho_[i]);
}


void Foam::SPH::mixtureCloud::setConservedAmounts()
{
    const label n = x_.size();
    sedVol_.setSize(n, 0);
    dsedVoldt_.setSize(n, 0);
    waterMass_.setSize(n, 0);
    partialDensity_.setSize(n, 0);
    for (label i = 0; i < nFluid_; ++i)
    {
        const scalar V = paperVolume(i);
        sedVol_[i] = alphaS_[i]*V;
        waterMass_[i] = (1 - alphaS_[i])*rho_[i]*V;
    }
}


inline __attribute__((always_inline))
Foam::scalar Foam::SPH::mixtureCloud::updateFromConservedAmounts
(
    const label i
)
{
    const scalar V = waterMass_[i]/partialDensity_[i];
    const scalar alphaMax = sediment_->alphaMax();
    const scalar s = min(max(sedVol_[i], 0), alphaMax*V);
    const scalar clipped = sedVol_[i] - s;

    sedVol_[i] = s;
    alphaS_[i] = s/V;
    rho_[i] = waterMass_[i]/(V - s);
    return clipped;
}


void Foam::SPH::mixtureCloud::updateClosures()
{
    const label n = x_.size();
    const scalar rhoS = sediment_->rho();
    const scalar deltaRho = rhoS - water_->rho();

    // Inside the evaluation's parallel region (sphCloud::evaluate): each
    // loop shared out, each thread's largest values reduced at the end
    kernelPairs& pairs = kernelScratch();

    // Fluid: volume, normal stress, drag, the fastest acoustic mode; shear
    // rate for mu^s
    scalar maxSound2 = 0, maxNu = 0, maxLambda = 0, maxCv = 0;
    label nContact = 0, nDiluted = 0;
    const scalar c0Sqr = sqr(eos_->c0());

    // The walls' kernel pairs kept for the second wall pass (sized by one
    // thread while the others start the fluid loop, whose closing barrier
    // orders it before the first wall pass)
    const bool keepWallPairs = stress_->active();
    const labelList& start = search_.neighbourStart();
    const label wallStart = start[nFluid_];
    #pragma omp single nowait
    {
        if (keepWallPairs)
        {
            const label nSlots = start[n] - wallStart;
            if (wallPairB_.size() < nSlots)
            {
                wallPairB_.setSize(nSlots);
                wallPairW_.setSize(nSlots);
            }
            wallPairCount_.setSize(n - nFluid_);
        }
        // The closing reduction's slots, for this team (its first use is
        // after the fluid loop's barrier)
        closureReduction_.setThreads(nTeamThreads());
    }

    // Planar in x-y (planarXY_): every particle at the first one's z,
    // every fluid u^f and u^s and every wall's uWall without z component,
    // exactly (counted off-plane otherwise, NaN included); gravity without
    // z component (below)
    const scalar zPlane = n ? x_[0].z() : 0;
    label nOffPlane = 0;

    // Each thread on its own particles first (ownedSchedule, sphOpenMP.H:
    // those of the step's element-wise loops and of the pair loop), in
    // chunks [f, e); the loops' bodies here, their sums in registers
    const bool stressActive = stress_->active();
    ownedSchedule::range fluidRange(owned_, nFluid_, sphChunk);
    for (label f = 0, e = 0; fluidRange.next(f, e);)
    for (label a = f; a < e; ++a)
    {
        if (!(x_[a].z() == zPlane && u_[a].z() == 0 && Us_[a].z() == 0))
        {
            ++nOffPlane;
        }
        V_[a] = volume(a);
        const scalar alpha = alphaS_[a];
        const scalar packing = stressActive ? contactPacking(a) : 0;
        Ps_[a] = stressActive ? stress_->pressure(packing) : 0;

        const scalar magUr = mag(u_[a] - Us_[a]);
        beta_[a] = drag_->K(alpha, magUr);

        const scalar alphaF = 1 - alpha;
        const scalar lambda =
            beta_[a]/(alphaF*rho_[a]) + beta_[a]/(max(alpha, residualAlpha_)*rhoS);
        maxLambda = max(maxLambda, lambda);

        const scalar modulus =
            stressActive ? stress_->pressureModulus(packing) : 0;
        const scalar csSqr = modulus/rhoS;
        if (poreExcess_.size())
        {
            // porePressure consolidation: c_v of the grains in contact
            consolidationCoeff_[a] =
                alpha >= stress_->alphaMinFriction()
              ? dilatancyModel::consolidationCoefficient
                (
                    alpha, consolidationModulus(a), drag_->K(alpha, 0)
                )
              : 0;
            maxCv = max(maxCv, consolidationCoeff_[a]);
        }
        maxSound2 =
            max(maxSound2, fastWaveSpeedSqr(c0Sqr, csSqr, alpha, rho_[a]/rhoS));
    }
    teamBarrier();

    // Walls: water volume, extrapolated sediment state (the reduction of
    // nOffPlane below is this loop's closing barrier)
    ownedSchedule::range wallRange(owned_, n - nFluid_, sphChunk);
    for (label f = 0, e = 0; wallRange.next(f, e);)
    for (label w = nFluid_ + f; w < nFluid_ + e; ++w)
    {
        if (!(x_[w].z() == zPlane && uWall_[w].z() == 0)) ++nOffPlane;
        V_[w] = m_[w]/rho_[w];

        scalar sumW = 0, sumAlphaW = 0, sumPsW = 0;
        vector sumAlphaRW(Zero), sumUsW(Zero);
        gatherKernelPairs(w, nFluid_, false, pairs);
        for (label k = 0; k < pairs.size(); ++k)
        {
            const label f = pairs.b[k];
            const vector& rwf = pairs.rab[k];
            const scalar Wwf = pairs.f[k];
            sumW += Wwf;
            sumAlphaW += alphaS_[f]*Wwf;
            sumPsW += Ps_[f]*Wwf;
            sumAlphaRW += (alphaS_[f]*Wwf)*rwf;
            sumUsW += Wwf*Us_[f];
        }
        if (keepWallPairs)
        {
            const label offset = start[w] - wallStart;
            for (label k = 0; k < pairs.size(); ++k)
            {
                wallPairB_[offset + k] = pairs.b[k];
                wallPairW_[offset + k] = pairs.f[k];
            }
            wallPairCount_[w - nFluid_] = pairs.size();
        }
        if (sumW > VSMALL)
        {
            alphaS_[w] = sumAlphaW/sumW;
            Ps_[w] = max((sumPsW + deltaRho*(g_ & sumAlphaRW))/sumW, 0);
            Us_[w] = -sumUsW/sumW;
        }
        else
        {
            alphaS_[w] = 0;
            Ps_[w] = 0;
            Us_[w] = Zero;
        }
    }

    // The 2D case in the x-y plane as its particles stand (the walls' u^s,
    // weighted means of the fluid's, have no z component either)
    const bool planar =
        nDim_ == 2 && mesh_.solutionD().z() < 0 && g_.z() == 0
     && countReduction_.reduce(nOffPlane, plusOp<label>()) == 0;
    #pragma omp master
    planarXY_ = planar;
    threadProfile::mark(threadProfile::closures);

    // Sediment effective viscosity from the sediment shear rate
    if (stress_->active())
    {
        ownedSchedule::range shearRange(owned_, nFluid_, sphChunk);
        for (label f = 0, e = 0; shearRange.next(f, e);)
        for (label a = f; a < e; ++a)
        {
            // mixtureRates applies the contact stresses where grains touch
            const bool contact = alphaS_[a] >= stress_->alphaMinFriction();
            if (contact) ++nContact;
            else if (dilutedReaction_ && alphaS_[a] > 0) ++nDiluted;

            // The shear rate (a neighbour pass) only where mu^s or the
            // packing rate depends on it: mu^s of a particle without
            // contact pressure is 0 for muI (the clear water, most of a
            // scene's particles), the same value with magD = 0.
            // The friction's normal stress: P^s, or the effective stress
            // with porePressure consolidation; suctionStress (poreWater
            // unsaturated): an unsaturated particle in contact takes its
            // friction at that + sigma_s (Description: the moist sand's
            // apparent cohesion)
            const scalar PsFriction =
                suctionStress_ > 0 && contact && wetting_[a] < 1
              ? frictionPressure(a) + suctionStress_
              : frictionPressure(a);
            const bool needRate =
                stress_->viscosityNeedsShearRate(alphaS_[a], PsFriction)
             || (packing_.size() && contact);
            const scalar magD = needRate ? skeletonShearRate(a, planar) : 0;
            muS_[a] = stress_->viscosity(alphaS_[a], PsFriction, magD);

            // Dilatancy: the structural packing moves with the plastic
            // strain of a contact network only
            if (packing_.size())
            {
                dpackingdt_[a] =
                    contact
                  ? stress_->packingRate(alphaS_[a], PsFriction, magD)
                  : 0;
            }
            if (poreExcess_.size())
            {
                // porePressure consolidation: the plastic volume change is
                // the pore pressure's source; alpha_0 stays (P^s follows
                // the grains' packing)
                dporeExcessdt_[a] =
                    contact
                  ? dilatancyModel::undrainedPoreRate
                    (
                        consolidationModulus(a), dpackingdt_[a]
                    )
                  + poreExcessDrainage(a)
                  : 0;
                dpackingdt_[a] = 0;
            }
            maxNu = max(maxNu, muS_[a]/(max(alphaS_[a], 0.1)*rhoS));
        }
        teamBarrier();

        // (the closing reduction below is this loop's barrier)
        ownedSchedule::range wallShearRange(owned_, n - nFluid_, sphChunk);
        for (label f = 0, e = 0; wallShearRange.next(f, e);)
        for (label w = nFluid_ + f; w < nFluid_ + e; ++w)
        {
            // The first wall pass's pairs, in its order
            scalar sumW = 0, sumMuW = 0;
            const label offset = start[w] - wallStart;
            const label nPairs = wallPairCount_[w - nFluid_];
            for (label k = offset; k < offset + nPairs; ++k)
            {
                const label f = wallPairB_[k];
                const scalar Wwf = wallPairW_[k];
                sumW += Wwf;
                sumMuW += muS_[f]*Wwf;
            }
            muS_[w] = sumW > VSMALL ? sumMuW/sumW : 0;
        }
    }

    // The team's extremes and counts in one reduction (max and integer
    // sums: exact in any order); its barrier closes the loops above
    closureExtremes part;
    part.sound2 = maxSound2;
    part.nu = maxNu;
    part.lambda = maxLambda;
    part.cv = maxCv;
    part.nContact = nContact;
    part.nDiluted = nDiluted;
    const closureExtremes all = closureReduction_.reduce
    (
        part,
        [](const closureExtremes& x, const closureExtremes& y)
        {
            closureExtremes r;
            r.sound2 = max(x.sound2, y.sound2);
            r.nu = max(x.nu, y.nu);
            r.lambda = max(x.lambda, y.lambda);
            r.cv = max(x.cv, y.cv);
            r.nContact = x.nContact + y.nContact;
            r.nDiluted = x.nDiluted + y.nDiluted;
            return r;
        }
    );
    nContact = all.nContact;
    nDiluted = all.nDiluted;
    #pragma omp master
    {
        maxSoundSpeed_ = sqrt(all.sound2);
        maxNuS_ = all.nu;
        maxDragRate_ = all.lambda;
        if (poreExcess_.size())
        {
            maxConsolidationCoeff_ = all.cv;
        }
    }
    threadProfile::mark(threadProfile::skeletonShear);

    countEvaluations(termName("drag", drag_->type()), nFluid_);
    if (stress_->active())
    {
        countEvaluations(termName("sedimentStress", stress_->type()), nContact);
        if (dilutedReaction_)
        {
            countEvaluations(termName("dilutedContact", "reaction"), nDiluted);
        }
        if (packing_.size())
        {
            countEvaluations
            (
                termName("dilatancy", stress_->dilatancy().type()), nContact
            );
        }
        if (poreExcess_.size())
        {
            countEvaluations
            (
                termName("dilatancyPorePressure", "consolidation"), nContact
            );
        }
    }
}


Foam::scalar Foam::SPH::mixtureCloud::skeletonShearRate
(
    const label a,
    const bool planar
) const
{
    const scalar alphaContact = stress_->alphaMinFriction();

    // grad u^s: G_ij = sum_b V_b (gradW)_i (u^s_b - u^s_a)_j over the
    // skeleton only.  A clear-water neighbour's u^s is the settling
    // velocity of a grain it does not hold (about 4 cm/s below u^f for
    // 0.3 mm sand): counted, it shows a shear of |w_s|/dp at every bed
    // surface and melts the friction of the top layer.  The truncated
    // support is then corrected to first order, G = L^-1 G with
    // L = sum_b V_b gradW (x_b - x_a) (the identity for a full support).
    //
    // The skeleton's pairs (the walls and the fluid neighbours whose grains
    // touch) are gathered first, so that the kernel is evaluated for them
    // only; L and G are then summed in two passes (each sum over the same
    // pairs in the same order as in one loop, bitwise equal: one loop
    // carrying both tensors' 18 sums spills them to memory at every pair)
    kernelPairs& pairs = kernelScratch();
    {
        const labelList& start = search_.neighbourStart();
        const labelList& nbr = search_.neighbours();
        const scalar r2Max = sqr(search_.radius());
        const point& xa = x_[a];
        const label nCandidates = start[a + 1] - start[a];
        pairs.b.setSize(nCandidates);
        pairs.rab.setSize(nCandidates);
        pairs.r2.setSize(nCandidates);
        label n = 0;
        for (label k = start[a]; k < start[a + 1]; ++k)
        {
            const label b = nbr[k];
            if (b < nFluid_ && alphaS_[b] < alphaContact) continue;
            const vector rab = xa - x_[b];
            const scalar r2 = magSqr(rab);
            if (r2 < r2Max)
            {
                pairs.b[n] = b;
                pairs.rab[n] = rab;
                pairs.r2[n] = r2;
                ++n;
            }
        }
        pairs.b.setSize(n);
        pairs.rab.setSize(n);
        pairs.r2.setSize(n);
        pairs.f.setSize(n);
        kernel_->gradientFactors(n, pairs.r2.data(), pairs.f.data());
    }

    // L; V_b gradW kept in place of r_ab for G
    tensor G(Zero), L(Zero);
    const vector usA = Us_[a];
    if (planar)
    {
        // The x-y components only: with r_ab and u^s exactly without z
        // component the z row and column of both sums are +0 (terms +-0
        // added to +0), the x-y entries the same operations: bitwise equal
        // to the full tensors
        scalar Lxx = 0, Lxy = 0, Lyx = 0, Lyy = 0;
        for (label k = 0; k < pairs.size(); ++k)
        {
            const vector rab = pairs.rab[k];
            const scalar VF = V_[pairs.b[k]]*pairs.f[k];
            const scalar gx = VF*rab.x(), gy = VF*rab.y();
            Lxx -= gx*rab.x();
            Lxy -= gx*rab.y();
            Lyx -= gy*rab.x();
            Lyy -= gy*rab.y();
            pairs.rab[k].x() = gx;
            pairs.rab[k].y() = gy;
        }
        scalar Gxx = 0, Gxy = 0, Gyx = 0, Gyy = 0;
        for (label k = 0; k < pairs.size(); ++k)
        {
            const vector& VgradW = pairs.rab[k];
            const vector& usB = Us_[pairs.b[k]];
            const scalar dx = usB.x() - usA.x(), dy = usB.y() - usA.y();
            Gxx += VgradW.x()*dx;
            Gxy += VgradW.x()*dy;
            Gyx += VgradW.y()*dx;
            Gyy += VgradW.y()*dy;
        }
        L.xx() = Lxx; L.xy() = Lxy; L.yx() = Lyx; L.yy() = Lyy;
        G.xx() = Gxx; G.xy() = Gxy; G.yx() = Gyx; G.yy() = Gyy;
    }
    else
    {
        for (label k = 0; k < pairs.size(); ++k)
        {
            const vector rab = pairs.rab[k];
            const vector VgradW = V_[pairs.b[k]]*pairs.f[k]*rab;
            L -= VgradW*rab;
            pairs.rab[k] = VgradW;
        }
        for (label k = 0; k < pairs.size(); ++k)
        {
            G += pairs.rab[k]*(Us_[pairs.b[k]] - usA);
        }
    }

    // The empty direction of a 2D case: identity in L, no strain in D
    const Vector<label>& solD = mesh_.solutionD();
    if (solD.x() < 0) L.xx() = 1;
    if (solD.y() < 0) L.yy() = 1;
    if (solD.z() < 0) L.zz() = 1;

    // A particle with too few skeleton neighbours for the correction
    // (det L well below its full-support value 1) keeps the plain sum
    if (det(L) > 0.1)
    {
        G = inv(L) & G;
    }

    symmTensor D(symm(G));
    const scalar meanRate = tr(D)/nDim_;
    if (solD.x() > 0) D.xx() -= meanRate;
    if (solD.y() > 0) D.yy() -= meanRate;
    if (solD.z() > 0) D.zz() -= meanRate;

    return sqrt(2*magSqr(D));
}


inline __attribute__((always_inline))
Foam::scalar Foam::SPH::mixtureCloud::pairSedimentFlux
(
    const label a,
    const label b,
    const scalar qa,
    const vector& gradW
) const
{
    const scalar alphaB = alphaS_[b];
    const scalar qb = (Us_[b] - u_[b]) & gradW;

    if (sedimentFlux_ == sedimentFluxType::meanDrift)
    {
        // Sediment crosses from a to b where the mean drift u^s - u^f
        // points along gradW (towards b), carrying the upwind particle's
        // alpha^s: a particle without sediment cannot give any, whatever
        // its neighbour's flux
        const scalar q = 0.5*(qa + qb);
        return (q > 0 ? alphaS_[a] : alphaB)*q;
    }

    // Godunov's flux of the sedimentation law d(alpha)/dt + div(alpha w) = 0
    // between the states of a and b (Kynch): from the looser to the denser
    // state the smaller of the two particles' fluxes alpha w.gradW passes,
    // from the denser to the looser the larger.  Sediment falling on a
    // packed particle, whose own grains rest, stops there instead of
    // crowding into it; between equal drifts it is the upwind flux.  Ties
    // are ordered by the particles' ids, so that a and b see the same flux.
    const scalar ja = alphaS_[a]*qa, jb = alphaB*qb;
    const bool looserA =
        alphaS_[a] < alphaB || (alphaS_[a] == alphaB && id_[a] < id_[b]);
    return looserA ? min(ja, jb) : max(ja, jb);
}


void Foam::SPH::mixtureCloud::mixtureRates
(
    const label a,
    const bool fast,
    const scalar alphaContact
)
{
    // Contact stresses act on the sediment of a only where its grains touch
    // (alpha^s >= alphaMinFriction, where the compaction law starts): a
    // clear-water particle next to the bed feels no push from it
    // (alphaContact: alphaMinFriction, above 1 without a stress model)
    const bool stress = alphaS_[a] >= alphaContact;
    if (fast)
    {
        if (stress)
        {
            // The skeleton's particles
            if (planarXY_) mixtureRatesWith<true, true, false, true, false>(a);
            else mixtureRatesWith<true, true, false, false, false>(a);
        }
        else if (alphaS_[a] == 0)
        {
            // Clear water (most particles of a scene)
            if (planarXY_) mixtureRatesWith<true, false, true, true, false>(a);
            else mixtureRatesWith<true, false, true, false, false>(a);
        }
        else if (dilutedReaction_ && alphaContact <= 1)
        {
            // Diluted sediment beside the skeleton (dilutedContact
            // reaction): the contact pairs' reaction on its grains
            if (planarXY_) mixtureRatesWith<true, false, false, true, true>(a);
            else mixtureRatesWith<true, false, false, false, true>(a);
        }
        else
        {
            if (planarXY_) mixtureRatesWith<true, false, false, true, false>(a);
            else mixtureRatesWith<true, false, false, false, false>(a);
        }
    }
    else
    {
        mixtureRatesWith<false, false, false, false, false>(a);
    }
    if (laminarInterface_)
    {
        addInterfaceViscosity(a);
    }
}


void Foam::SPH::mixtureCloud::addInterfaceViscosity(const label a)
{
    // interfaceViscosity laminar: a pair across the skeleton's surface
    // (exactly one of a, b at alpha^s >= alphaMinFriction: the same test
    // from either side, so the pair forces stay antisymmetric) takes
    // Morris's term with the water's nu in place of the artificial one
    // that the pair loop (mixtureRatesWith) added to du^f_a/dt.  Its own
    // loop over a's neighbours: the pair loop is left as it is without
    // the option
    const labelList& start = search_.neighbourStart();
    const labelList& nbr = search_.neighbours();
    const scalar r2Max = sqr(search_.radius());
    const scalar eta2 = 0.01*h_*h_;
    const scalar nu = water_->nu();
    const scalar alphaSkeleton = stress_->alphaMinFriction();
    const bool skeletonA = alphaS_[a] >= alphaSkeleton;

    sphPair pair;
    pair.rhoA = rho_[a];
    vector correction(Zero);
    for (label k = start[a]; k < start[a + 1]; ++k)
    {
        const label b = nbr[k];
        if (b >= nFluid_ || (alphaS_[b] >= alphaSkeleton) == skeletonA)
        {
            continue;
        }
        pair.rab = x_[a] - x_[b];
        pair.r2 = magSqr(pair.rab);
        if (pair.r2 >= r2Max) continue;
        pair.F = kernel_->F(sqrt(pair.r2));
        pair.uab = u_[a] - u_[b];
        pair.rhoB = rho_[b];
        pair.mB = V_[b]*rho_[b];
        correction += laminarForArtificial(pair, nu, eta2);
    }
    // as the pair loop's viscous sum: per unit mass of a's water
    dudt_[a] += correction/(1 - alphaS_[a]);
}


inline Foam::vector Foam::SPH::mixtureCloud::laminarForArtificial
(
    const sphPair& pair,
    const scalar nu,
    const scalar eta2
) const
{
    // Morris's term (doc/model.md §3.4), the form of viscosityModels::Morris
    const vector laminar =
        (
            pair.mB*4*nu*pair.r2*pair.F
           /((pair.rhoA + pair.rhoB)*(pair.r2 + eta2))
        )*pair.uab;
    const viscosityModels::artificial& artificial =
        static_cast<const viscosityModels::artificial&>(*viscosity_);
    return laminar - artificial.acceleration(pair, eos_->c0());
}


template<bool Fast, bool Stress, bool Clear, bool Planar, bool Diluted>
void Foam::SPH::mixtureCloud::mixtureRatesWith(const label a)
{
    const scalar rhoS = sediment_->rho();
    const scalar eta2 = 0.01*h_*h_;
    const bool stress =
        Fast
      ? Stress
      : stress_->active() && alphaS_[a] >= stress_->alphaMinFriction();
    // dilutedContact reaction: a holds sediment below alphaMinFriction;
    // the pairs with its skeleton neighbours push its grains (Description)
    const bool diluted =
        Fast
      ? Diluted
      : dilutedReaction_ && stress_->active() && !stress && alphaS_[a] > 0;
    const scalar alphaContactMin =
        diluted ? stress_->alphaMinFriction() : scalar(0);
    const bool conservative =
        Fast || conservation_ == conservationType::conservative;
    const bool disperse = !Fast && dispersion_->active();
    const scalar Da = disperse ? dispersion_->diffusivity(nut_[a]) : 0;

    // poreWater unsaturated (the run-time path only): the wetting front
    // (Description).  Its rate is evaluated for a particle unsaturated now
    // or at the start of the step: a stage of a multi-stage scheme that
    // has taken omega past 1 (the symplectic predictor) must not zero the
    // rate that the step's final stage integrates omega with from its start
    // value, or the particle returns below 1 and stalls there for good
    const bool unsatScene = !Fast && wetting_.size();
    const bool unsatA =
        unsatScene
     && (wetting_[a] < 1 || (wetting0_.size() && wetting0_[a] < 1));
    scalar wettingRate = 0, wetLengthNext = 0;
    scalar frontSpeed = 0, headScale = 0;
    // A saturated particle: its wetted length relaxed to the shortest path
    // through saturated neighbours, L_a = min_b (L_b + l_ab), if it is
    // inside the sand (its alpha^s, or most of its fluid neighbours',
    // at least alphaMinFriction); 0 outside (free water)
    const bool relaxA = unsatScene && !unsatA;
    const scalar alphaSand = stress_->alphaMinFriction();
    scalar shortestPath = GREAT;
    label nFluidNeighbours = 0, nSandNeighbours = 0;
    vector up(Zero);
    if (unsatA)
    {
        // Darcy's front speed per unit hydraulic gradient, k/alpha^f =
        // alpha^f rho0 |g|/beta(alpha^s, 0) of the cloud's drag law
        const scalar magG = mag(g_);
        const scalar alphaF = 1 - alphaS_[a];
        const scalar beta0 = drag_->K(alphaS_[a], 0);
        frontSpeed = beta0 > VSMALL ? alphaF*eos_->rho0()*magG/beta0 : GREAT;
        headScale = magG > VSMALL ? 1/(eos_->rho0()*magG) : 0;
        up = magG > VSMALL ? -g_/magG : vector::zero;
    }

    const std::integral_constant<bool, Planar> xy{};

    const scalar alphaA = alphaS_[a];
    const vector& usA = Us_[a];
    const vector slipA = u_[a] - usA;          // u^f - u^s
    // The harmonic-mean shear of a pair vanishes where either mu^s is 0
    // (an exact zero added to the sums: skipped, bitwise the same)
    const bool shearA = stress && muS_[a] != 0;

    scalar alphaDivUs = 0, alphaAdvection = 0, sedFlux = 0;
    // Turbulent dispersion: div(D_t grad alpha^s), the SPH Laplacian
    //   sum_b V_b (D_a + D_b)(alpha_a - alpha_b) F r^2/(r^2 + 0.01 h^2)
    scalar dispersion = 0;
    vector sedimentPressure(Zero), usAdvection(Zero);

    // The shear term sum_b k_ab (u^s_b - u^s_a), k_ab >= 0, split into its
    // diagonal sum_b k_ab and its pull sum_b k_ab u^s_b, so that
    // advanceVelocities can take u^s_a implicitly (no viscous step limit)
    scalar shearDiagonal = 0;
    vector shearPull(Zero);

    // The sediment terms, in the water terms' pair loop (forced inline:
    // g++ otherwise calls it per pair through its closure, its sums kept
    // in memory; the same operations in the same order, bitwise equal)
    auto sedimentTerms = [&]
    (
        const label b,
        const bool bIsWall,
        const sphPair& pair,
        const scalar Vb,
        const vector& gradW
    ) __attribute__((always_inline))
    {
        if (relaxA && !bIsWall)
        {
            ++nFluidNeighbours;
            if (alphaS_[b] >= alphaSand) ++nSandNeighbours;
            if (wetting_[b] >= 1)
            {
                const scalar L =
                    wetLength_[b] + greenAmptCrossing(sqrt(pair.r2), dp_);
                if (L < shortestPath) shortestPath = L;
            }
        }
        if (unsatA && !bIsWall)
        {
            if (wetting_[b] >= 1)
            {
                // Green-Ampt front from b: its head h_b - z_a lost over
                // its wetted length plus the gap
                // (greenAmptFront.H: the crossing at least dp)
                const scalar r = sqrt(pair.r2);
                const scalar head = p_[b]*headScale - (up & pair.rab);
                const scalar rate =
                    greenAmptRate(frontSpeed, head, wetLength_[b], r, dp_);
                if (rate > wettingRate)
                {
                    wettingRate = rate;
                    wetLengthNext = wetLength_[b] + greenAmptCrossing(r, dp_);
                }
            }
        }

        const vector usB = bIsWall ? vector::zero : Us_[b];
        // Planar: without the z terms, +-0 for gradW and u^s without z
        // component; the dot product then differs at most in the sign of
        // a zero, which no sum below can tell (a sum started at +0 never
        // becomes -0) -- bitwise equal sums
        const scalar slipDotGradW =
            Planar
          ? slipA.x()*gradW.x() + slipA.y()*gradW.y()
          : (slipA & gradW);
        if (Planar)
        {
            const scalar c = Vb*slipDotGradW;
            usAdvection.x() += c*(usA.x() - usB.x());
            usAdvection.y() += c*(usA.y() - usB.y());
        }
        else
        {
            usAdvection += (Vb*slipDotGradW)*(usA - usB);
        }

        if (!conservative)
        {
            alphaDivUs += Vb*((usA - usB) & gradW);
            alphaAdvection += Vb*(alphaA - alphaS_[b])*(slipA & gradW);
        }
        if (disperse && !bIsWall)
        {
            const scalar Db = dispersion_->diffusivity(nut_[b]);
            dispersion +=
                Vb*(Da + Db)*(alphaA - alphaS_[b])*pair.F*pair.r2
               /(pair.r2 + eta2);
        }

        // Between two clear-water particles the flux is alpha^s w.gradW =
        // 0 (either form): not evaluated, sedFlux unchanged bitwise
        // (Clear: alphaA is 0, the test of a's side compiled out)
        if
        (
            conservative && !bIsWall
         && ((!Clear && alphaA != 0) || alphaS_[b] != 0)
        )
        {
            // w_a.gradW = -(u^f_a - u^s_a).gradW: the negated dot product,
            // exactly (IEEE negation commutes with the rounding)
            sedFlux += Vb*2*pairSedimentFlux(a, b, -slipDotGradW, gradW);
        }

        // (Planar: the contact and shear sums' z components, +0 plus
        // terms +-0 in the full pass, left at +0)
        if (diluted && !bIsWall && alphaS_[b] >= alphaContactMin)
        {
            // The reaction of the contact force of skeleton neighbour b on
            // a's grains, the same pair force -V_a V_b (P^s_a + P^s_b)
            // gradW that b's sum holds with the opposite sign; divided
            // by alphaMinFriction rho^s below (a's grains take the share
            // alpha^s_a/alphaMinFriction of it)
            planarPairs::subtractScaled
            (
                sedimentPressure, Vb*(Ps_[a] + Ps_[b]), gradW, xy
            );
        }

        if (stress)
        {
            // The pair's contact force on the grains, -V_a V_b (P^s_a +
            // P^s_b) gradW: antisymmetric, divided by a's own alpha^s
            // below (at a free face the clear-water neighbours' P^s_b = 0
            // leave the outward push P^s_a gradW)
            planarPairs::subtractScaled
            (
                sedimentPressure, Vb*(Ps_[a] + Ps_[b]), gradW, xy
            );

            const scalar muSum = muS_[a] + muS_[b];
            if (shearA && muS_[b] != 0 && muSum > VSMALL)
            {
                // Harmonic mean: no stress from a clear-water neighbour
                const scalar muAB = 2*muS_[a]*muS_[b]/muSum;
                const scalar k =
                   -Vb*2*muAB*pair.r2*pair.F/(pair.r2 + eta2);
                shearDiagonal += k;
                // walls: mirrored
                planarPairs::add
                (
                    shearPull, planarPairs::scaled(k, Us_[b], xy), xy
                );
            }
        }
    };

    // Planar: the water terms' planar pass (gradW, the pair's r_ab and
    // u_ab over x and y, their z components +0)
    const waterSums water = sumWaterTerms<Planar>
    (
        a,
        [this](const label b) { return V_[b]; },
        sedimentTerms
    );
    const vector pressureForce = water.pressureFluid + water.pressureWall;
    if (unsatScene)
    {
        dwettingdt_[a] = wettingRate;
        if (relaxA)
        {
            const bool inSand =
                alphaS_[a] >= alphaSand
             || 2*nSandNeighbours > nFluidNeighbours;
            wetLengthNext = inSand ? shortestPath : 0;
        }
        wetLengthNext_[a] = wetLengthNext;
    }
    const vector viscous = water.viscousFluid + water.viscousWall;

    const scalar alphaF = 1 - alphaA;

    if (conservative)
    {
        dsedVoldt_[a] = V_[a]*(dispersion - sedFlux);
    }
    else
    {
        dalphaSdt_[a] = alphaA*alphaDivUs - alphaAdvection + dispersion;
    }

    // Eq. (16): the paper form writes it as the rate of rho^f with eq. (18)'s
    // d(alpha^s)/dt; the conservative form advances (1 - alpha^s) rho^f
    drhodt_[a] =
        conservative
      ? alphaF*(rho_[a]*water.continuity + water.diffusion)
      : rho_[a]*(water.continuity + dalphaSdt_[a]/alphaF) + water.diffusion;
    if (unsatA)
    {
        // Without density diffusion: the held water's pressure has no
        // hydrostatic part for the diffusion's correction to take out
        drhodt_[a] =
            conservative
          ? alphaF*rho_[a]*water.continuity
          : rho_[a]*(water.continuity + dalphaSdt_[a]/alphaF);
    }

    // Accelerations without drag and sediment shear, which
    // advanceVelocities applies
    // The contact stress terms per unit mass of a's grains: divided by
    // alpha^s_a rho^s (alpha^s_a >= alphaMinFriction where they act)
    // (dilutedContact reaction, a below it: by alphaMinFriction rho^s,
    // the per-mass push bounded by that of a particle at the onset)
    const scalar contactMass =
        diluted ? alphaContactMin*rhoS : max(alphaA, residualAlpha_)*rhoS;

    dudt_[a] = pressureForce/rho_[a] + viscous/alphaF + g_;
    dUsdt_[a] =
        pressureForce/rhoS + sedimentPressure/contactMass + g_ - usAdvection;
    shearRate_[a] = shearDiagonal/contactMass;
    shearPull_[a] = shearPull/contactMass;
}


void Foam::SPH::mixtureCloud::advanceVelocities
(
    const scalar dt,
    const UList<vector>& ufStart,
    const UList<vector>& usStart
)
{
    const scalar rhoS = sediment_->rho();
    const bool implicit = dragIntegration_ == dragIntegrationType::implicit;
    const bool unsatScene = wetting_.size();

    // Inside advanceFields' parallel region: each particle on the thread
    // of the region's other element-wise loops (no barrier)
    #pragma omp for schedule(static) nowait
    for (label i = 0; i < nFluid_; ++i)
    {
        // Drag rates of u^f and u^s, and the shear rate of u^s
        const scalar cf = beta_[i]/((1 - alphaS_[i])*rho_[i]);
        const scalar cs = beta_[i]/(max(alphaS_[i], residualAlpha_)*rhoS);
        const scalar C = shearRate_[i];

        // Start values advanced by the explicit accelerations
        const vector Af = ufStart[i] + dt*dudt_[i];
        const vector As = usStart[i] + dt*(dUsdt_[i] + shearPull_[i]);

        if (unsatScene && wetting_[i] < 1)
        {
            // Held pore water: one velocity, the mixture's momentum
            //   (m^f + m^s (1 + r)) u = m^f Af + m^s As   (implicit shear)
            // or with the shear explicit, (m^f + m^s) u = m^f Af + m^s (As
            // - r u^s_0); m per unit volume alpha rho
            const scalar mf = (1 - alphaS_[i])*rho_[i];
            const scalar ms = alphaS_[i]*rhoS;
            const scalar r = dt*C;
            const vector u =
                implicit
              ? (mf*Af + ms*As)/(mf + ms*(1 + r))
              : (mf*Af + ms*(As - r*usStart[i]))/(mf + ms);
            u_[i] = u;
            Us_[i] = u;
            continue;
        }

        if (!implicit)
        {
            const vector r0 = ufStart[i] - usStart[i];
            u_[i] = Af - dt*cf*r0;
            Us_[i] = As + dt*(cs*r0 - C*usStart[i]);
            continue;
        }

        // Backward Euler in u^f, u^s (L-stable: any drag and any
        // sediment viscosity, however stiff, without a step limit):
        //   (1 + p) u^f - p u^s           = Af
        //   -q u^f + (1 + q + r) u^s      = As,   p, q, r = dt (cf, cs, C)
        const scalar p = dt*cf, q = dt*cs, r = dt*C;
        const scalar det = 1 + p + q + r + p*r;
        u_[i] = (Af*(1 + q + r) + As*p)/det;
        Us_[i] = (As*(1 + p) + Af*q)/det;
    }
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::SPH::mixtureCloud::computeRates()
{
    if (!hasSediment())
    {
        singlePhaseCloud::computeRates();
        return;
    }

    // Inside the evaluation's parallel region (sphCloud::evaluate): the
    // closures and the eddy viscosity (each ends with a barrier), then the
    // fluid and the wall rates side by side
    updateClosures();
    updateEddyViscosity([this](const label b) { return V_[b]; });

    // The compiled pair loops: conservative form, no turbulent dispersion,
    // no unsaturated pores (whose terms the run-time path evaluates)
    const bool fast =
        conservation_ == conservationType::conservative
     && !dispersion_->active()
     && wetting_.empty();
    const scalar alphaContact =
        stress_->active() ? stress_->alphaMinFriction() : GREAT;
    // Each thread on its own particles first (ownedSchedule); no barrier:
    // the walls' loop follows
    ownedSchedule::range ratesRange(owned_, nFluid_, sphChunk);
    for (label f = 0, e = 0; ratesRange.next(f, e);)
    {
        for (label a = f; a < e; ++a)
        {
            mixtureRates(a, fast, alphaContact);
        }
    }
    countWaterTerms();
    if (dispersion_->active())
    {
        countEvaluations
        (
            termName("turbulentDispersion", dispersion_->type()), nFluid_
        );
    }
    if (laminarInterface_)
    {
        countEvaluations(termName("interfaceViscosity", "laminar"), nFluid_);
    }

    wallRates();
}


void Foam::SPH::mixtureCloud::rateFields(rateFieldRefs& f)
{
    singlePhaseCloud::rateFields(f);
    if (!hasSediment()) return;

    // The rates advanceFields integrates (dUsdt_ without the drag and the
    // implicit part of the sediment shear, whose coefficients beta_ and
    // shearRate_ the update takes from the last evaluation)
    f.vectorNames.append("dUsdt");
    f.vectors.append(&dUsdt_);
    f.vectorNames.append("shearPull");
    f.vectors.append(&shearPull_);
    if (conservation_ == conservationType::conservative)
    {
        f.scalarNames.append("dsedVoldt");
        f.scalars.append(&dsedVoldt_);
    }
    else
    {
        f.scalarNames.append("dalphaSdt");
        f.scalars.append(&dalphaSdt_);
    }
    f.coefficientNames.append("beta");
    f.coefficients.append(&beta_);
    f.coefficientNames.append("shearRate");
    f.coefficients.append(&shearRate_);
    if (wetting_.size())
    {
        // poreWater unsaturated: the wetting rate and the wetted length a
        // particle takes when the update saturates it, as the last
        // evaluation left them (coefficients: carried to the next step and
        // written with the state, not combined).  The rate jumps when a
        // neighbour saturates; Verlet's two-step rate 2 r^n - q^{n-1} of it
        // alternates (2R, 0, 2R, ...): the ponded bed blew up at 0.30 s
        // with it (doc/notes/wet2.md)
        f.coefficientNames.append("dwettingdt");
        f.coefficients.append(&dwettingdt_);
        f.coefficientNames.append("wetLengthNext");
        f.coefficients.append(&wetLengthNext_);
    }
    if (packing_.size())
    {
        // dilatancy: the structural packing's rate as the last evaluation
        // left it (a coefficient, as the wetting rate: leapfrog's predictor
        // integrates alpha_0 with it, Verlet with the current one; not
        // combined, so the uninterrupted runs are unchanged), written with
        // the state for a restart to continue
        f.coefficientNames.append("dpackingdt");
        f.coefficients.append(&dpackingdt_);
    }
}


void Foam::SPH::mixtureCloud::reorderFluid(const labelList& newToOld)
{
    singlePhaseCloud::reorderFluid(newToOld);
    if (!hasSediment()) return;

    permuteFirst(alphaS_, newToOld);
    permuteFirst(Us_, newToOld);
    permuteFirst(V0_, newToOld);
    permuteFirst(dalphaSdt_, newToOld);
    permuteFirst(dUsdt_, newToOld);
    permuteFirst(V_, newToOld);
    permuteFirst(Ps_, newToOld);
    permuteFirst(muS_, newToOld);
    permuteFirst(beta_, newToOld);
    permuteFirst(shearRate_, newToOld);
    permuteFirst(shearPull_, newToOld);
    if (packing_.size())
    {
        permuteFirst(packing_, newToOld);
        permuteFirst(dpackingdt_, newToOld);
    }
    if (poreExcess_.size())
    {
        permuteFirst(poreExcess_, newToOld);
        permuteFirst(dporeExcessdt_, newToOld);
        permuteFirst(consolidationCoeff_, newToOld);
    }
    if (preconsolidation_.size())
    {
        permuteFirst(preconsolidation_, newToOld);
    }
    if (wetting_.size())
    {
        permuteFirst(wetting_, newToOld);
        permuteFirst(dwettingdt_, newToOld);
        permuteFirst(wetLength_, newToOld);
        permuteFirst(wetLengthNext_, newToOld);
    }
    if (sedVol_.size())
    {
        permuteFirst(sedVol_, newToOld);
        permuteFirst(dsedVoldt_, newToOld);
        permuteFirst(waterMass_, newToOld);
        permuteFirst(partialDensity_, newToOld);
    }
}


void Foam::SPH::mixtureCloud::compactFluid(const boolList& keep)
{
    if (hasSediment())
    {
        compactFirst(alphaS_, keep);
        compactFirst(Us_, keep);
        compactFirst(V0_, keep);
        compactFirst(dalphaSdt_, keep);
        compactFirst(dUsdt_, keep);
        compactFirst(V_, keep);
        compactFirst(Ps_, keep);
        compactFirst(muS_, keep);
        compactFirst(beta_, keep);
        compactFirst(shearRate_, keep);
        compactFirst(shearPull_, keep);
        if (packing_.size())
        {
            compactFirst(packing_, keep);
            compactFirst(dpackingdt_, keep);
        }
        if (poreExcess_.size())
        {
            compactFirst(poreExcess_, keep);
            compactFirst(dporeExcessdt_, keep);
            compactFirst(consolidationCoeff_, keep);
        }
        if (preconsolidation_.size())
        {
            compactFirst(preconsolidation_, keep);
        }
        if (wetting_.size())
        {
            compactFirst(wetting_, keep);
            compactFirst(dwettingdt_, keep);
            compactFirst(wetLength_, keep);
            compactFirst(wetLengthNext_, keep);
        }
        if (sedVol_.size())
        {
            compactFirst(sedVol_, keep);
            compactFirst(dsedVoldt_, keep);
            compactFirst(waterMass_, keep);
            compactFirst(partialDensity_, keep);
        }
    }
    singlePhaseCloud::compactFluid(keep);
}


void Foam::SPH::mixtureCloud::collectOutputFields
(
    particleWriter::fields& f
) const
{
    singlePhaseCloud::collectOutputFields(f);
    if (!hasSediment()) return;

    // twoPhaseEulerFoam's names
    f.vectors.insert(water_->fieldName("U"), &u_);
    f.vectors.insert(sediment_->fieldName("U"), &Us_);
    f.scalars.insert(sediment_->fieldName("alpha"), &alphaS_);
    f.scalars.insert(sediment_->fieldName("p"), &Ps_);
    if (packing_.size())
    {
        f.scalars.insert(sediment_->fieldName("packing"), &packing_);
    }
    if (poreExcess_.size())
    {
        f.scalars.insert
        (
            sediment_->fieldName("porePressureExcess"), &poreExcess_
        );
    }
    if (preconsolidation_.size())
    {
        f.scalars.insert
        (
            sediment_->fieldName("preconsolidation"), &preconsolidation_
        );
    }
    if (wetting_.size())
    {
        f.scalars.insert(sediment_->fieldName("wetting"), &wetting_);
    }
}


Foam::scalar Foam::SPH::mixtureCloud::soundSpeed() const
{
    // Before the first evaluation (maxSoundSpeed_ 0) the water's c0, below
    // which the mixture's fastest mode never lies
    return max(sphCloud::soundSpeed(), maxSoundSpeed_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::mixtureCloud::activeTerms() const
{
    wordList terms(singlePhaseCloud::activeTerms());
    if (!hasSediment()) return terms;

    terms.append(termName("drag", drag_->type()));
    if (stress_->active())
    {
        terms.append(termName("sedimentStress", stress_->type()));
        if (dilutedReaction_)
        {
            terms.append(termName("dilutedContact", "reaction"));
        }
    }
    if (stress_->dilatant())
    {
        terms.append(termName("dilatancy", stress_->dilatancy().type()));
        if (stress_->dilatancy().consolidation())
        {
            terms.append
            (
                termName("dilatancyPorePressure", "consolidation")
            );
        }
    }
    if (dispersion_->active())
    {
        terms.append(termName("turbulentDispersion", dispersion_->type()));
    }
    if (laminarInterface_)
    {
        terms.append(termName("interfaceViscosity", "laminar"));
    }
    return terms;
}


Foam::scalar Foam::SPH::mixtureCloud::particleVolume(const label i) const
{
    return hasSediment() ? volume(i) : m_[i]/rho_[i];
}


Foam::scalar Foam::SPH::mixtureCloud::sedimentVolume() const
{
    if (!hasSediment()) return 0;
    scalar sum = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        sum += alphaS_[i]*volume(i);
    }
    return sum;
}


Foam::scalar Foam::SPH::mixtureCloud::waterMass() const
{
    scalar sum = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        const scalar a = hasSediment() ? alphaS_[i] : 0;
        const scalar V = hasSediment() ? volume(i) : m_[i]/rho_[i];
        sum += (1 - a)*rho_[i]*V;
    }
    return sum;
}


Foam::label Foam::SPH::mixtureCloud::nSedimentFields() const
{
    label n = 0;
    for
    (
        const label size
      : {
            alphaS_.size(), label(Us_.size()), V0_.size(), sedVol_.size(),
            dalphaSdt_.size(), dsedVoldt_.size(), label(dUsdt_.size()),
            alphaS0_.size(), label(Us0_.size()), sedVol0_.size(),
            waterMass_.size(), partialDensity_.size(),
            V_.size(), Ps_.size(), muS_.size(), beta_.size(),
            shearRate_.size(), label(shearPull_.size()),
            packing_.size(), dpackingdt_.size(), packing0_.size(),
            poreExcess_.size(), dporeExcessdt_.size(), poreExcess0_.size(),
            consolidationCoeff_.size(),
            preconsolidation_.size(), preconsolidation0_.size(),
            wetting_.size(), dwettingdt_.size(), wetting0_.size(),
            wetLength_.size(), wetLengthNext_.size()
        }
    )
    {
        if (size) ++n;
    }
    return n;
}


namespace
{

//- to = from (sized before), element-wise inside a parallel region
template<class Type>
void copyShared(const Foam::UList<Type>& from, Foam::UList<Type>& to)
{
    const Foam::label n = from.size();
    #pragma omp for schedule(static) nowait
    for (Foam::label j = 0; j < n; ++j)
    {
        to[j] = from[j];
    }
}

} // End anonymous namespace


void Foam::SPH::mixtureCloud::storeOldState()
{
    // The copies sized here and made in the base class's region
    // (storeOldFields)
    if (hasSediment())
    {
        alphaS0_.setSize(alphaS_.size());
        Us0_.setSize(Us_.size());
        if (sedVol_.size()) sedVol0_.setSize(sedVol_.size());
        if (packing_.size()) packing0_.setSize(packing_.size());
        if (poreExcess_.size()) poreExcess0_.setSize(poreExcess_.size());
        if (preconsolidation_.size())
        {
            preconsolidation0_.setSize(preconsolidation_.size());
        }
        if (wetting_.size()) wetting0_.setSize(wetting_.size());
    }
    singlePhaseCloud::storeOldState();
    if (!hasSediment()) return;

    closures0_ = {maxSoundSpeed_, maxNuS_, maxDragRate_};
}


void Foam::SPH::mixtureCloud::storeOldFields()
{
    singlePhaseCloud::storeOldFields();
    if (!hasSediment()) return;

    // Element-wise over the same ranges as the base class's copies
    copyShared(alphaS_, alphaS0_);
    copyShared(Us_, Us0_);
    if (sedVol_.size()) copyShared(sedVol_, sedVol0_);
    if (packing_.size()) copyShared(packing_, packing0_);
    if (poreExcess_.size()) copyShared(poreExcess_, poreExcess0_);
    if (preconsolidation_.size())
    {
        copyShared(preconsolidation_, preconsolidation0_);
    }
    if (wetting_.size()) copyShared(wetting_, wetting0_);
}


void Foam::SPH::mixtureCloud::advanceFields(const scalar dt, const bool fromOld)
{
    if (!hasSediment())
    {
        singlePhaseCloud::advanceFields(dt, fromOld);
        return;
    }

    // The region's scratch (advanceFieldsShared)
    if (!fromOld)
    {
        ufStart_.setSize(nFluid_);
    }
    clipped_.setSize(nFluid_);
    clippedCounts_.setSize(maxThreads());
    clippedCounts_ = 0;

    // One parallel region for every update (advanceFieldsShared), then the
    // walls' density bound (the base class)
    singlePhaseCloud::advanceFields(dt, fromOld);

    // The clipped volume summed in index order (the same double on any
    // thread count; +0 when nothing was clipped, as the sum of the zeros)
    scalar clipped = 0;
    if (sum(clippedCounts_))
    {
        for (label i = 0; i < nFluid_; ++i)
        {
            clipped += clipped_[i];
        }
    }
    clippedVolume_ += clipped;
}


void Foam::SPH::mixtureCloud::advanceFieldsShared
(
    const scalar dt,
    const bool fromOld
)
{
    if (!hasSediment())
    {
        singlePhaseCloud::advanceFieldsShared(dt, fromOld);
        return;
    }

    // Inside advanceFields' parallel region: every loop over the fluid
    // particles schedule(static), so each particle's updates run on one
    // thread in the order written here, without barriers
    const scalarField& alphaStart = fromOld ? alphaS0_ : alphaS_;
    const bool conservative = conservation_ == conservationType::conservative;
    if (conservative)
    {
        // The partial water density advances from its start value, taken
        // before the base class overwrites rho^f
        const scalarField& rhoStart = fromOld ? rho0_ : rho_;
        #pragma omp for schedule(static) nowait
        for (label i = 0; i < nFluid_; ++i)
        {
            partialDensity_[i] =
                (1 - alphaStart[i])*rhoStart[i] + dt*drhodt_[i];
        }
    }

    // The water velocity the update starts from: the base class below
    // overwrites the current one
    if (!fromOld)
    {
        copyShared(SubList<vector>(u_, nFluid_), ufStart_);
    }

    // rho^f (and the DBC wall density), and u^f without drag
    singlePhaseCloud::advanceFieldsShared(dt, fromOld);

    // u^f and u^s through the drag exchange (which replaces the base
    // class's u^f)
    if (fromOld)
    {
        advanceVelocities(dt, u0_, Us0_);
    }
    else
    {
        advanceVelocities(dt, ufStart_, Us_);
    }

    const scalar alphaMax = sediment_->alphaMax();
    const scalarField& sedStart = fromOld ? sedVol0_ : sedVol_;

    // Each particle's clipped volume, summed in order by advanceFields
    label nClipped = 0;
    #pragma omp for schedule(static) nowait
    for (label i = 0; i < nFluid_; ++i)
    {
        if (conservative)
        {
            sedVol_[i] = sedStart[i] + dt*dsedVoldt_[i];
            clipped_[i] = updateFromConservedAmounts(i);
            if (clipped_[i] != 0) ++nClipped;
            continue;
        }

        clipped_[i] = 0;
        const scalar a = alphaStart[i] + dt*dalphaSdt_[i];
        const scalar bounded = min(max(a, 0), alphaMax);
        if (bounded != a)
        {
            alphaS_[i] = a;
            const scalar unclipped = a*volume(i);
            alphaS_[i] = bounded;
            clipped_[i] = unclipped - bounded*volume(i);
            ++nClipped;
        }
        alphaS_[i] = bounded;
    }
    clippedCounts_[threadNo()] = nClipped;

    if (packing_.size())
    {
        // The structural packing, from its start value, within [0, alphaMax]
        const scalarField& packingStart = fromOld ? packing0_ : packing_;
        #pragma omp for schedule(static) nowait
        for (label i = 0; i < nFluid_; ++i)
        {
            packing_[i] =
                min(max(packingStart[i] + dt*dpackingdt_[i], 0), alphaMax);
        }
    }

    if (poreExcess_.size())
    {
        // p_e from its start value; 0 without contact network (drained),
        // at most P^s (a liquefied skeleton carries nothing)
        const scalarField& startValue = fromOld ? poreExcess0_ : poreExcess_;
        const scalar alphaContact = stress_->alphaMinFriction();
        #pragma omp for schedule(static) nowait
        for (label i = 0; i < nFluid_; ++i)
        {
            poreExcess_[i] =
                alphaS_[i] >= alphaContact
              ? min(startValue[i] + dt*dporeExcessdt_[i], Ps_[i])
              : 0;
        }
    }

    if (preconsolidation_.size())
    {
        // swellingRatio: the largest effective stress carried; a particle
        // without contact network forgets it (normally consolidated when
        // its grains touch again)
        const scalarField& start =
            fromOld ? preconsolidation0_ : preconsolidation_;
        const scalar alphaContact = stress_->alphaMinFriction();
        #pragma omp for schedule(static) nowait
        for (label i = 0; i < nFluid_; ++i)
        {
            preconsolidation_[i] =
                alphaS_[i] >= alphaContact
              ? max(start[i], Ps_[i] - poreExcess_[i])
              : 0;
        }
    }

    if (wetting_.size())
    {
        advanceWetting(dt, fromOld);
    }
}


Foam::scalar Foam::SPH::mixtureCloud::deltaT(const scalar maxDeltaT)
{
    scalar dt = singlePhaseCloud::deltaT(maxDeltaT);
    if (!hasSediment()) return dt;

    if (deltaTLimiter_ == "acoustic" && maxSoundSpeed_ > eos_->c0())
    {
        deltaTLimiter_ = "mixture acoustic";
    }
    // The sediment viscosity is implicit with implicit drag integration
    if
    (
        dragIntegration_ == dragIntegrationType::explicitEuler
     && maxNuS_ > VSMALL
     && 0.125*sqr(h_)/maxNuS_ < dt
    )
    {
        dt = 0.125*sqr(h_)/maxNuS_;
        deltaTLimiter_ = "sediment viscosity";
    }
    // porePressure consolidation: explicit drainage of p_e
    if
    (
        maxConsolidationCoeff_ > VSMALL
     && 0.125*sqr(h_)/maxConsolidationCoeff_ < dt
    )
    {
        dt = 0.125*sqr(h_)/maxConsolidationCoeff_;
        deltaTLimiter_ = "pore pressure drainage";
    }
    // Explicit diffusion of alpha^s by the turbulent dispersion
    const scalar maxDt = dispersion_->diffusivity(maxNut_);
    if (maxDt > VSMALL && 0.125*sqr(h_)/maxDt < dt)
    {
        dt = 0.125*sqr(h_)/maxDt;
        deltaTLimiter_ = "turbulent dispersion";
    }
    if
    (
        dragIntegration_ == dragIntegrationType::explicitEuler
     && maxDragRate_ > VSMALL
     && 0.5/maxDragRate_ < dt
    )
    {
        dt = 0.5/maxDragRate_;
        deltaTLimiter_ = "drag";
    }
    return dt;
}

// ************************************************************************* //
