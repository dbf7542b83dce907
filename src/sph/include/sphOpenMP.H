/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    The OpenMP vocabulary of the evaluation: thread queries that also
    compile without OpenMP, the work-sharing chunk, and the reductions of a
    team (a parallel region's threads) that work inside orphaned
    work-sharing code.

    One parallel region per evaluation (sphCloud::updateRates): the
    functions it calls (the neighbour search, the wall boundary, the
    derived cloud's computeRates) run on every thread of the team and share
    their loops with orphaned work-sharing
        #pragma omp for schedule(dynamic, sphChunk) [nowait]
    never with a nested "#pragma omp parallel" (nested regions are
    inactive: each thread would run the whole loop).  Outside a parallel
    region the same code runs serially (a team of one).

    A team-wide value (largest acceleration, a count) is reduced with a
    teamReduction: each thread gives its part, one barrier, every thread
    gets the result.  The reductions used (max, integer sums) are exact, so
    the results do not depend on the thread count.

SourceFiles
    sphOpenMP.C

\*---------------------------------------------------------------------------*/

#ifndef sphOpenMP_H
#define sphOpenMP_H

#include "scalar.H"
#include "label.H"
#include "List.H"

namespace Foam
{
namespace SPH
{

//- Iterations per work-sharing chunk of the particle loops: small enough
//  that a thread descheduled by the operating system (a busy machine)
//  holds back little work, large enough that taking a chunk costs nothing
static const label sphChunk = 32;

// The thread queries are compiled once, with OpenMP, in sphOpenMP.C (a
// translation unit without OpenMP that includes this header sees the same
// functions)

//- True inside an active parallel region
bool inParallel();

//- This thread's number in its team (0 outside a parallel region)
label threadNo();

//- Threads of the current team (1 outside a parallel region)
label nTeamThreads();

//- Threads a parallel region gets (OMP_NUM_THREADS)
label maxThreads();

//- Set the threads the next parallel regions get (outside a parallel
//  region; adaptiveThreads)
void setMaxThreads(const label n);

//- A barrier of the current team (nothing outside a parallel region)
void teamBarrier();


//- Per-thread CPU time of the phases of a step: the load balance of the
//  threads and the work each does, measured whatever the machine's load
//  (a descheduled thread adds no CPU time).  Off unless the environment
//  sets SPH_THREAD_PROFILE=1 (then use OMP_WAIT_POLICY=passive, the
//  default of sphSedimentFoam, so that a waiting thread sleeps and adds no
//  CPU time either); off, every call is one test of a flag.
//
//  Every thread of a team calls enter() at the start of a parallel region
//  and mark(phase) after each barrier that ends a phase: the thread's CPU
//  time since its previous mark goes to that phase.  Thread 0 (the master,
//  also outside regions) books the time between regions to "serial" at
//  enter() and gives each phase its wall time too.  sphCloud::summary
//  prints the table (report).
namespace threadProfile
{
    enum phase
    {
        serial, storeOld, advanceFields, advancePositions, keepRates,
        pressure, search, walls, volumes, eddyViscosity, rates,
        acceleration, blendRates, checkState, endStep, nPhases
    };

    //- SPH_THREAD_PROFILE=1 in the environment
    extern const bool on;

    void enterImpl();
    void markImpl(const phase p);

    //- Start of a parallel region (every thread of the team)
    inline void enter()
    {
        if (on) enterImpl();
    }

    //- End of a phase (every thread of the team, after its barrier; or
    //  the master outside a region)
    inline void mark(const phase p)
    {
        if (on) markImpl(p);
    }

    //- The table of phases: calls, wall time, each thread's CPU time,
    //  their sum and max/mean (the load imbalance)
    void report();
}


//- A reduction over the threads of a team, called by every thread of the
//  team (or serially), with one barrier.  The object must be shared by the
//  team (a member of the cloud, not a local of the function the threads
//  run) and sized with setThreads before the region.  Each thread writes
//  its part into its own slot; after the barrier every thread folds the
//  slots in thread order.  Two sets of slots are used in turn, so that a
//  thread that runs ahead into the next reduction does not overwrite a slot
//  another thread is still reading.
template<class Type>
class teamReduction
{
    //- Two sets of one slot per thread
    List<Type> slots_[2];

    //- The set each thread uses next
    List<label> next_;

public:

    teamReduction()
    {
        setThreads(maxThreads());
    }

    //- Size for n threads and start every thread on the first set
    //  (outside a parallel region, before each region that reduces: a
    //  thread left out of a smaller team must not resume on the other
    //  set than the rest when the count changed, adaptiveThreads)
    void setThreads(const label n)
    {
        if (next_.size() < n)
        {
            slots_[0].setSize(n);
            slots_[1].setSize(n);
            next_.setSize(n);
        }
        next_ = 0;
    }

    //- The team's fold of every thread's part with op (associative and
    //  commutative in exact arithmetic: max, min, integer sums)
    template<class Op>
    Type reduce(const Type& part, const Op& op)
    {
        const label n = nTeamThreads();
        if (n == 1)
        {
            return part;
        }
        const label t = threadNo();
        const label set = next_[t];
        next_[t] = 1 - set;
        slots_[set][t] = part;
        teamBarrier();
        Type result = slots_[set][0];
        for (label i = 1; i < n; ++i)
        {
            result = op(result, slots_[set][i]);
        }
        return result;
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
