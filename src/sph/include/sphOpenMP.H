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
    or, for the fluid loops of the evaluation, an ownedSchedule (each
    thread on the particles schedule(static) gives it, then stealing),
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
#include <atomic>
#include <cstdint>
#include <memory>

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
        pressure, search, walls, volumes, eddyViscosity, closures,
        skeletonShear, rates, acceleration, blendRates, checkState,
        endStep, nPhases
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


//- Work sharing that keeps each thread on the same particles from one loop
//  to the next, with stealing.  Thread t of a team of T owns the range
//  that "#pragma omp for schedule(static)" gives it over the same n (the
//  element-wise loops of the step use that schedule), and takes that
//  range's chunks from the front; when its range is done it takes chunks
//  from the back of the other threads' ranges.
//
//  Why: with schedule(dynamic) every chunk goes to either thread at random,
//  so the particles' data (written by one loop, read by the next) and the
//  cache lines at the chunks' edges move between the two cores' caches at
//  every loop; here each thread mostly works on the particles, and the
//  neighbours, it worked on in the previous loop (threadProfile measured
//  the same work costing 1.09x the 1-thread CPU time in the pair loop
//  and 1.5-2.9x in the element-wise loops on 2 threads with dynamic
//  schedules, doc/notes/threads2.md).  Stealing keeps what dynamic gave:
//  uneven costs per particle balance out, and a thread that the operating
//  system deschedules holds back at most the chunk it is in.  Each
//  particle is still done by one thread in one go: the results do not
//  depend on the thread count or on who took which chunk.
//
//  forChunks is called by every thread of the team (or serially), like
//  "#pragma omp for nowait": no barrier at its end.  Two loops on the same
//  object need a barrier between them (the team's loops have one: a
//  reduction or the end of a phase), because a thread resets its own
//  range at the start of a loop: after a barrier every range is used up,
//  so a thread that looks at another's range before its owner reset it
//  finds it empty (it then leaves it to the owner), never stale work.
//- False if the environment sets SPH_OWNED_SCHEDULE=0: ownedSchedule then
//  shares its loops as schedule(dynamic, sphChunk), for comparisons
extern const bool ownedScheduleOn;

class ownedSchedule
{
    //- Atomics between two threads' cursors (128 bytes: never one line)
    static const int stride_ = 16;

    //- One cursor per thread: its range's next front (low 32 bits) and
    //  end (high 32 bits)
    std::unique_ptr<std::atomic<std::uint64_t>[]> cursors_;

    //- Threads the cursors are allocated for
    label nCursors_;

    static std::uint64_t pack(const label front, const label end)
    {
        return
            (std::uint64_t(std::uint32_t(end)) << 32)
          | std::uint64_t(std::uint32_t(front));
    }
    static label frontOf(const std::uint64_t c)
    {
        return label(std::uint32_t(c));
    }
    static label endOf(const std::uint64_t c)
    {
        return label(std::uint32_t(c >> 32));
    }

public:

    ownedSchedule()
    :
        nCursors_(0)
    {
        setThreads(maxThreads());
    }

    //- Room for teams of n threads (outside a parallel region)
    void setThreads(const label n)
    {
        if (nCursors_ < n)
        {
            cursors_.reset(new std::atomic<std::uint64_t>[n*stride_]);
            for (label t = 0; t < n; ++t)
            {
                cursors_[t*stride_].store(0);
            }
            nCursors_ = n;
        }
    }

    //- body(i) for every i in [0, n), in chunks of chunk indices
    template<class Body>
    void forChunks(const label n, const label chunk, const Body& body)
    {
        const label nT = nTeamThreads();
        if (nT == 1)
        {
            for (label i = 0; i < n; ++i) body(i);
            return;
        }
        if (nT > nCursors_ || !ownedScheduleOn)
        {
            // A team larger than setThreads prepared (not in the solver),
            // or the comparison SPH_OWNED_SCHEDULE=0
            #pragma omp for schedule(dynamic, sphChunk) nowait
            for (label i = 0; i < n; ++i) body(i);
            return;
        }
        const label t = threadNo();

        // This thread's range, as schedule(static) gives it
        const label q = n/nT;
        const label r = n % nT;
        const label begin = t*q + (t < r ? t : r);
        const label end = begin + q + (t < r ? 1 : 0);

        std::atomic<std::uint64_t>& own = cursors_[t*stride_];
        own.store(pack(begin, end), std::memory_order_release);

        // The own range from the front
        std::uint64_t c = own.load(std::memory_order_acquire);
        while (frontOf(c) < endOf(c))
        {
            const label f = frontOf(c);
            const label f2 = f + chunk < endOf(c) ? f + chunk : endOf(c);
            if
            (
                own.compare_exchange_weak
                (
                    c, pack(f2, endOf(c)), std::memory_order_acq_rel
                )
            )
            {
                for (label i = f; i < f2; ++i) body(i);
                c = own.load(std::memory_order_acquire);
            }
        }

        // Then the others' ranges from the back
        for (label s = 1; s < nT; ++s)
        {
            std::atomic<std::uint64_t>& other =
                cursors_[((t + s) % nT)*stride_];
            std::uint64_t o = other.load(std::memory_order_acquire);
            while (frontOf(o) < endOf(o))
            {
                const label e = endOf(o);
                const label e2 =
                    e - chunk > frontOf(o) ? e - chunk : frontOf(o);
                if
                (
                    other.compare_exchange_weak
                    (
                        o, pack(frontOf(o), e2), std::memory_order_acq_rel
                    )
                )
                {
                    for (label i = e2; i < e; ++i) body(i);
                    o = other.load(std::memory_order_acquire);
                }
            }
        }
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
