/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    Blow-up checks and restart state of the sediment fields of mixtureCloud
    (see sphCloudChecks.C, sphCloudIO.C).

    Restart state, in <time>/uniform/sphState/<cloudName>/ next to the
    base cloud's: alpha.<sediment>, U.<sediment>, p.<sediment> (for the
    output of the restart time), V0 and, with sedimentConservation
    conservative, sedimentVolume; with a dilatancy, packing.<sediment>
    (the structural packing alpha_0); scalars clippedVolume and the closure
    limits of the next step (maxSoundSpeed, maxNuS, maxDragRate; a state
    written with maxStressWaveSpeed instead is read with the mixture speed's
    upper bound).

\*---------------------------------------------------------------------------*/

#include "mixtureCloud.H"
#include "OStringStream.H"
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const char* const nonFiniteAlpha = "NaN or Inf in alpha^s (sediment fraction)";
const char* const alphaRange = "alpha^s outside [0, alphaMax]";
const char* const nonFinitePacking =
    "NaN or Inf in the structural packing alpha_0 (dilatancy) or its rate";
const char* const nonFiniteUs = "NaN or Inf in U^s (sediment velocity)";
const char* const nonFiniteRates =
    "NaN or Inf in the sediment rates (alpha^s is clipped after the update)";

inline bool isFinite(const Foam::vector& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::SPH::mixtureCloud::readSedimentState()
{
    const label n = x_.size();

    readStateField(sediment_->fieldName("alpha"), alphaS_);
    readStateField(sediment_->fieldName("U"), Us_);
    readStateField(sediment_->fieldName("p"), Ps_);
    readStateField("V0", V0_);

    dalphaSdt_.setSize(n, 0);
    dUsdt_.setSize(n, Zero);
    V_.setSize(n, pow(dp_, nDim_));
    muS_.setSize(n, 0);
    beta_.setSize(n, 0);
    shearRate_.setSize(n, 0);
    shearPull_.setSize(n, Zero);

    if (stress_->dilatant())
    {
        if (!isFile(stateDir()/sediment_->fieldName("packing")))
        {
            FatalErrorInFunction
                << "dilatancy " << stress_->dilatancy().type() << " needs"
                << " the structural packing of the restart state, but "
                << stateDir()/sediment_->fieldName("packing")
                << " is missing (a state written without dilatancy)" << nl
                << "    restart from a state of a run with the dilatancy,"
                << " or start from the initial time" << nl << exit(FatalError);
        }
        readStateField(sediment_->fieldName("packing"), packing_);
        dpackingdt_.setSize(n, 0);
        if (stress_->dilatancy().consolidation())
        {
            const word name(sediment_->fieldName("porePressureExcess"));
            if (!isFile(stateDir()/name))
            {
                FatalErrorInFunction
                    << "dilatancy porePressure consolidation needs the"
                    << " excess pore pressure of the restart state, but "
                    << stateDir()/name << " is missing (a state written"
                    << " with porePressure contact)" << nl
                    << "    restart from a state of a run with porePressure"
                    << " consolidation, or start from the initial time" << nl
                    << exit(FatalError);
            }
            readStateField(name, poreExcess_);
            dporeExcessdt_.setSize(n, 0);
            consolidationCoeff_.setSize(n, 0);
            if (stress_->dilatancy().swelling())
            {
                const word pcName(sediment_->fieldName("preconsolidation"));
                if (!isFile(stateDir()/pcName))
                {
                    FatalErrorInFunction
                        << "dilatancy swellingRatio needs the"
                        << " preconsolidation stress of the restart state,"
                        << " but " << stateDir()/pcName << " is missing (a"
                        << " state written without swellingRatio)" << nl
                        << "    restart from a state of a run with"
                        << " swellingRatio, or start from the initial time"
                        << nl << exit(FatalError);
                }
                readStateField(pcName, preconsolidation_);
                preconsolidation0_ = preconsolidation_;
            }
        }
    }

    if (poreWaterUnsaturated())
    {
        const word name(sediment_->fieldName("wetting"));
        if (!isFile(stateDir()/name))
        {
            FatalErrorInFunction
                << "poreWater unsaturated needs the wetting progress of the"
                << " restart state, but " << stateDir()/name << " is missing"
                << " (a state written with poreWater saturated)" << nl
                << "    restart from a state of a run with poreWater"
                << " unsaturated, or start from the initial time" << nl
                << exit(FatalError);
        }
        readStateField(name, wetting_);
        readStateField("wetLength", wetLength_);
        dwettingdt_.setSize(n, 0);
        wetLengthNext_.setSize(n, 0);
    }

    if (conservation_ == conservationType::conservative)
    {
        if (isFile(stateDir()/"waterMass"))
        {
            readStateField("sedimentVolume", sedVol_);
            readStateField("waterMass", waterMass_);
            dsedVoldt_.setSize(n, 0);
            partialDensity_.setSize(n, 0);
        }
        else
        {
            // A state of the paper form continued conservatively
            setConservedAmounts();
        }
    }

    clippedVolume_ = restartState_.get<scalar>("clippedVolume");
    if (restartState_.found("maxSoundSpeed"))
    {
        maxSoundSpeed_ = restartState_.get<scalar>("maxSoundSpeed");
    }
    else
    {
        // A state written before the mixture's sound speed (with the
        // skeleton's c_s only): the upper bound of the mixture's speed,
        // sqrt(c0^2 (1 + r a) + c_s^2) at alphaMax, for the first step
        const scalar c0 = eos_->c0();
        const scalar cs = restartState_.get<scalar>("maxStressWaveSpeed");
        const scalar aMax = sediment_->alphaMax();
        maxSoundSpeed_ = sqrt
        (
            sqr(c0)*(1 + eos_->rho0()/sediment_->rho()*aMax/(1 - aMax))
          + sqr(cs)
        );
        Info<< "    restart state without maxSoundSpeed: first step with the"
            << " bound " << maxSoundSpeed_ << " m/s" << nl;
    }
    maxNuS_ = restartState_.get<scalar>("maxNuS");
    maxDragRate_ = restartState_.get<scalar>("maxDragRate");

    Info<< "    sediment " << sediment_->name() << ": volume "
        << sedimentVolume() << " in " << nFluid_ << " particles (restart)"
        << nl;
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

const char* Foam::SPH::mixtureCloud::particleFault(const label i) const
{
    const char* fault = singlePhaseCloud::particleFault(i);
    if (fault || !hasSediment())
    {
        return fault;
    }

    const scalar a = alphaS_[i];
    if (!std::isfinite(a)) return nonFiniteAlpha;
    if
    (
        packing_.size()
     && !(std::isfinite(packing_[i]) && std::isfinite(dpackingdt_[i]))
    )
    {
        return nonFinitePacking;
    }
    if
    (
        poreExcess_.size()
     && !(std::isfinite(poreExcess_[i]) && std::isfinite(dporeExcessdt_[i]))
    )
    {
        return nonFinitePacking;
    }
    if (a < 0 || a > sediment_->alphaMax()) return alphaRange;
    if (!isFinite(Us_[i])) return nonFiniteUs;
    if
    (
        !std::isfinite(dalphaSdt_[i])
     || (dsedVoldt_.size() && !std::isfinite(dsedVoldt_[i]))
    )
    {
        return nonFiniteRates;
    }
    return nullptr;
}


void Foam::SPH::mixtureCloud::restoreOldState()
{
    singlePhaseCloud::restoreOldState();
    if (!hasSediment()) return;

    alphaS_ = alphaS0_;
    Us_ = Us0_;
    if (sedVol_.size())
    {
        sedVol_ = sedVol0_;
    }
    if (packing_.size())
    {
        packing_ = packing0_;
    }
    if (poreExcess_.size())
    {
        poreExcess_ = poreExcess0_;
    }
    if (preconsolidation_.size())
    {
        preconsolidation_ = preconsolidation0_;
    }
    if (wetting_.size())
    {
        wetting_ = wetting0_;
    }
    maxSoundSpeed_ = closures0_[0];
    maxNuS_ = closures0_[1];
    maxDragRate_ = closures0_[2];
}


Foam::string Foam::SPH::mixtureCloud::describeParticle(const label i) const
{
    string s(singlePhaseCloud::describeParticle(i));
    if (!hasSediment()) return s;

    OStringStream os;
    os  << "        " << sediment_->fieldName("alpha") << " " << alphaS_[i]
        << " (alphaMax " << sediment_->alphaMax() << ", dalpha/dt "
        << dalphaSdt_[i] << "), " << sediment_->fieldName("U") << " "
        << Us_[i] << ", " << sediment_->fieldName("p") << " " << Ps_[i] << nl;
    return s + os.str();
}


void Foam::SPH::mixtureCloud::accelerationTerms
(
    const label a,
    wordList& names,
    List<vector>& terms
) const
{
    if (hasSediment())
    {
        // The mixture's terms need the closures of the state: not split
        names.clear();
        terms.clear();
        return;
    }
    singlePhaseCloud::accelerationTerms(a, names, terms);
}


void Foam::SPH::mixtureCloud::writeStateFields
(
    const fileName& dir,
    dictionary& state
) const
{
    singlePhaseCloud::writeStateFields(dir, state);
    if (!hasSediment()) return;

    writeStateField(dir, sediment_->fieldName("alpha"), alphaS_);
    writeStateField(dir, sediment_->fieldName("U"), Us_);
    writeStateField(dir, sediment_->fieldName("p"), Ps_);
    writeStateField(dir, "V0", V0_);
    if (packing_.size())
    {
        writeStateField(dir, sediment_->fieldName("packing"), packing_);
    }
    if (poreExcess_.size())
    {
        writeStateField
        (
            dir, sediment_->fieldName("porePressureExcess"), poreExcess_
        );
    }
    if (preconsolidation_.size())
    {
        writeStateField
        (
            dir, sediment_->fieldName("preconsolidation"), preconsolidation_
        );
    }
    if (wetting_.size())
    {
        writeStateField(dir, sediment_->fieldName("wetting"), wetting_);
        writeStateField(dir, "wetLength", wetLength_);
    }
    if (sedVol_.size())
    {
        writeStateField(dir, "sedimentVolume", sedVol_);
        writeStateField(dir, "waterMass", waterMass_);
    }

    state.add("clippedVolume", clippedVolume_);
    state.add("maxSoundSpeed", maxSoundSpeed_);
    state.add("maxNuS", maxNuS_);
    state.add("maxDragRate", maxDragRate_);
}

// ************************************************************************* //
