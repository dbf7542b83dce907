/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::sphCloud

Description
    Base class of the SPH particle clouds.  A cloud is an OpenFOAM cloud
    (an objectRegistry registered under the mesh), so function objects and
    writers find it by name.  It owns

    - the particles, in contiguous structure-of-arrays storage: fluid
      particles first [0, nFluid), wall particles after them, periodically
      reordered by neighbour-search cell so that neighbours are close in
      memory;
    - the cell-linked-list neighbour search;
    - the run-time selected models: kernel, equation of state, viscosity,
      density diffusion, wall boundary, time scheme and particle shifting;
    - the time-step control, the progress report and the particle output.

    A derived cloud type supplies the pair interactions (computeRates) and
    may carry more per-particle fields (storeOldState, advanceFields,
    reorderFluid, writeFields).

Usage
    constant/sphProperties (keywords and defaults; the defaults are the
    reference paper's choices):
    \verbatim
    cloudType       singlePhase;    // the derived cloud type
    dp              0.005;          // particle spacing [m]          (required)
    hdp             1.2;            // h/dp, [0.5, 4]
    kernel          cubicSpline;    // WendlandC2, quinticSpline
    timeScheme      Euler;          // symplectic
    CFL             0.15;           // acoustic Courant number, (0, 1]
    seedFields      (alpha.water);  // initial region (setFields): where the
                                    // sum of these fields exceeds 0.5;
                                    // default alpha.<phase> of each phase
    wallLayers      3;              // default: ceil(support/dp), [1, 10]
    reorderInterval 50;             // steps between storage reordering
    neighbourSkin   0.1;            // Verlet skin of the neighbour list, as
                                    // a fraction of the kernel support
                                    // (0: rebuilt at every evaluation)
    ompMinParticles 1000;           // fewer particles (fluid + wall) run
                                    // serial whatever OMP_NUM_THREADS
    threads         adaptive;       // fixed: OMP_NUM_THREADS throughout;
                                    // adaptive: fewer when they are faster
                                    // (a busy machine), measured; or
                                    // { type adaptive; windowSteps 16;
                                    // windowTime 0.2; probeInterval 10; }
                                    // (adaptiveThreads.H)
    reportInterval  1000;           // steps between progress lines
    reportWallTime  10;             // ... or wall seconds, what comes first
    cloudName       sphCloud;       // the cloud's name (registry, output files)
    densityBand     0.2;            // blow-up check: |rho/rho0 - 1| <= band,
                                    // (0, 1]
    minDeltaT       1e-8;           // blow-up check: smallest stable step [s]
                                    // (default 1e-4 CFL h/c0)
    water           { rho 1000; nu 1e-6; }  // rho required; nu >= 0
    equationOfState { type Tait; gamma 7; c0Coeff 10; }
    viscosity       { type Morris; }
    densityDiffusion none;          // MolteniColagrossi, Fourtakas
    wallBoundary    { type dummyParticles; slip noSlip; }   // dynamic
    particleShifting none;          // or { type Lind; } (Lind.H)
    writeFormats    (vtp);          // particle output at each write time:
                                    // vtp, ensight, lagrangian (particleWriter)
    \endverbatim
    Gravity is read from constant/g as in any OpenFOAM case.

    Particle shifting (sphCloudShifting.C): once per step, after the time
    scheme, the selected particleShiftingModel gives each fluid particle a
    shift delta r_a (none: nothing is built or run).  The cloud updates
    the neighbour list to the end-of-step positions (the Verlet list is
    rebuilt only if a particle moved more than half its skin; parallel:
    with the halo, whose particles keep their shift-free state), corrects the fields
    to the new position and moves the particle.  Single-phase correction,
    first-order Taylor (as Lind et al. 2012) of the velocity and the
    density, from the fluid neighbours' differences:
        phi_a <- phi_a + delta r_a . sum_b V_b (phi_b - phi_a) grad_a W_ab
    for phi = u, rho; the mass m_a is unchanged (mass conserved exactly),
    so the volume m/rho follows the corrected density.  All gradients are
    taken before any particle moves (the result does not depend on the
    order or the thread count).  A derived cloud replaces the correction
    (correctShiftedFields; the mixture's conservative one: mixtureCloud.H).

    Evaluation and OpenMP (sphCloud.C, sphOpenMP.H): each force evaluation
    (updateRates) is one parallel region: the fluid pressure and the
    neighbour list's displacement check, the list's rebuild when a particle
    moved more than half the skin since the last one (cellLinkedList), the
    wall boundary, the derived cloud's computeRates and the largest
    acceleration, each loop shared out in small chunks: the fluid loops
    (pressure, volumes, the pair loop, acceleration) with forOwnedChunks
    (each thread starts on the particles schedule(static) gives it in the
    step's element-wise loops, so their data stays in its core's cache,
    then takes the others' remaining chunks: ownedSchedule, sphOpenMP.H),
    the others with schedule dynamic; either way a thread the operating
    system deschedules on a busy machine delays only its chunk.  A barrier
    only where a loop reads what the one before wrote.  With fewer than ompMinParticles particles the region
    runs on one thread (threads do not pay for so little work per step).
    The thread count of the steps is adaptive by default (adaptiveThreads:
    each step's wall time is measured, and fewer threads are used while
    they are faster, as on a machine where another program runs).
    The solver sets OMP_WAIT_POLICY PASSIVE unless the environment sets
    it (sphSedimentFoam.C).  Each particle's rates are summed by one
    thread in a fixed order: results do not depend on the thread count.

    Robustness and restart (sphCloudChecks.C, sphCloudIO.C): after each step
    the fluid particles are checked (NaN/Inf, density band, through a wall,
    and the derived cloud's own checks; outside the mesh at write times for
    a closed mesh; the stable step against minDeltaT); a failed check
    restores the state at the start of the step and records the diagnosis
    (failure()), which solveStep writes and stops on.  At every write time
    the full state is written to <time>/uniform/sphState/<cloudName>/ (a
    temporary folder renamed into place); a start time holding it is
    continued from it instead of seeding.

    Parallel runs (sphCloudParallel.C; decomposePar, mpirun ...
    sphSedimentFoam -parallel): particle-space slabs along one axis,
    rebalanced by particle count every reorderInterval steps; a halo of
    2 supports + dp copied to the neighbouring slabs for each evaluation
    and removed after it; migration after each step; walls replicated;
    global reductions of the step, the checks and the reports.  Every
    per-particle field is listed by particleFields (derived clouds add
    theirs) and travels with its particle.

SourceFiles
    sphCloud.C
    sphCloudNew.C
    sphCloudChecks.C
    sphCloudIO.C
    sphCloudParallel.C
    sphCloudRates.C
    sphCloudTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef sph_sphCloud_H
#define sph_sphCloud_H

#include "cloud.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "runTimeSelectionTables.H"
#include "kernel.H"
#include "equationOfState.H"
#include "viscosityModel.H"
#include "densityDiffusionModel.H"
#include "wallBoundary.H"
#include "timeScheme.H"
#include "particleShiftingModel.H"
#include "cellLinkedList.H"
#include "particleWriter.H"
#include "clockTime.H"
#include "labelVector.H"
#include "FixedList.H"
#include "HashTable.H"
#include "DynamicList.H"
#include "sphOpenMP.H"
#include "adaptiveThreads.H"
#include "sphPair.H"

namespace Foam
{
namespace SPH
{

class sphCloud
:
    public cloud
{
public:

    // Public Data Types

        //- Every per-particle field of a cloud, by address: the fields
        //  that travel with a particle between processors (migration) and
        //  are copied for the halo (sphCloudParallel.C).  A field sized to
        //  all particles (fluid + walls) is carried; any other size
        //  (unallocated) is skipped.
        struct particleFieldRefs
        {
            DynamicList<List<scalar>*> scalars;
            DynamicList<List<vector>*> vectors;
            DynamicList<List<label>*> labels;
        };

        //- The fields an evaluation (updateRates) leaves for the update
        //  (advanceFields), by address and restart-file name: the rates,
        //  which a scheme may combine across evaluations (keepRates,
        //  blendRates), and the coefficients the update takes as the last
        //  evaluation left them (e.g. the implicit drag's).  A scheme that
        //  reuses an evaluation in the next step carries all of them
        //  (sphCloudRates.C).  Fields not sized to all particles
        //  (unallocated) are skipped.
        struct rateFieldRefs
        {
            DynamicList<word> scalarNames;
            DynamicList<List<scalar>*> scalars;
            DynamicList<word> vectorNames;
            DynamicList<List<vector>*> vectors;
            DynamicList<word> coefficientNames;
            DynamicList<List<scalar>*> coefficients;
        };


protected:

    // Protected Data

        //- The mesh of the case
        const fvMesh& mesh_;

        //- The sph dictionary (constant/sphProperties)
        const dictionary dict_;

        //- Particle spacing
        const scalar dp_;

        //- Smoothing length
        const scalar h_;

        //- Number of solved dimensions
        const label nDim_;

        //- Gravity
        vector g_;

        //- Water density and kinematic viscosity
        scalar rhoWater_;
        scalar nuWater_;

        //- Acoustic Courant number
        const scalar CFL_;

        //- Steps between storage reordering
        const label reorderInterval_;

        //- Verlet skin of the neighbour list, fraction of the support
        const scalar neighbourSkin_;

        //- Smallest particle count (fluid + wall) run on more than one
        //  thread
        const label ompMinParticles_;

        //- The thread count of the steps: adaptive or fixed
        //  (adaptiveThreads.H)
        adaptiveThreads threads_;

        //- Progress report interval, steps and wall seconds
        const label reportInterval_;
        const scalar reportWallTime_;


        // Models

            autoPtr<kernel> kernel_;
            autoPtr<equationOfState> eos_;
            autoPtr<viscosityModel> viscosity_;
            autoPtr<densityDiffusionModel> densityDiffusion_;
            autoPtr<wallBoundary> wallBoundary_;
            autoPtr<timeScheme> timeScheme_;
            autoPtr<particleShiftingModel> shifting_;


        // Particles: fluid in [0, nFluid_), walls in [nFluid_, size)

            label nFluid_;

            pointField x_;
            vectorField u_;
            scalarField rho_;
            scalarField p_;
            scalarField m_;

            //- Velocity a wall particle shows to the viscous term
            vectorField uWall_;

            //- Persistent particle identity
            labelList id_;

            //- Rates of the last evaluation
            vectorField dudt_;
            scalarField drhodt_;

            //- State at the start of the step (multi-stage schemes)
            pointField x0_;
            vectorField u0_;
            scalarField rho0_;

            //- p_ of the fluid particles is not yet p(rho) of the state at
            //  the end of the step (set by endStep).  The next evaluation
            //  computes p(rho) of its own state first; the end-of-step
            //  pressure serves only the readers between steps (writes,
            //  function objects, tests), so p(), pRef() and the output
            //  fields compute it when they are first asked for it:
            //  p(rho) element by element, the same doubles as computed at
            //  once (doc/notes/mixspeed.md)
            mutable bool pressureStale_;

            //- True while the rate fields hold what the last evaluation,
            //  or the blend of a scheme, left for the next step (false at
            //  construction, after a failed step; set by updateRates and
            //  by a restart state that carries them)
            bool ratesValid_;

            //- The rates kept aside by keepRates and blendRates
            //  (sphCloudRates.C), in the order of rateFields
            List<scalarField> keptScalarRates_;
            List<vectorField> keptVectorRates_;


        //- The mesh cell of each fluid particle as seeded (empty when the
        //  cloud continued a written state); for the derived clouds'
        //  initial fields
        labelList seedCells_;

        //- Neighbour search over all particles
        cellLinkedList search_;

        //- Pairs within the support of each fluid particle in the last
        //  evaluation, set by the pair loop (interactions)
        mutable labelList pairCount_;

        //- Scratch space of each thread for the pair loops
        mutable List<kernelPairs> kernelScratch_;

        //- Team reductions for the evaluation's parallel region: largest
        //  values and counts (sphOpenMP.H)
        teamReduction<scalar> maxReduction_;
        teamReduction<label> countReduction_;

        //- The particle loops of an evaluation: each thread on the same
        //  particles from loop to loop, with stealing (sphOpenMP.H)
        mutable ownedSchedule owned_;

        //- Particle output: one writer per entry of writeFormats
        PtrList<particleWriter> writers_;


        // Diagnostics

            scalar maxAcceleration_;
            word deltaTLimiter_;
            label nRemoved_;
            label nSteps_;
            label lastReportStep_;
            scalar lastReportWallTime_;
            double particleSteps_;
            double interactions_;

            //- Neighbour pairs of all particles in the evaluations (fluid,
            //  halo and walls): the work of the pair loops
            double allPairs_;
            clockTime clock_;
            scalar startSimTime_;

            //- Wall time at the first step: throughput excludes the set-up
            scalar loopStartWallTime_;

            //- Particle evaluations of each term, under its activeTerms
            //  name, counted where its loop runs
            HashTable<double> termEvaluations_;


        // Robustness and restart (sphCloudChecks.C, sphCloudIO.C)

            //- Allowed density band: |rho/rho0 - 1| <= densityBand_
            const scalar densityBand_;

            //- Smallest acceptable stable step [s]
            scalar minDeltaT_;

            //- Bounding-box sides closed by walls (2d: min, 2d + 1: max)
            FixedList<bool, 6> wallSide_;

            //- True if every boundary face is a wall (or empty/wedge)
            bool closedMesh_;

            //- True if the mesh fills its bounding box with axis-aligned
            //  box cells: inside the box is inside the mesh (no point
            //  location needed)
            bool boxMesh_;

            //- maxAcceleration_ at the start of the step
            scalar maxAcceleration0_;

            //- Diagnosis of the failed check (empty: none failed)
            string failure_;

            //- The state read at construction (empty: seeded)
            dictionary restartState_;

            //- True once the Time was set from restartState_
            bool timeRestored_;


        // Parallel runs (sphCloudParallel.C): particle-space slab
        // decomposition along one axis, walls replicated on every processor

            //- Axis of the slab cuts (the longest solved axis of the mesh)
            direction sliceAxis_;

            //- Slab cuts: processor p owns [cuts_[p-1], cuts_[p])
            scalarList cuts_;

            //- Halo particles inserted at [nFluid_ - nHalo_, nFluid_)
            //  during an evaluation (0 outside updateRates)
            label nHalo_;

            //- Halo width: particles closer than this to a processor's slab
            //  are copied to it for each evaluation
            scalar haloWidth_;

            //- During an evaluation only the walls within haloWidth_ + dp
            //  of this slab take part (the others cannot reach an owned
            //  particle's rates): their indices among the walls, the
            //  indices of the others and the others' values, put back
            //  after the evaluation
            labelList nearWalls_;
            labelList farWalls_;
            List<List<scalar>> farScalars_;
            List<List<vector>> farVectors_;
            List<List<label>> farLabels_;

            //- True once the particles were distributed to their slabs
            bool distributed_;

            //- Fluid particles this processor sent to another one
            label nMigrated_;

            //- Wall time spent in exchanges and global reductions [s]
            mutable scalar commTime_;


    // Protected Member Functions

        //- The internal field of a volScalarField of the start time
        tmp<scalarField> readCellField(const word& fieldName) const;

        //- Seed the particles from the mesh and the seeding field
        void seedParticles();

        //- The largest speed c of the pressure waves relative to the
        //  particles, the acoustic limit dt <= CFL h/(c + |u|max): the
        //  water's c0 (a derived cloud with other waves returns the
        //  fastest of its coupled system, e.g. mixtureCloud::soundSpeed)
        virtual scalar soundSpeed() const
        {
            return eos_->c0();
        }

        //- The name of a term in activeTerms and termEvaluations, e.g.
        //  drag(WenYu)
        static word termName(const word& term, const word& model)
        {
            return term + '(' + model + ')';
        }

        //- Count n particle evaluations of a term: called by the loop
        //  that evaluates it, once per pass (inside the evaluation's
        //  parallel region every thread calls it, the first counts)
        void countEvaluations(const word& term, const double n)
        {
            if (threadNo() == 0)
            {
                termEvaluations_(term) += n;
            }
        }

        //- The evaluation on the threads of its parallel region (every
        //  thread calls it): pressure, neighbour list, walls, rates
        void evaluate();

        //- Give the wall time [s] of a step to the thread count's choice
        //  and apply the count it gives (threaded steps only)
        void adaptThreads(const scalar stepTime);

        //- Hydrostatic initial density, column by column
        void setHydrostaticDensity(const UList<labelVector>& ijk);

        //- End of a step that passed the checks: the removal of the
        //  particles that left the mesh's bounding box; p = p(rho) of the
        //  fluid particles is left to its first reader (pressureStale_)
        void endStep();

        //- Reorder the fluid particles by neighbour-search cell
        void reorderStorage();

        //- Permute the fluid part of every per-particle field;
        //  derived clouds add their own fields
        virtual void reorderFluid(const labelList& newToOld);

        //- Keep the fluid particles flagged, in order (removal)
        virtual void compactFluid(const boolList& keep);

        //- Pair interactions: set dudt_, drhodt_ (and derived rates).
        //  Runs inside the evaluation's parallel region, on every thread
        //  of the team: share the loops with orphaned
        //  "#pragma omp for schedule(dynamic, sphChunk)", never a nested
        //  "#pragma omp parallel"; team-wide values with a teamReduction
        //  (sphOpenMP.H); countEvaluations is safe on every thread
        virtual void computeRates() = 0;

        //- The copies of storeOldState inside its parallel region (every
        //  thread calls it; orphaned "#pragma omp for schedule(static)
        //  nowait" loops: each particle on the thread that the step's
        //  element-wise loops give it); derived clouds add theirs, sized
        //  before the region (in their storeOldState)
        virtual void storeOldFields();

        //- The updates of advanceFields inside its parallel region (as
        //  storeOldFields): the fluid's u and rho, the walls' rho where
        //  the wall boundary evolves it; derived clouds replace or extend
        //  them.  The loops over the same range share their particles the
        //  same way (schedule(static)): a particle's updates in program
        //  order on one thread, without barriers between the loops
        virtual void advanceFieldsShared(const scalar dt, const bool fromOld);

        //- Every per-particle field (state, rates, work fields), for the
        //  parallel exchanges; derived clouds add theirs
        virtual void particleFields(particleFieldRefs& f);

        //- The rate fields of an evaluation (sphCloudRates.C); derived
        //  clouds add theirs
        virtual void rateFields(rateFieldRefs& f);


        // Particle shifting (sphCloudShifting.C)

            //- Shift the fluid particles once, at the end of a step of
            //  length dt (nothing for particleShifting none)
            void shiftParticles(const scalar dt);

            //- Correct the fields of the owned fluid particles to their
            //  shifted positions x + dr (before they move; V: the volume of
            //  every particle, walls included).  sphCloud: first-order
            //  Taylor of u and rho.
            virtual void correctShiftedFields
            (
                const vectorField& dr,
                const scalarField& V
            );

            //- The increments dr_a . grad(phi)_a, grad phi from the fluid
            //  neighbours' differences, of the first n fluid particles
            tmp<scalarField> shiftIncrements
            (
                const UList<scalar>& phi,
                const vectorField& dr,
                const scalarField& V,
                const label n
            ) const;
            tmp<vectorField> shiftIncrements
            (
                const UList<vector>& phi,
                const vectorField& dr,
                const scalarField& V,
                const label n
            ) const;


        // Parallel runs (sphCloudParallel.C)

            //- Fluid particles owned by this processor (nFluid_ outside an
            //  evaluation; without the halo inside it)
            label nOwnedFluid() const noexcept
            {
                return nFluid_ - nHalo_;
            }

            //- The processor whose slab holds coordinate c
            label slabOwner(const scalar c) const;

            //- New slab cuts with equal fluid particle counts
            void balanceSlabs();

            //- Send the fluid particles outside this processor's slab to
            //  their owner, receive this slab's
            void migrateParticles();

            //- Copy the fluid particles within haloWidth_ of the other
            //  slabs to those processors (inserted as fluid before walls)
            void insertHalo();

            //- Remove the halo particles again
            void removeHalo();

            //- Combine the column tops of every processor (seeding):
            //  the largest value of each key
            static void combineColumnTops
            (
                HashTable<scalar, labelVector, Hash<labelVector>>& tops
            );

            //- Make the particle ids of a parallel seeding global
            void makeGlobalIds();


        // Robustness (sphCloudChecks.C)

            //- Classify the mesh's bounding-box sides (closed by walls?)
            void classifyBoundary();

            //- The failed check of fluid particle i, or nullptr.  One call
            //  per particle and step (OpenMP): keep it cheap.  A derived
            //  cloud adds the checks of its own fields.
            virtual const char* particleFault(const label i) const;

            //- Check the fluid particles after a step (and at write times,
            //  in a closed mesh, that each is inside a cell).  On failure
            //  restore the state at the start of the step, set failure_ and
            //  return false.
            bool checkState();

            //- Restore the state kept by storeOldState (failed step)
            virtual void restoreOldState();

            //- Terms of the acceleration of fluid particle a at the current
            //  state, for the diagnosis (empty: not available)
            virtual void accelerationTerms
            (
                const label a,
                wordList& names,
                List<vector>& terms
            ) const;

            //- Diagnosis lines of fluid particle i (derived clouds add
            //  their fields)
            virtual string describeParticle(const label i) const;

            //- Diagnosis lines: the acceleration terms of fluid particle i
            //  at the current state (rebuilds the neighbour search)
            string describeAccelerationTerms(const label i);


        // Restart (sphCloudIO.C)

            //- Read the state of the start time if written; false if none
            bool readState();

            //- The folder of the state of the current time
            fileName stateDir() const;

            //- Write the per-particle fields into folder dir (the
            //  temporary state folder of the current time) and add the
            //  scalars to state; derived clouds add theirs
            virtual void writeStateFields
            (
                const fileName& dir,
                dictionary& state
            ) const;

            //- Write the rate fields into folder dir when the time scheme
            //  carries them and they are valid, and name the scheme in
            //  state (sphCloudRates.C)
            void writeCarriedRates
            (
                const fileName& dir,
                dictionary& state
            ) const;

            //- Write one per-particle field of the state into folder dir
            //  (OpenFOAM IOField file, binary)
            template<class Type>
            void writeStateField
            (
                const fileName& dir,
                const word& fieldName,
                const UList<Type>& values
            ) const;

            //- Read a per-particle field of the start time's state
            template<class Type>
            void readStateField(const word& fieldName, List<Type>& values)
                const;

        //- Fill the field table that every particle writer gets
        virtual void collectOutputFields(particleWriter::fields& f) const;


public:

    //- Runtime type information
    TypeName("sphCloud");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphCloud,
            dictionary,
            (
                const word& cloudName,
                const fvMesh& mesh,
                const dictionary& dict
            ),
            (cloudName, mesh, dict)
        );


    // Constructors

        sphCloud
        (
            const word& cloudName,
            const fvMesh& mesh,
            const dictionary& dict
        );


    // Selectors

        //- Select by the "cloudType" keyword of dict
        static autoPtr<sphCloud> New
        (
            const word& cloudName,
            const fvMesh& mesh,
            const dictionary& dict
        );


    //- Destructor: the thread count back to OMP_NUM_THREADS
    virtual ~sphCloud();


    // Member Functions

        // Access

            const fvMesh& mesh() const noexcept { return mesh_; }
            const dictionary& dict() const noexcept { return dict_; }
            scalar dp() const noexcept { return dp_; }
            scalar h() const noexcept { return h_; }
            label nDim() const noexcept { return nDim_; }
            const vector& g() const noexcept { return g_; }
            label nFluid() const noexcept { return nFluid_; }
            label nWall() const noexcept { return x_.size() - nFluid_; }
            label nRemoved() const noexcept { return nRemoved_; }
            virtual label nParcels() const { return nFluid_; }

            //- Volume DeltaV of fluid particle i (m/rho; per unit
            //  thickness in 2D, as dp^nDim)
            virtual scalar particleVolume(const label i) const
            {
                return m_[i]/rho_[i];
            }

            const kernel& kern() const { return *kernel_; }
            const equationOfState& eos() const { return *eos_; }
            const cellLinkedList& search() const noexcept { return search_; }
            label ompMinParticles() const noexcept { return ompMinParticles_; }
            const adaptiveThreads& threads() const noexcept { return threads_; }

            const pointField& x() const noexcept { return x_; }
            const vectorField& u() const noexcept { return u_; }
            const scalarField& rho() const noexcept { return rho_; }
            //- p(rho) of the current state (between steps computed at the
            //  first call after a step: call it outside parallel regions)
            const scalarField& p() const
            {
                if (pressureStale_) updateStalePressure();
                return p_;
            }
            const scalarField& m() const noexcept { return m_; }
            const vectorField& dudt() const noexcept { return dudt_; }
            const scalarField& drhodt() const noexcept { return drhodt_; }
            const labelList& id() const noexcept { return id_; }

            //- Writable access for the wall boundary models
            scalarField& pRef()
            {
                if (pressureStale_) updateStalePressure();
                return p_;
            }
            scalarField& rhoRef() noexcept { return rho_; }
            vectorField& uWallRef() noexcept { return uWall_; }
            const vectorField& uWall() const noexcept { return uWall_; }

            //- Total fluid mass
            scalar totalMass() const;

            //- Largest fluid speed
            scalar maxSpeed() const;

            //- The per-particle fields every particle writer gets, by the
            //  names they are written under (U, rho, p, mass, id and the
            //  derived cloud's, e.g. alpha.sediment); read-only views of
            //  the cloud's storage, fluid particles first
            particleWriter::fields outputFields() const;


        // Evolution (used by the time schemes)

            //- The candidates b < bEnd of particle a within the support,
            //  with r_ab = x_a - x_b, r^2 and the kernel gradient factor F
            //  (gradient) or the kernel value W in p.f: the pair loops that
            //  need only the kernel (one kernel call per particle)
            inline void gatherKernelPairs
            (
                const label a,
                const label bEnd,
                const bool gradient,
                kernelPairs& p
            ) const;

            //- This thread's scratch space for the pair loops (sized for
            //  the threads of the evaluation's parallel region)
            kernelPairs& kernelScratch() const
            {
                return kernelScratch_[threadNo()];
            }

            //- body(i) for i in [0, n), shared out by the threads of the
            //  team like "#pragma omp for nowait" (no barrier at the end;
            //  two such loops need a barrier between them): each thread
            //  first on the range that schedule(static) gives it, then on
            //  the rest of the others' (ownedSchedule, sphOpenMP.H)
            template<class Body>
            void forOwnedChunks
            (
                const label n,
                const label chunk,
                const Body& body
            ) const
            {
                owned_.forChunks(n, chunk, body);
            }

            //- Fluid pressure from the equation of state (work-shared
            //  inside a parallel region)
            void updatePressure();

            //- The end-of-step pressure, at its first reader (outside
            //  parallel regions; its own region)
            void updateStalePressure() const;

            //- Neighbour search, pressure, wall state and pair rates
            void updateRates();

            //- Keep the state at the start of the step
            virtual void storeOldState();

            //- value = (old or current) + dt*rate, for all but positions
            virtual void advanceFields(const scalar dt, const bool fromOld);

            //- x = (x0 or x) + dt*u, or dt*(u + u0)/2 with meanVelocity
            void advancePositions
            (
                const scalar dt,
                const bool fromOld,
                const bool meanVelocity
            );


        // Rates carried between steps (sphCloudRates.C): schemes that
        // reuse an evaluation (leapfrog, Verlet)

            //- True if the rate fields hold what the scheme left for the
            //  next step (see ratesValid_)
            bool ratesValid() const noexcept
            {
                return ratesValid_;
            }

            //- Keep a copy of the rates (not the coefficients)
            void keepRates();

            //- rate = wNew*rate + wKept*kept, for every rate; the kept
            //  copy becomes the rate before the blend (the evaluation's)
            void blendRates(const scalar wNew, const scalar wKept);

            //- Swap the rates and their kept copy (after blendRates: back
            //  to the evaluation's rates)
            void swapKeptRates();

            //- Steps taken (the reordering cycle; written in the state)
            label nSteps() const noexcept
            {
                return nSteps_;
            }

            //- Restart: read the rates of the start time's state if it
            //  carries them for this cloud's time scheme (called by New
            //  once the cloud is built); true if read
            bool readCarriedRates();



        // Solver interface

            //- The stable time step, at most maxDeltaT
            virtual scalar deltaT(const scalar maxDeltaT);

            //- The terms the scene evaluates, e.g. (pressure
            //  viscosity(Morris) drag(WenYu)); the solver prints them
            virtual wordList activeTerms() const = 0;

            //- Particle evaluations of each term since the start, by the
            //  names of activeTerms: a term the scene does not name has
            //  none (its loop never ran)
            const HashTable<double>& termEvaluations() const noexcept
            {
                return termEvaluations_;
            }

            //- Which limit set the last time step
            const word& deltaTLimiter() const noexcept
            {
                return deltaTLimiter_;
            }

            //- Advance one step of size dt
            void evolve(const scalar dt);

            //- Write the particles for the current time in every format
            //  of writeFormats
            void writeParticles();

            //- Progress line when due (or always with force)
            void report(const bool force = false);

            //- Throughput summary at the end of a run
            void summary() const;

            //- Parallel run: distribute the particles to their slabs
            //  (once, before the first step; the derived cloud's set-up
            //  used the mesh cells of its processor)
            void distribute();

            //- Total fluid particles over all processors
            label nFluidGlobal() const;


        // Robustness and restart (sphCloudChecks.C, sphCloudIO.C)

            //- True if the cloud continues a written state
            bool restarted() const noexcept
            {
                return !restartState_.empty();
            }

            //- True while the cloud holds the state seeded from the start
            //  time's fields (not restarted, no step done)
            bool seededState() const noexcept
            {
                return !restarted() && nSteps_ == 0;
            }

            //- Diagnosis of the failed check (empty: none failed)
            const string& failure() const noexcept
            {
                return failure_;
            }

            //- Smallest acceptable stable step [s]
            scalar minDeltaT() const noexcept
            {
                return minDeltaT_;
            }

            //- Check the stable step dt against minDeltaT (sets failure())
            bool checkDeltaT(const scalar dt);

            //- Write the state needed to continue exactly to
            //  <time>/uniform/sphState/<cloudName>/: written to a temporary
            //  folder and renamed, so that it is complete or absent
            void writeState() const;

            //- On restart, once: give runTime the exact time value, index
            //  and write schedule of the state (a run continued from a
            //  signal-written time keeps the original write times)
            void restoreTimeState(Time& runTime);
};


// * * * * * * * * * * * * Inline Member Functions * * * * * * * * * * * * //

inline void sphCloud::gatherKernelPairs
(
    const label a,
    const label bEnd,
    const bool gradient,
    kernelPairs& p
) const
{
    const labelList& start = search_.neighbourStart();
    const labelList& nbr = search_.neighbours();
    const scalar r2Max = sqr(search_.radius());
    const point& xa = x_[a];

    // Room for every candidate, filled with those within the support
    const label nCandidates = start[a + 1] - start[a];
    p.b.setSize(nCandidates);
    p.rab.setSize(nCandidates);
    p.r2.setSize(nCandidates);
    p.f.setSize(nCandidates);
    label* bs = p.b.data();
    vector* rabs = p.rab.data();
    scalar* r2s = p.r2.data();

    label n = 0;
    for (label k = start[a]; k < start[a + 1]; ++k)
    {
        const label b = nbr[k];
        if (b >= bEnd) continue;
        const vector rab = xa - x_[b];
        const scalar r2 = magSqr(rab);
        if (r2 < r2Max)
        {
            bs[n] = b;
            rabs[n] = rab;
            r2s[n] = r2;
            ++n;
        }
    }
    p.b.setSize(n);
    p.rab.setSize(n);
    p.r2.setSize(n);
    p.f.setSize(n);
    if (gradient)
    {
        kernel_->gradientFactors(n, r2s, p.f.data());
    }
    else
    {
        kernel_->values(n, r2s, p.f.data());
    }
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

//- One step of the solver loop: choose the stable step (at most
//  maxDeltaT), advance OpenFOAM's Time and the cloud, write the particles,
//  the restart state and the registered objects at write times, report
//  progress.  A failed blow-up check stops the run (stopOnFailure); a
//  caught SIGINT/SIGTERM (stopSignals) writes the current time and ends it.
//  Used by sphSedimentFoam and by the tests, so both run the same loop.
void solveStep(Time& runTime, sphCloud& cloud, const scalar maxDeltaT);

//- Write the cloud's last good state (the current one, after a failed
//  check restored it) as a time folder and stop with FatalError carrying
//  the diagnosis (sphCloudChecks.C).  The seeded initial state is not
//  written again: its time folder holds the fields it was seeded from.
void stopOnFailure(Time& runTime, sphCloud& cloud);

//- Permute the first newToOld.size() entries: list[i] = old[newToOld[i]]
template<class Type>
void permuteFirst(List<Type>& list, const labelList& newToOld);

//- Drop entry i < keep.size() where keep[i] is false; keep all the rest
template<class Type>
void compactFirst(List<Type>& list, const boolList& keep);


} // End namespace SPH
} // End namespace Foam

#ifdef NoRepository
    #include "sphCloudTemplates.C"
#endif

#endif
