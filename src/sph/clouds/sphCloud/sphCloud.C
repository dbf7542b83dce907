/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphDictionaryChecks.H"
#include "latticeSeeder.H"
#include "volFields.H"
#include "uniformDimensionedFields.H"
#include "HashTable.H"
#include "IFstream.H"
#include "stopSignals.H"
#include "timeScheduleAccess.H"
#include "PstreamCombineReduceOps.H"
#include <chrono>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(sphCloud, 0);
    defineRunTimeSelectionTable(sphCloud, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::vector readGravity(const Foam::fvMesh& mesh)
{
    using namespace Foam;

    const uniformDimensionedVectorField gField
    (
        IOobject
        (
            "g",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    const vector g(gField.value());

    // A 2D case solves in the plane normal to its empty direction: gravity
    // along that direction means the mesh was extruded the wrong way
    const Vector<label>& solD = mesh.solutionD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] < 0 && mag(g[d]) > 1e-6*mag(g))
        {
            // The file as a dictionary, so that the error names it
            IFstream is(gField.objectPath());
            const dictionary gDict(is);
            FatalIOErrorInFunction(gDict)
                << "Entry 'value' " << g << " in " << gDict.name()
                << " has a component along direction " << vector::componentNames[d]
                << ", the empty direction of this 2D mesh (empty patches"
                << " normal to " << vector::componentNames[d] << ")." << nl
                << "    allowed: gravity in the mesh's solved plane; extrude"
                << " the 2D mesh along a direction normal to gravity" << nl
                << exit(FatalIOError);
        }
    }
    return g;
}


//- The ompMinParticles entry: a particle count >= 0
Foam::label readOmpMinParticles(const Foam::dictionary& dict)
{
    using namespace Foam;
    const label n = dict.getOrDefault<label>("ompMinParticles", 1000);
    if (n < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'ompMinParticles' in dictionary " << dict.name()
            << " has the value " << n << nl
            << "    allowed range: >= 0 (particles; 0: always threaded)"
            << nl << exit(FatalIOError);
    }
    return n;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::sphCloud::sphCloud
(
    const word& cloudName,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    cloud(mesh, cloudName),
    mesh_(mesh),
    dict_(dict),
    dp_(getPositive(dict, "dp")),
    h_(getBoundedOrDefault(dict, "hdp", 1.2, 0.5, 4)*dp_),
    nDim_(mesh.nSolutionD()),
    g_(readGravity(mesh)),
    rhoWater_(getPositive(dict.subDict("water"), "rho")),
    nuWater_(getNonNegativeOrDefault(dict.subDict("water"), "nu", 1e-6)),
    CFL_(getBoundedOrDefault(dict, "CFL", 0.15, 0, 1, false, true)),
    reorderInterval_(dict.getOrDefault<label>("reorderInterval", 50)),
    neighbourSkin_
    (
        getBoundedOrDefault(dict, "neighbourSkin", 0.1, 0, 1)
    ),
    ompMinParticles_(readOmpMinParticles(dict)),
    threads_(maxThreads(), dict),
    reportInterval_(dict.getOrDefault<label>("reportInterval", 1000)),
    reportWallTime_(getPositiveOrDefault(dict, "reportWallTime", 10)),
    kernel_(nullptr),
    eos_(nullptr),
    viscosity_(nullptr),
    densityDiffusion_(nullptr),
    wallBoundary_(nullptr),
    timeScheme_(nullptr),
    shifting_(nullptr),
    nFluid_(0),
    pressureStale_(false),
    ratesValid_(false),
    keptScalarRates_(),
    keptVectorRates_(),
    search_(1, mesh.solutionD()),
    writers_(),
    maxAcceleration_(mag(g_)),
    deltaTLimiter_("none"),
    nRemoved_(0),
    nSteps_(0),
    lastReportStep_(0),
    lastReportWallTime_(0),
    particleSteps_(0),
    interactions_(0),
    allPairs_(0),
    clock_(),
    startSimTime_(mesh.time().value()),
    loopStartWallTime_(-1),
    densityBand_
    (
        getBoundedOrDefault(dict, "densityBand", 0.2, 0, 1, false, true)
    ),
    minDeltaT_(0),
    wallSide_(false),
    closedMesh_(false),
    boxMesh_(false),
    maxAcceleration0_(maxAcceleration_),
    failure_(),
    restartState_(),
    timeRestored_(false),
    sliceAxis_(0),
    cuts_(),
    nHalo_(0),
    haloWidth_(0),
    distributed_(false),
    nMigrated_(0),
    commTime_(0)
{
    Info<< "Constructing SPH cloud " << cloudName << " (" << nDim_ << "D)" << nl;

    kernel_ = kernel::New(dict, nDim_, h_);
    eos_ = equationOfState::New(dict, rhoWater_);
    viscosity_ = viscosityModel::New(dict, nuWater_, h_);
    densityDiffusion_ = densityDiffusionModel::New(dict, h_);
    wallBoundary_ = wallBoundary::New(dict);
    timeScheme_ = timeScheme::New(dict);
    shifting_ =
        particleShiftingModel::New(dict, *kernel_, dp_, mesh.solutionD());
    writers_ = particleWriter::New(mesh, cloudName, dict);

    search_ = cellLinkedList
    (
        kernel_->support(),
        mesh.solutionD(),
        neighbourSkin_*kernel_->support()
    );
    search_.setMinParallel(ompMinParticles_);
    kernelScratch_.setSize(maxThreads());

    // Continue the start time's state if it was written, else seed
    classifyBoundary();
    if (!readState())
    {
        seedParticles();
    }

    // Blow-up check of the stable step: default 1e-4 of the acoustic step
    minDeltaT_ =
        dict.found("minDeltaT")
      ? getPositive(dict, "minDeltaT")
      : 1e-4*CFL_*h_/eos_->c0();

    Info<< "    dp " << dp_ << ", h " << h_ << ", support " << kernel_->support()
        << nl
        << "    particles: " << nFluidGlobal() << " fluid, " << nWall() << " wall"
        << nl
        << "    c0 " << eos_->c0() << ", rho0 " << eos_->rho0()
        << ", g " << g_ << nl
        << "    blow-up checks: densityBand " << densityBand_
        << ", minDeltaT " << minDeltaT_ << nl
        << "    threads " << threads_.mode() << " (OMP_NUM_THREADS "
        << threads_.nMax() << ", ompMinParticles " << ompMinParticles_
        << ")" << nl << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::SPH::sphCloud::~sphCloud()
{
    // The count the cloud was made with, for what runs after it
    if (threads_.nThreads() != threads_.nMax())
    {
        setMaxThreads(threads_.nMax());
    }
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::tmp<Foam::scalarField> Foam::SPH::sphCloud::readCellField
(
    const word& fieldName
) const
{
    const volScalarField field
    (
        IOobject
        (
            fieldName,
            mesh_.time().timeName(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_
    );
    return tmp<scalarField>::New(field.primitiveField());
}


void Foam::SPH::sphCloud::seedParticles()
{
    const latticeSeeder seeder(mesh_, dp_, dict_);

    // The region filled with particles: where the sum of the seed fields
    // (by default alpha.<phase> of every phase, as setFields writes them for
    // a twoPhaseEulerFoam case; alpha.water for a single-phase case)
    // exceeds 0.5
    wordList defaultFields(1, word("alpha.water"));
    if (dict_.found("phases"))
    {
        defaultFields = dict_.get<wordList>("phases");
        for (word& name : defaultFields)
        {
            name = "alpha." + name;
        }
    }
    const wordList seedFields
    (
        dict_.found("seedField")
      ? wordList(1, dict_.get<word>("seedField"))
      : dict_.getOrDefault<wordList>("seedFields", defaultFields)
    );

    scalarField indicator(mesh_.nCells(), 0);
    for (const word& fieldName : seedFields)
    {
        indicator += readCellField(fieldName);
    }

    const latticeSeeder::seeds fluid(seeder.fluid(indicator));
    if (returnReduce(fluid.points.empty(), andOp<bool>()))
    {
        FatalIOErrorInFunction(dict_)
            << "The region of entry 'seedField' (sum of " << seedFields
            << " > 0.5 in time " << mesh_.time().timeName()
            << ") seeds no particle with dp = " << dp_ << nl
            << "    in dictionary " << dict_.name() << nl
            << exit(FatalIOError);
    }

    const label defaultLayers = label(ceil(kernel_->support()/dp_ - SMALL));
    const label nLayers(dict_.getOrDefault<label>("wallLayers", defaultLayers));
    if (nLayers < 1 || nLayers > 10)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'wallLayers' in dictionary " << dict_.name()
            << " has the value " << nLayers << nl
            << "    allowed range: [1, 10]" << nl << exit(FatalIOError);
    }
    const latticeSeeder::seeds walls(seeder.walls(nLayers));

    nFluid_ = fluid.points.size();
    const label n = nFluid_ + walls.points.size();
    seedCells_ = fluid.cells;

    x_.setSize(n);
    SubList<point>(x_, nFluid_) = fluid.points;
    SubList<point>(x_, walls.points.size(), nFluid_) = walls.points;

    u_.setSize(n, Zero);
    uWall_.setSize(n, Zero);
    dudt_.setSize(n, Zero);
    drhodt_.setSize(n, Zero);
    p_.setSize(n, 0);
    m_.setSize(n, rhoWater_*pow(dp_, nDim_));
    rho_.setSize(n, rhoWater_);
    id_ = identity(n);
    makeGlobalIds();

    setHydrostaticDensity(fluid.ijk);
}


void Foam::SPH::sphCloud::setHydrostaticDensity(const UList<labelVector>& ijk)
{
    const scalar magG = mag(g_);
    if (magG < VSMALL)
    {
        // No gravity: c0 must be given, the fluid starts at rho0
        eos_->setC0FromDepth(0, 0);
        return;
    }
    const vector up(-g_/magG);

    // The lattice axis closest to the vertical
    direction vertical = 0;
    for (direction d = 1; d < vector::nComponents; ++d)
    {
        if (mag(up[d]) > mag(up[vertical])) vertical = d;
    }

    // Height of the highest particle in each lattice column
    HashTable<scalar, labelVector, Hash<labelVector>> columnTop;
    scalar zMin = GREAT, zMax = -GREAT;
    for (label i = 0; i < nFluid_; ++i)
    {
        labelVector key(ijk[i]);
        key[vertical] = 0;
        const scalar z = up & x_[i];
        auto iter = columnTop.find(key);
        if (iter.found())
        {
            *iter = max(*iter, z);
        }
        else
        {
            columnTop.insert(key, z);
        }
        zMin = min(zMin, z);
        zMax = max(zMax, z);
    }

    // Parallel: the columns and the depth over all processors
    combineColumnTops(columnTop);
    reduce(zMin, minOp<scalar>());
    reduce(zMax, maxOp<scalar>());

    // Sound speed from the initial water depth (doc/model.md §3.3)
    eos_->setC0FromDepth(magG, zMax - zMin + dp_);

    for (label i = 0; i < nFluid_; ++i)
    {
        labelVector key(ijk[i]);
        key[vertical] = 0;
        const scalar depth = columnTop[key] - (up & x_[i]) + 0.5*dp_;
        rho_[i] = eos_->rho(rhoWater_*magG*depth);
        p_[i] = eos_->p(rho_[i]);

        // Each particle fills its lattice cell at its initial density, so
        // that the initial state is the discrete hydrostatic equilibrium
        m_[i] = rho_[i]*pow(dp_, nDim_);
    }
}


void Foam::SPH::sphCloud::endStep()
{
    const boundBox& bb = mesh_.bounds();

    // The particles outside the mesh's box (element-wise and an integer
    // count: the same on any thread count).  p = p(rho) of the state is
    // computed by its first reader (pressureStale_): a step's evaluations
    // compute their own, so only writes, function objects and tests need
    // it; p(rho) of a particle is the same double whenever it is computed
    // (compactFluid and the reordering carry the stale values with the
    // particles, recomputed from their rho)
    pressureStale_ = true;
    boolList keep(nFluid_);
    label nOut = 0;
    #pragma omp parallel if (x_.size() >= ompMinParticles_)
    {
        threadProfile::enter();

        #pragma omp for schedule(static) reduction(+:nOut)
        for (label i = 0; i < nFluid_; ++i)
        {
            keep[i] = bb.contains(x_[i]);
            if (!keep[i]) ++nOut;
        }
        threadProfile::mark(threadProfile::endStep);
    }

    if (nOut)
    {
        compactFluid(keep);
        nRemoved_ += nOut;
        Info<< "    removed " << nOut << " particles that left the domain ("
            << nRemoved_ << " in all)" << endl;
    }
}


void Foam::SPH::sphCloud::compactFluid(const boolList& keep)
{
    compactFirst(x_, keep);
    compactFirst(u_, keep);
    compactFirst(rho_, keep);
    compactFirst(p_, keep);
    compactFirst(m_, keep);
    compactFirst(uWall_, keep);
    compactFirst(id_, keep);
    compactFirst(dudt_, keep);
    compactFirst(drhodt_, keep);
    search_.invalidate();
    seedCells_.clear();

    label n = 0;
    for (const bool k : keep)
    {
        if (k) ++n;
    }
    nFluid_ = n;
}


void Foam::SPH::sphCloud::reorderFluid(const labelList& newToOld)
{
    permuteFirst(x_, newToOld);
    permuteFirst(u_, newToOld);
    permuteFirst(rho_, newToOld);
    permuteFirst(p_, newToOld);
    permuteFirst(m_, newToOld);
    permuteFirst(id_, newToOld);
    permuteFirst(dudt_, newToOld);
    permuteFirst(drhodt_, newToOld);
}


void Foam::SPH::sphCloud::reorderStorage()
{
    // Fluid particles in the cell order of their current positions (binned
    // now: the order must not depend on when the neighbour list was last
    // built, so that a run continued from a written state reorders as the
    // uninterrupted one; parallel: the owned particles, no halo)
    const labelList& order = search_.binOrder(x_);
    if (order.size() != x_.size())
    {
        return;
    }

    labelList newToOld(nFluid_);
    label n = 0;
    for (const label i : order)
    {
        if (i < nFluid_) newToOld[n++] = i;
    }
    reorderFluid(newToOld);

    seedCells_.clear();

    // The neighbour list held the old indices: rebuilt for the new order,
    // for what reads it between steps (function objects' neighbour counts)
    search_.build(x_, nFluid_);
}


void Foam::SPH::sphCloud::collectOutputFields(particleWriter::fields& f) const
{
    f.vectors.insert("U", &u_);
    f.scalars.insert("rho", &rho_);
    if (pressureStale_) updateStalePressure();
    f.scalars.insert("p", &p_);
    f.scalars.insert("mass", &m_);
    f.labels.insert("id", &id_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPH::sphCloud::totalMass() const
{
    return sum(SubList<scalar>(m_, nFluid_));
}


Foam::SPH::particleWriter::fields Foam::SPH::sphCloud::outputFields() const
{
    particleWriter::fields f;
    collectOutputFields(f);
    return f;
}


Foam::scalar Foam::SPH::sphCloud::maxSpeed() const
{
    scalar result = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        result = max(result, magSqr(u_[i]));
    }
    return sqrt(result);
}


void Foam::SPH::sphCloud::updatePressure()
{
    forOwnedChunks
    (
        nFluid_,
        8*sphChunk,
        [this](const label i) { p_[i] = eos_->p(rho_[i]); }
    );
    teamBarrier();
}


void Foam::SPH::sphCloud::updateStalePressure() const
{
    // p_ is the cloud's cache of p(rho): filled here for a const reader
    sphCloud& cloud = const_cast<sphCloud&>(*this);
    owned_.setThreads(maxThreads());
    #pragma omp parallel if (x_.size() >= ompMinParticles_)
    {
        cloud.updatePressure();
    }
    pressureStale_ = false;
}


void Foam::SPH::sphCloud::evaluate()
{
    // Fluid pressure (its loop's barrier: complete before the walls and
    // the pairs read it)
    updatePressure();
    threadProfile::mark(threadProfile::pressure);

    // The neighbour list: kept while the particles stay within half the
    // skin of their positions at its build
    search_.update(x_, nFluid_);
    threadProfile::mark(threadProfile::search);

    // The state the walls show the fluid (its loop's barrier: complete
    // before the pairs read it)
    wallBoundary_->correct(*this);
    threadProfile::mark(threadProfile::walls);

    computeRates();

    // The largest acceleration of the owned fluid particles, once every
    // thread's rates are done
    #pragma omp barrier
    threadProfile::mark(threadProfile::rates);
    const label nOwned = nOwnedFluid();
    scalar aMax2 = 0;
    forOwnedChunks
    (
        nOwned,
        8*sphChunk,
        [&](const label i) { aMax2 = max(aMax2, magSqr(dudt_[i])); }
    );
    aMax2 = maxReduction_.reduce(aMax2, maxOp<scalar>());
    threadProfile::mark(threadProfile::acceleration);

    #pragma omp master
    maxAcceleration_ = sqrt(aMax2);
}


void Foam::SPH::sphCloud::updateRates()
{
    // Parallel: the neighbours from the other slabs, for this evaluation
    if (Pstream::parRun())
    {
        const scalar t0 = clock_.elapsedTime();
        insertHalo();
        search_.invalidate();
        commTime_ += clock_.elapsedTime() - t0;
    }

    // One parallel region (serial below ompMinParticles): scratch space and
    // reductions for its threads
    const label nThreads = maxThreads();
    if (kernelScratch_.size() < nThreads)
    {
        kernelScratch_.setSize(nThreads);
    }
    maxReduction_.setThreads(nThreads);
    countReduction_.setThreads(nThreads);
    owned_.setThreads(nThreads);
    search_.setThreads(nThreads);
    pairCount_.setSize(nFluid_);

    // The evaluation computes p(rho) of its state first (its readers in
    // the region find p_ current)
    pressureStale_ = false;
    #pragma omp parallel if (x_.size() >= ompMinParticles_)
    {
        threadProfile::enter();
        evaluate();
    }

    const label nOwned = nOwnedFluid();
    label pairs = 0;
    for (label i = 0; i < nOwned; ++i)
    {
        pairs += pairCount_[i];
    }
    interactions_ += pairs;

    ratesValid_ = true;
    allPairs_ += search_.neighbourStart()[x_.size()];

    if (Pstream::parRun())
    {
        removeHalo();
    }
}


void Foam::SPH::sphCloud::storeOldState()
{
    // The copies shared out (element-wise: the same on any thread count)
    const label n = x_.size();
    x0_.setSize(n);
    u0_.setSize(n);
    rho0_.setSize(n);
    #pragma omp parallel if (n >= ompMinParticles_)
    {
        threadProfile::enter();
        storeOldFields();
        threadProfile::mark(threadProfile::storeOld);
    }
}


void Foam::SPH::sphCloud::storeOldFields()
{
    const label n = x_.size();
    #pragma omp for schedule(static) nowait
    for (label i = 0; i < n; ++i)
    {
        x0_[i] = x_[i];
        u0_[i] = u_[i];
        rho0_[i] = rho_[i];
    }
}


void Foam::SPH::sphCloud::advanceFields(const scalar dt, const bool fromOld)
{
    // Element-wise updates shared out: the same on any thread count
    #pragma omp parallel if (rho_.size() >= ompMinParticles_)
    {
        threadProfile::enter();
        advanceFieldsShared(dt, fromOld);
        threadProfile::mark(threadProfile::advanceFields);
    }

    if (wallBoundary_->evolvesWallDensity())
    {
        wallBoundary_->boundWallDensity(*this);
    }
}


void Foam::SPH::sphCloud::advanceFieldsShared
(
    const scalar dt,
    const bool fromOld
)
{
    const vectorField& uStart = fromOld ? u0_ : u_;
    const scalarField& rhoStart = fromOld ? rho0_ : rho_;
    const label n = rho_.size();

    #pragma omp for schedule(static) nowait
    for (label i = 0; i < nFluid_; ++i)
    {
        u_[i] = uStart[i] + dt*dudt_[i];
        rho_[i] = rhoStart[i] + dt*drhodt_[i];
    }
    if (wallBoundary_->evolvesWallDensity())
    {
        #pragma omp for schedule(static) nowait
        for (label i = nFluid_; i < n; ++i)
        {
            rho_[i] = rhoStart[i] + dt*drhodt_[i];
        }
    }
}


void Foam::SPH::sphCloud::advancePositions
(
    const scalar dt,
    const bool fromOld,
    const bool meanVelocity
)
{
    const pointField& xStart = fromOld ? x0_ : x_;

    #pragma omp parallel if (nFluid_ >= ompMinParticles_)
    {
        threadProfile::enter();
        #pragma omp for schedule(static)
        for (label i = 0; i < nFluid_; ++i)
        {
            const vector v = meanVelocity ? 0.5*(u_[i] + u0_[i]) : u_[i];
            x_[i] = xStart[i] + dt*v;
        }
        threadProfile::mark(threadProfile::advancePositions);
    }
}


Foam::scalar Foam::SPH::sphCloud::deltaT(const scalar maxDeltaT)
{
    // The largest speeds and acceleration over all processors
    List<scalar> maxima(3);
    maxima[0] = maxSpeed();
    maxima[1] = soundSpeed();
    maxima[2] = maxAcceleration_;
    if (Pstream::parRun())
    {
        const scalar t0 = clock_.elapsedTime();
        Pstream::listCombineGather(maxima, maxEqOp<scalar>());
        Pstream::listCombineScatter(maxima);
        commTime_ += clock_.elapsedTime() - t0;
    }

    const scalar dtAcoustic =
        CFL_*h_/(maxima[1] + maxima[0]);
    const scalar dtForce = 0.25*sqrt(h_/max(maxima[2], VSMALL));
    const scalar nuMax = viscosity_->nuMax();
    const scalar dtViscous = nuMax > VSMALL ? 0.125*sqr(h_)/nuMax : GREAT;

    scalar dt = dtAcoustic;
    deltaTLimiter_ = "acoustic";
    if (dtForce < dt)
    {
        dt = dtForce;
        deltaTLimiter_ = "force";
    }
    if (dtViscous < dt)
    {
        dt = dtViscous;
        deltaTLimiter_ = "viscous";
    }
    if (maxDeltaT < dt)
    {
        dt = maxDeltaT;
        deltaTLimiter_ = "maxDeltaT";
    }
    return dt;
}


void Foam::SPH::sphCloud::adaptThreads(const scalar stepTime)
{
    // A serial step says nothing of the threads
    if (x_.size() < ompMinParticles_)
    {
        return;
    }
    const label n = threads_.record(stepTime);
    if (n != maxThreads())
    {
        setMaxThreads(n);
    }
}


void Foam::SPH::sphCloud::evolve(const scalar dt)
{
    if (loopStartWallTime_ < 0)
    {
        loopStartWallTime_ = clock_.elapsedTime();
    }

    // The step's wall time for the thread count (adaptiveThreads), without
    // the exchanges of a parallel run (waits for the other processors)
    const auto stepStart = std::chrono::steady_clock::now();
    const scalar commStart = commTime_;

    // The count adaptiveThreads gives this step: at the first step its
    // starting count (one below OMP_NUM_THREADS when adaptive), later the
    // one adaptThreads applied after the step before
    if (x_.size() >= ompMinParticles_ && threads_.nThreads() != maxThreads())
    {
        setMaxThreads(threads_.nThreads());
    }

    // The state at the start of the step, restored if a check fails
    storeOldState();
    maxAcceleration0_ = maxAcceleration_;
    failure_.clear();

    timeScheme_->advance(*this, dt);
    shiftParticles(dt);

    // Blow-up checks (sphCloudChecks.C) before any particle is removed
    if (!checkState())
    {
        return;
    }
    // The state at the end of the step is consistent: p = p(rho); the
    // particles that left the domain removed
    endStep();

    ++nSteps_;
    particleSteps_ += nFluid_;

    // Parallel: rebalance the slabs at the reorder steps, then move the
    // particles that left this slab to their owner
    if (Pstream::parRun())
    {
        const scalar t0 = clock_.elapsedTime();
        if (reorderInterval_ > 0 && nSteps_ % reorderInterval_ == 0)
        {
            balanceSlabs();
        }
        migrateParticles();
        commTime_ += clock_.elapsedTime() - t0;
    }

    if (reorderInterval_ > 0 && nSteps_ % reorderInterval_ == 0)
    {
        reorderStorage();
    }

    const std::chrono::duration<double> stepTime =
        std::chrono::steady_clock::now() - stepStart;
    adaptThreads(stepTime.count() - (commTime_ - commStart));
}


void Foam::SPH::sphCloud::writeParticles()
{
    // One field table for every format
    particleWriter::fields f;
    collectOutputFields(f);
    const label nGlobal = nFluidGlobal();

    for (particleWriter& writer : writers_)
    {
        const fileName file = writer.write(SubList<point>(x_, nFluid_), f);
        Info<< "    wrote " << file.relative(mesh_.time().path()).c_str()
            << " (" << nGlobal << " particles"
            << (Pstream::parRun() ? " on all processors" : "") << ")" << nl;

        writer.writeWalls(SubList<point>(x_, nWall(), nFluid_));
    }
}


void Foam::SPH::sphCloud::report(const bool force)
{
    const scalar wall = clock_.elapsedTime();
    bool due =
        force
     || nSteps_ - lastReportStep_ >= reportInterval_
     || wall - lastReportWallTime_ >= reportWallTime_;

    // Parallel: every processor reports when one is due (the line sums)
    reduce(due, orOp<bool>());
    if (!due)
    {
        return;
    }
    lastReportStep_ = nSteps_;
    lastReportWallTime_ = wall;

    const Time& runTime = mesh_.time();
    const scalar span = runTime.endTime().value() - startSimTime_;
    const scalar done = span > 0 ? (runTime.value() - startSimTime_)/span : 1;
    const scalar eta = done > SMALL ? wall*(1 - done)/done : 0;

    Info<< "Time = " << runTime.timeName()
        << "  deltaT = " << runTime.deltaTValue() << " (" << deltaTLimiter_ << ")"
        << "  step " << nSteps_
        << "  " << label(100*done) << "% done"
        << "  wall " << label(wall) << " s, ETA " << label(eta) << " s"
        << "  particles " << nFluidGlobal() << endl;
}


void Foam::SPH::sphCloud::summary() const
{
    const scalar total = clock_.elapsedTime();
    const scalar setup = max(loopStartWallTime_, 0);
    const scalar wall = max(total - setup, SMALL);

    // Parallel: the sums over all processors, the slowest wall time
    const scalar wallMax = returnReduce(wall, maxOp<scalar>());
    const double particleSteps =
        returnReduce(scalar(particleSteps_), sumOp<scalar>());
    const double interactions =
        returnReduce(scalar(interactions_), sumOp<scalar>());
    const label nFluid = nFluidGlobal();
    const label nRemoved = returnReduce(nRemoved_, sumOp<label>());
    const scalar commMax = returnReduce(commTime_, maxOp<scalar>());
    const scalar pairsMax = returnReduce(scalar(allPairs_), maxOp<scalar>());

    Info<< nl << "SPH summary for cloud " << name() << nl
        << "    steps                       " << nSteps_ << nl
        << "    fluid particles             " << nFluid
        << " (removed " << nRemoved << ")" << nl
        << "    wall time [s]               " << wallMax
        << "  (time loop; set-up " << setup << ")" << nl
        << "    particle-steps per second   " << particleSteps/wallMax << nl
        << "    interactions per second     " << interactions/wallMax
        << "  (fluid-neighbour pairs x rate evaluations)" << nl
        << "    interactions per particle   "
        << (particleSteps > 0 ? interactions/particleSteps/timeScheme_->nEvaluations() : 0)
        << nl
        << "    pairs evaluated             " << pairsMax
        << "  (all particles' listed candidate pairs, walls and halo"
        << " included; parallel: the largest processor)" << nl
        << "    neighbour list builds       " << search_.nBuilds()
        << "  (skin " << neighbourSkin_ << " support: "
        << search_.skin() << " m)" << nl
        << "    OpenMP threads              "
        << (x_.size() >= ompMinParticles_ ? maxThreads() : 1)
        << "  (ompMinParticles " << ompMinParticles_ << "; threads "
        << threads_.summary().c_str() << ")" << nl;
    if (Pstream::parRun())
    {
        Info<< "    processors                  " << Pstream::nProcs() << nl
            << "    migrated particles          "
            << returnReduce(nMigrated_, sumOp<label>())
            << " (moved to another processor's slab)" << nl
            << "    communication [s]           " << commMax
            << "  (share " << 100*commMax/wallMax
            << " %: halo, migration and reductions, waits included;"
            << " largest over processors)" << nl;
    }
    Info<< "    term evaluations            (particle evaluations"
        << (Pstream::parRun() ? ", all processors, halo included" : "")
        << ")" << nl;
    for (const word& term : termEvaluations_.sortedToc())
    {
        // Parallel: every processor has the same terms
        const scalar n =
            returnReduce(scalar(termEvaluations_[term]), sumOp<scalar>());
        Info<< "        " << term << ' ' << n << nl;
    }
    Info<< endl;

    threadProfile::report();
}

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::SPH::solveStep
(
    Time& runTime,
    sphCloud& cloud,
    const scalar maxDeltaT
)
{
    // A restarted cloud continues the exact time and write schedule of its
    // state (once)
    cloud.restoreTimeState(runTime);

    // A parallel run moves the particles to their slabs (once)
    cloud.distribute();

    // The step of every processor is the smallest
    const scalar dt = returnReduce(cloud.deltaT(maxDeltaT), minOp<scalar>());
    if (!cloud.checkDeltaT(dt))
    {
        stopOnFailure(runTime, cloud);
    }

    const scalar oldTime = runTime.value();
    const label oldTimeIndex = runTime.timeIndex();
    const label oldWriteTimeIndex = timeScheduleAccess::writeTimeIndex(runTime);

    runTime.setDeltaT(dt);
    ++runTime;

    cloud.evolve(runTime.deltaTValue());

    if (!cloud.failure().empty())
    {
        // The cloud is back at the start of the step: so is the time
        runTime.setTime(oldTime, oldTimeIndex);
        timeScheduleAccess::writeTimeIndex(runTime) = oldWriteTimeIndex;
        stopOnFailure(runTime, cloud);
    }

    // SIGINT/SIGTERM (stopSignals): write this time and end the run
    // (parallel: caught by any processor, so that all stop together)
    label signum = stopSignals::caught();
    reduce(signum, maxOp<label>());

    if (runTime.writeTime() || signum)
    {
        cloud.writeParticles();
        cloud.writeState();
    }

    if (signum)
    {
        Info<< nl << stopSignals::name(signum) << " caught: wrote time "
            << runTime.timeName() << ", stopping the run" << nl << endl;
        runTime.writeAndEnd();
    }
    else
    {
        runTime.write();
    }

    cloud.report();
}


// ************************************************************************* //
