/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "singlePhaseCloud.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(singlePhaseCloud, 0);
    addToRunTimeSelectionTable(sphCloud, singlePhaseCloud, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::singlePhaseCloud::singlePhaseCloud
(
    const word& cloudName,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    sphCloud(cloudName, mesh, dict),
    turbulence_(sphTurbulenceModel::New(dict, dp_)),
    nut_(),
    maxNut_(0),
    volume_(),
    pairModels_(pairModels())
{
    if (turbulence_->active())
    {
        nut_.setSize(x_.size(), 0);
    }
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::label Foam::SPH::singlePhaseCloud::pairModels() const
{
    const label k =
        isA<kernels::cubicSpline>(*kernel_) ? 0
      : isA<kernels::WendlandC2>(*kernel_) ? 1
      : isA<kernels::quinticSpline>(*kernel_) ? 2
      : -1;
    const label v =
        isA<viscosityModels::Morris>(*viscosity_) ? 0
      : isA<viscosityModels::artificial>(*viscosity_) ? 1
      : -1;
    const label d =
        isA<densityDiffusionModels::none>(*densityDiffusion_) ? 0
      : isA<densityDiffusionModels::MolteniColagrossi>(*densityDiffusion_) ? 1
      : isA<densityDiffusionModels::Fourtakas>(*densityDiffusion_) ? 2
      : -1;
    return k < 0 || v < 0 || d < 0 ? -1 : pairModelsCode(k, v, d);
}


template<bool Planar>
void Foam::SPH::singlePhaseCloud::fluidRates(const label a)
{
    const waterSums s = sumWaterTerms<Planar>
    (
        a,
        [this](const label b) { return volume_[b]; },
        [](const label, const bool, const sphPair&, const scalar, const vector&) {}
    );

    drhodt_[a] = rho_[a]*s.continuity + s.diffusion;
    dudt_[a] =
        (s.pressureFluid + s.pressureWall)/rho_[a]
      + s.viscousFluid + s.viscousWall + g_;
}


void Foam::SPH::singlePhaseCloud::wallContinuity(const label w)
{
    // The fluid neighbours within the support
    kernelPairs& pairs = kernelScratch();
    gatherKernelPairs(w, nFluid_, true, pairs);

    scalar continuity = 0;
    for (label k = 0; k < pairs.size(); ++k)
    {
        const label b = pairs.b[k];
        const vector gradW = pairs.f[k]*pairs.rab[k];
        continuity += (m_[b]/rho_[b])*((-u_[b]) & gradW);
    }
    drhodt_[w] = rho_[w]*continuity;
}


void Foam::SPH::singlePhaseCloud::wallRates()
{
    const label n = x_.size();
    if (wallBoundary_->evolvesWallDensity())
    {
        #pragma omp for schedule(dynamic, sphChunk) nowait
        for (label w = nFluid_; w < n; ++w)
        {
            wallContinuity(w);
        }
    }
    else
    {
        #pragma omp for schedule(dynamic, 8*sphChunk) nowait
        for (label w = nFluid_; w < n; ++w)
        {
            drhodt_[w] = 0;
        }
    }
}


bool Foam::SPH::singlePhaseCloud::updateVolumesPlanar()
{
    const label n = x_.size();
    #pragma omp single
    volume_.setSize(n);

    const scalar zPlane = n ? x_[0].z() : 0;
    label nOffPlane = 0;
    forOwnedChunks
    (
        n,
        8*sphChunk,
        [&](const label i)
        {
            volume_[i] = m_[i]/rho_[i];
            const scalar uz = i < nFluid_ ? u_[i].z() : uWall_[i].z();
            if (!(x_[i].z() == zPlane && uz == 0)) ++nOffPlane;
        }
    );

    // The reduction's barrier: every volume is set after it
    const label nOff = countReduction_.reduce(nOffPlane, plusOp<label>());
    return g_.z() == 0 && nOff == 0;
}


void Foam::SPH::singlePhaseCloud::computeRates()
{
    // Inside the evaluation's parallel region (sphCloud::evaluate): the
    // particle volumes and the plane test, then (a barrier) the eddy
    // viscosity, then (a barrier) the fluid and the wall rates side by side
    const bool planar = updateVolumesPlanar();
    threadProfile::mark(threadProfile::volumes);

    updateEddyViscosity([this](const label b) { return volume_[b]; });
    threadProfile::mark(threadProfile::eddyViscosity);

    // Every thread has the same planar (a team reduction): the same loop
    // Each thread on the particles it had in the element-wise loops
    // (ownedSchedule, sphOpenMP.H); no barrier: the walls' loop follows
    if (planar)
    {
        forOwnedChunks
        (
            nFluid_, sphChunk, [this](const label a) { fluidRates<true>(a); }
        );
    }
    else
    {
        forOwnedChunks
        (
            nFluid_, sphChunk, [this](const label a) { fluidRates<false>(a); }
        );
    }
    countWaterTerms();

    wallRates();
}


void Foam::SPH::singlePhaseCloud::particleFields(particleFieldRefs& f)
{
    sphCloud::particleFields(f);
    f.scalars.append(&nut_);
}


void Foam::SPH::singlePhaseCloud::countWaterTerms()
{
    countEvaluations("pressure", nFluid_);
    countEvaluations(termName("viscosity", viscosity_->type()), nFluid_);
    if (densityDiffusion_->active())
    {
        countEvaluations
        (
            termName("densityDiffusion", densityDiffusion_->type()), nFluid_
        );
    }
}


void Foam::SPH::singlePhaseCloud::collectOutputFields
(
    particleWriter::fields& f
) const
{
    sphCloud::collectOutputFields(f);
    if (nut_.size())
    {
        f.scalars.insert("nut", &nut_);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPH::singlePhaseCloud::deltaT(const scalar maxDeltaT)
{
    scalar dt = sphCloud::deltaT(maxDeltaT);
    if (maxNut_ > VSMALL && 0.125*sqr(h_)/maxNut_ < dt)
    {
        dt = 0.125*sqr(h_)/maxNut_;
        deltaTLimiter_ = "turbulent viscosity";
    }
    return dt;
}


Foam::wordList Foam::SPH::singlePhaseCloud::activeTerms() const
{
    DynamicList<word> terms;
    terms.append("pressure");
    terms.append(termName("viscosity", viscosity_->type()));
    if (densityDiffusion_->active())
    {
        terms.append(termName("densityDiffusion", densityDiffusion_->type()));
    }
    if (turbulence_->active())
    {
        terms.append(termName("turbulence", turbulence_->type()));
    }
    if (shifting_->active())
    {
        terms.append(termName("particleShifting", shifting_->type()));
    }
    return wordList(terms);
}

// ************************************************************************* //
