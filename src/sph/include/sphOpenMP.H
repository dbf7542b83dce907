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
