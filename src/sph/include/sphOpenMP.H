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
//  reduction or the end of a phase).  Each cursor carries the number of
//  the loop it belongs to (its epoch: every thread of a team counts the
//  loops it calls, the same sequence on every thread, from setThreads):
//  a thread that finds another's cursor still at the previous loop knows
//  that its owner has not started this loop yet (late out of the barrier,
//  or descheduled) and takes that whole range from the back, starting the
//  cursor for the owner; the owner then finds its cursor started and only
//  takes what is left from the front.  So a thread held up before a loop
//  holds back nothing, one held up inside it at most its chunk.
//- False if the environment sets SPH_OWNED_SCHEDULE=0: ownedSchedule then
//  shares its loops as schedule(dynamic, sphChunk), for comparisons
extern const bool ownedScheduleOn;

class ownedSchedule
{
    //- Atomics between two threads' cursors (128 bytes: never one line);
    //  the thread's loop count is the next slot, in the same line
    static const int stride_ = 16;

    //- Bits of a cursor's front and end (loops of up to 2^28 - 1
    //  indices; longer ones are split as schedule(static)) and of its
    //  epoch (the loop count modulo 256: two threads are never more than
    //  one loop apart on one object)
    static const int indexBits_ = 28;
    static const std::uint64_t indexMask_ = (std::uint64_t(1) << 28) - 1;
    static const std::uint64_t epochMask_ = 255;

    //- One cursor per thread: its range's next front, end and epoch; and
    //  (the next slot) the thread's own count of loops.  After them (slot
    //  nCursors_*stride_) the shared next index and epoch of
    //  SPH_OWNED_SCHEDULE=0's dynamic chunks
    std::unique_ptr<std::atomic<std::uint64_t>[]> cursors_;

    //- Threads the cursors are allocated for
    label nCursors_;

    static std::uint64_t pack
    (
        const std::uint64_t epoch,
        const label front,
        const label end
    )
    {
        return
            (epoch << (2*indexBits_))
          | (std::uint64_t(end) << indexBits_)
          | std::uint64_t(front);
    }
    static label frontOf(const std::uint64_t c)
    {
        return label(c & indexMask_);
    }
    static label endOf(const std::uint64_t c)
    {
        return label((c >> indexBits_) & indexMask_);
    }
    static std::uint64_t epochOf(const std::uint64_t c)
    {
        return c >> (2*indexBits_);
    }

    //- The range schedule(static) gives thread t of nT over n
    static void staticRange
    (
        const label n,
        const label nT,
        const label t,
        label& begin,
        label& end
    )
    {
        const label q = n/nT;
        const label r = n % nT;
        begin = t*q + (t < r ? t : r);
        end = begin + q + (t < r ? 1 : 0);
    }

public:

    //- One thread's share of one loop over [0, n): every thread of the
    //  team makes one at the loop's start (or serially), then takes its
    //  chunks [f, e) with next until it returns false:
    //      ownedSchedule::range r(schedule, n, chunk);
    //      for (label f = 0, e = 0; r.next(f, e);)
    //          for (label i = f; i < e; ++i) { ... }
    //  The loop's body stays in the calling function (its sums in
    //  registers, not captured by a closure).
    class range
    {
        ownedSchedule& s_;
        const label n_, chunk_;
        label nT_, t_;
        std::uint64_t epoch_;

        //- serial: [0, n) once; split: the static range once (a team
        //  larger than setThreads prepared, or n beyond the cursors);
        //  owned; dynamic (SPH_OWNED_SCHEDULE=0)
        enum modes { serial, split, owned, dynamic } mode_;

        //- serial, split: the range given yet; owned: 0 while on the own
        //  range, then s while stealing from thread t + s
        label stage_;

    public:

        range(ownedSchedule& s, const label n, const label chunk)
        :
            s_(s),
            n_(n),
            chunk_(chunk),
            nT_(nTeamThreads()),
            t_(threadNo()),
            epoch_(0),
            mode_(serial),
            stage_(0)
        {
            if (nT_ == 1) return;
            if (nT_ > s_.nCursors_ || std::uint64_t(n_) > indexMask_)
            {
                mode_ = split;
                return;
            }

            // This loop's epoch: the thread's own count (relaxed: only
            // this thread writes it)
            std::atomic<std::uint64_t>& count = s_.cursors_[t_*stride_ + 1];
            epoch_ = (count.load(std::memory_order_relaxed) + 1) & epochMask_;
            count.store(epoch_, std::memory_order_relaxed);

            if (!ownedScheduleOn)
            {
                mode_ = dynamic;
                return;
            }
            mode_ = owned;

            // The own range, as schedule(static) gives it, unless another
            // thread has started it for this loop already
            label begin, end;
            staticRange(n_, nT_, t_, begin, end);
            std::atomic<std::uint64_t>& own = s_.cursors_[t_*stride_];
            std::uint64_t c = own.load(std::memory_order_acquire);
            while (epochOf(c) != epoch_)
            {
                if
                (
                    own.compare_exchange_weak
                    (
                        c, pack(epoch_, begin, end), std::memory_order_acq_rel
                    )
                )
                {
                    break;
                }
            }
        }

        //- The next chunk [f, e) of this thread; false when none is left
        bool next(label& f, label& e)
        {
            if (mode_ == serial || mode_ == split)
            {
                if (stage_) return false;
                stage_ = 1;
                if (mode_ == serial)
                {
                    f = 0;
                    e = n_;
                }
                else
                {
                    staticRange(n_, nT_, t_, f, e);
                }
                return f < e;
            }
            if (mode_ == dynamic)
            {
                // One shared next index, started by the first thread of
                // the loop (its epoch)
                std::atomic<std::uint64_t>& shared =
                    s_.cursors_[s_.nCursors_*stride_];
                std::uint64_t o = shared.load(std::memory_order_acquire);
                for (;;)
                {
                    const label i = epochOf(o) == epoch_ ? frontOf(o) : 0;
                    if (i >= n_) return false;
                    const label i2 = i + chunk_ < n_ ? i + chunk_ : n_;
                    if
                    (
                        shared.compare_exchange_weak
                        (
                            o, pack(epoch_, i2, 0), std::memory_order_acq_rel
                        )
                    )
                    {
                        f = i;
                        e = i2;
                        return true;
                    }
                }
            }

            // owned: the own range from the front
            if (stage_ == 0)
            {
                std::atomic<std::uint64_t>& own = s_.cursors_[t_*stride_];
                std::uint64_t c = own.load(std::memory_order_acquire);
                while (frontOf(c) < endOf(c))
                {
                    const label c0 = frontOf(c);
                    const label c1 =
                        c0 + chunk_ < endOf(c) ? c0 + chunk_ : endOf(c);
                    if
                    (
                        own.compare_exchange_weak
                        (
                            c, pack(epoch_, c1, endOf(c)),
                            std::memory_order_acq_rel
                        )
                    )
                    {
                        f = c0;
                        e = c1;
                        return true;
                    }
                }
                stage_ = 1;
            }

            // Then the others' ranges from the back: a range whose owner
            // has not started this loop is whole (the thief starts its
            // cursor)
            for (; stage_ < nT_; ++stage_)
            {
                const label other = (t_ + stage_) % nT_;
                label oBegin, oEnd;
                staticRange(n_, nT_, other, oBegin, oEnd);
                std::atomic<std::uint64_t>& cur = s_.cursors_[other*stride_];
                std::uint64_t o = cur.load(std::memory_order_acquire);
                for (;;)
                {
                    const bool started = epochOf(o) == epoch_;
                    const label o0 = started ? frontOf(o) : oBegin;
                    const label o1 = started ? endOf(o) : oEnd;
                    if (o0 >= o1) break;
                    const label o2 = o1 - chunk_ > o0 ? o1 - chunk_ : o0;
                    if
                    (
                        cur.compare_exchange_weak
                        (
                            o, pack(epoch_, o0, o2), std::memory_order_acq_rel
                        )
                    )
                    {
                        f = o2;
                        e = o1;
                        return true;
                    }
                }
            }
            return false;
        }
    };

    ownedSchedule()
    :
        nCursors_(0)
    {
        setThreads(maxThreads());
    }

    //- Room for teams of n threads, every cursor empty and every loop
    //  count 0 (outside a parallel region, before each region that uses
    //  the object: the threads' counts must agree)
    void setThreads(const label n)
    {
        if (nCursors_ < n)
        {
            cursors_.reset(new std::atomic<std::uint64_t>[(n + 1)*stride_]);
            nCursors_ = n;
        }
        for (label t = 0; t <= nCursors_; ++t)
        {
            cursors_[t*stride_].store(0);
            cursors_[t*stride_ + 1].store(0);
        }
    }

    //- body(i) for every i in [0, n), in chunks of chunk indices
    template<class Body>
    void forChunks(const label n, const label chunk, const Body& body)
    {
        range r(*this, n, chunk);
        for (label f = 0, e = 0; r.next(f, e);)
        {
            for (label i = f; i < e; ++i) body(i);
        }
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
