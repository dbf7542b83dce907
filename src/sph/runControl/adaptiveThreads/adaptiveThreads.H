/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::adaptiveThreads

Description
    The OpenMP thread count of the time loop: chosen from the measured wall
    time of the steps (threads adaptive, the default), or OMP_NUM_THREADS
    throughout (threads fixed).

    Why: on a machine where another program runs, a thread of the team is
    descheduled now and then, and every barrier of a step waits for it;
    N threads can then be slower than fewer.  Measured at 40770bb with one
    competing single-threaded process on the 2-core machine
    (benchmarks/performance/busyMachine): the dam break tutorial took
    29.2 s on 2 threads and 25.3 s on 1.  No load average says in advance
    what a thread count costs; the steps' times do.

    How (record, called once per step with the step's wall time):
    - the steps are measured in windows of at least windowSteps steps and
      windowTime wall seconds; a window's cost is its mean time per step
      (its total over its steps: the stalls of a descheduled thread are
      intermittent, and a median over the steps would hide them, while the
      mean is what adds up to the run's wall time; a window spans several
      of the operating system's time slices);
    - the count starts one below N = OMP_NUM_THREADS (1 of 2 threads) and
      the first probe goes up to N: a count whose barriers wait for a
      descheduled thread is then tried for a few steps (the abandonment
      below) instead of being the first window's count, a window before
      any comparison; on an idle machine the start costs one window at
      1/S of its speed (S: the speed-up of N over N - 1 threads);
    - after the first window, then after every probeInterval windows at the
      chosen count c, and at once when two windows in a row cost more
      than riseFactor (1.25) times the window c was chosen on (the
      machine got busier; the second is a baseline free of steps from
      before the change), one window runs at a neighbouring count (c - 1
      or c + 1, in turn, c + 1 first, within [1, N]): a probe;
    - the probe's count is kept if its window's cost is below
      (1 - switchMargin) = 0.95 times that of the last window at c, else
      the run returns to c.  The margin is the hysteresis that stops two
      counts of the same speed from alternating (no flapping);
    - a probe that loses doubles the interval to the next one (up to
      maxBackoff (8) probeInterval): a settled choice costs little; a
      switch resets it to probeInterval;
    - a probe is abandoned as soon as, after at least abandonSteps (2)
      measured steps, it has lost more than abandonLoss (2) steps of c's
      time: its steps' total exceeds (n + 2) times the last window's mean
      at c after n steps.  So a probe costs at most about 2 of c's steps
      more than staying at c (and its unmeasured first step), whatever
      its count's stalls: 3 steps in all for a count 10 times slower, 8
      for one 1.3 times slower (a whole window before), while a probe that
      wins, or loses by less than 2 steps over its window, runs its window
      out.  A single stall of 3 times c's step among the first two is
      within the loss (tests [threads]);
    - the first step after each change of count is not measured (the
      threads' start-up).
    Each change of count is reported (Info) with the two windows' costs;
    the summary gives the steps and wall seconds at each count and the
    probes' steps, seconds and share of the steps' time.

    Measured (doc/notes/busy.md), the dam break tutorial to 0.2 s (9223
    steps) on OMP_NUM_THREADS=2 under the other users' load of the 2-core
    machine (1.1-2.0 cores busy with other processes): a probe's step at
    2 threads cost about what a 1-thread step cost then (4.2-4.7 ms
    against 3.8-4.7 ms), not ten times more; the probes were 2.3-2.6 % of
    the steps' time before this start and loss bound (216-225 steps),
    1.7-2.5 % after (112-231 steps: the load moved, and one run ran 745
    steps on 2 threads when they were faster).  Replayed with constant
    step times (9223 steps, default settings), the run's time over that
    of the better fixed count, before / after: 2 threads 10 times slower
    3.1 / 1.2 %, 40 times 13.5 / 5.1 %, 1.08 times (one competitor at
    b2d6b9b) 0.29 / 0.09 %, 1.27 times faster (idle) 1.05 / 0.34 %.

    The class only decides; the cloud applies the count between steps
    (sphCloud::evolve, omp_set_num_threads through sphOpenMP.H) and
    measures only its threaded steps (no decision while the cloud has
    fewer than ompMinParticles particles).  Results do not depend on the
    thread count (sphOpenMP.H: each particle's sums are added by one thread
    in a fixed order; the team reductions are max, min and integer sums),
    so a change between steps changes no bit of the results.  In a
    parallel (MPI) run each processor chooses for itself, from its steps
    without the time spent in exchanges.

    The limit with one competing process on 2 cores: the run's 2 threads
    and the competitor are 3 runnable threads on 2 cores; a fair scheduler
    gives each 2/3 of a core, so even a perfectly balanced 2-thread run
    takes 1.5 times its idle time, and 1 thread (a core of its own) takes
    the idle 1-thread time, S times the idle 2-thread time for a 2-thread
    speed-up S.  The best a thread count can do is min(S, 1.5) times the
    idle 2-thread time; a bound of 1.3 holds only for runs whose 2-thread
    speed-up is at most 1.3 (on 1 thread), or when the scheduler gives
    this run more than its share (a competitor at a lower priority, nice).

Usage
    constant/sphProperties:
    \verbatim
    threads         adaptive;       // fixed: OMP_NUM_THREADS throughout
    \endverbatim
    or with the measurement's settings (defaults shown):
    \verbatim
    threads
    {
        type            adaptive;
        windowSteps     16;         // steps per window, >= 1
        windowTime      0.2;        // ... and wall seconds per window, >= 0
        probeInterval   10;         // windows between probes, >= 1
    }
    \endverbatim
    A run that must measure N threads at every step (a scaling benchmark)
    sets threads fixed: adaptive runs its first window on N - 1.  The log
    names each change ("Threads 1 -> 2 (adaptive, step 202): 2 threads
    1.80 ms per step (112 steps), 1 thread 2.29 ms per step (88 steps)")
    and the solver's summary where the steps ran ("threads adaptive: steps
    at 2 threads 9107 (16.39 s), 1 thread 116 (0.27 s), 1 changes in 4
    probes (140 steps, 0.27 s: 1.6 % of the steps' time)").

SourceFiles
    adaptiveThreads.C

\*---------------------------------------------------------------------------*/

#ifndef sph_adaptiveThreads_H
#define sph_adaptiveThreads_H

#include "dictionary.H"
#include "Enum.H"
#include "labelList.H"
#include "scalarList.H"

namespace Foam
{
namespace SPH
{

class adaptiveThreads
{
public:

    // Public Data Types

        enum class modeType { fixed, adaptive };

        static const Enum<modeType> modeNames;

        //- The measurement's settings
        struct settings
        {
            label windowSteps;
            scalar windowTime;
            label probeInterval;

            settings()
            :
                windowSteps(16),
                windowTime(0.2),
                probeInterval(10)
            {}
        };


    // Public Constants

        //- A window this much costlier than the one the count was chosen
        //  on starts a probe at once
        static constexpr scalar riseFactor = 1.25;

        //- A probe wins when cheaper than (1 - switchMargin) times the
        //  current count's window
        static constexpr scalar switchMargin = 0.05;

        //- Largest interval between probes, in probeInterval
        static constexpr label maxBackoff = 8;

        //- A probe is abandoned once it has lost more than abandonLoss
        //  steps of the chosen count's time ...
        static constexpr scalar abandonLoss = 2;

        //- ... after at least abandonSteps measured steps
        static constexpr label abandonSteps = 2;


private:

    // Private Data

        //- OMP_NUM_THREADS: the largest count
        const label nMax_;

        const modeType mode_;

        const settings settings_;

        //- The count of the next step
        label nThreads_;

        //- The chosen count (nThreads_ but during a probe)
        label chosen_;

        //- True while a probe's window is measured
        bool probing_;

        //- Direction of the next probe from a count inside (1, nMax)
        label direction_;

        //- Steps not to measure (after a change of count)
        label skip_;

        //- The window being measured: total time and steps
        scalar sum_;
        label n_;

        //- The last complete window at the chosen count: mean, steps
        scalar lastMean_;
        label lastSteps_;

        //- Mean of the window the count was chosen on (0: none yet)
        scalar reference_;

        //- True after a window that cost more than riseFactor times the
        //  reference (a probe follows if the next one does too)
        bool riseSeen_;

        //- Windows at the chosen count since the last probe
        label windowsSinceProbe_;

        //- Windows between probes now
        label interval_;

        //- Steps recorded, and steps run at each count (index count - 1)
        label nRecorded_;
        labelList stepsAt_;

        //- Wall time [s] of the steps run at each count (index count - 1)
        scalarList timeAt_;

        //- Steps run during probes (their unmeasured first step included)
        //  and their wall time [s]
        label probeSteps_;
        scalar probeTime_;

        label nProbes_;
        label nChanges_;


    // Private Member Functions

        //- True once the window holds enough steps and time
        bool windowFull() const;

        void clearWindow();

        //- A window at the chosen count is complete
        void endChosenWindow();

        //- The probe is complete (or abandoned)
        void endProbe(const bool abandoned);

        //- The count a probe from chosen_ tries
        label probeCount();

        //- "1 thread" / "2 threads"
        static string threadsName(const label n);


public:

    // Constructors

        //- The decision logic alone (tests): nMax threads at most
        adaptiveThreads
        (
            const label nMax,
            const modeType mode,
            const settings& s = settings()
        );

        //- From the threads entry of dict (a word or a dictionary with
        //  type; default adaptive)
        adaptiveThreads(const label nMax, const dictionary& dict);


    // Member Functions

        //- True if the count may change (adaptive, more than one thread)
        bool active() const noexcept
        {
            return mode_ == modeType::adaptive && nMax_ > 1;
        }

        const word& mode() const { return modeNames[mode_]; }
        label nMax() const noexcept { return nMax_; }

        //- The count of the next step
        label nThreads() const noexcept { return nThreads_; }

        //- Record the wall time [s] of a step run at nThreads(); returns
        //  the count of the next step
        label record(const scalar stepTime);

        //- Steps recorded at n threads
        label stepsAt(const label n) const { return stepsAt_[n - 1]; }

        //- Wall time [s] of the steps recorded at n threads
        scalar timeAt(const label n) const { return timeAt_[n - 1]; }

        //- Steps run during probes, and their wall time [s]
        label probeSteps() const noexcept { return probeSteps_; }
        scalar probeTime() const noexcept { return probeTime_; }

        //- Wall time [s] of every recorded step
        scalar recordedTime() const;

        label nProbes() const noexcept { return nProbes_; }
        label nChanges() const noexcept { return nChanges_; }

        //- One line for the solver's summary: the mode and where the
        //  steps ran
        string summary() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
