// The adaptive thread count (adaptiveThreads.H): the decision logic fed with
// synthetic step times through record() (it keeps the faster count, probes
// the other one back, does not alternate between counts of the same speed,
// follows a change of load, abandons a probe that loses within a few steps,
// backs its probes off, starts one below OMP_NUM_THREADS), and a dam break
// whose thread count changes during the run gives the 1-thread run's
// results bit for bit.

#include "catch.hpp"
#include "testCase.H"
#include "sphTestErrors.H"
#include "adaptiveThreads.H"
#include <functional>
#ifdef _OPENMP
    #include <omp.h>
#endif

using namespace Foam;
using SPHtest::checkNames;

namespace
{

//- Small windows (8 steps, no minimum time), a probe every 4 windows
SPH::adaptiveThreads::settings testSettings()
{
    SPH::adaptiveThreads::settings s;
    s.windowSteps = 8;
    s.windowTime = 0;
    s.probeInterval = 4;
    return s;
}


//- Run nSteps steps whose wall time at n threads in step i is cost(n, i);
//  the thread count of each step
labelList drive
(
    SPH::adaptiveThreads& threads,
    const label nSteps,
    const std::function<scalar(label, label)>& cost
)
{
    labelList used(nSteps);
    for (label i = 0; i < nSteps; ++i)
    {
        used[i] = threads.nThreads();
        threads.record(cost(used[i], i));
    }
    return used;
}


//- True if some step in [begin, end) ran at n threads
bool runsAt(const labelList& used, const label n, const label begin, const label end)
{
    for (label i = begin; i < end; ++i)
    {
        if (used[i] == n) return true;
    }
    return false;
}


//- The lengths of the runs of consecutive steps at n threads, in order
labelList runsOf(const labelList& used, const label n)
{
    DynamicList<label> runs;
    label length = 0;
    for (const label u : used)
    {
        if (u == n)
        {
            ++length;
        }
        else if (length)
        {
            runs.append(length);
            length = 0;
        }
    }
    if (length)
    {
        runs.append(length);
    }
    labelList result;
    result.transfer(runs);
    return result;
}


//- "9 33 65" (Catch2's INFO takes std::ostream)
std::string str(const labelList& l)
{
    std::string s;
    for (const label i : l)
    {
        s += std::to_string(i) + ' ';
    }
    return s;
}


//- The step indices where a run of steps at n threads starts
labelList startsOf(const labelList& used, const label n)
{
    DynamicList<label> starts;
    for (label i = 0; i < used.size(); ++i)
    {
        if (used[i] == n && (i == 0 || used[i - 1] != n))
        {
            starts.append(i);
        }
    }
    labelList result;
    result.transfer(starts);
    return result;
}


//- Deterministic noise in [-a, a] (a linear congruential generator)
struct noise
{
    unsigned long state = 12345;
    scalar operator()(const scalar a)
    {
        state = (1103515245*state + 12345) % 2147483648ul;
        return a*(2*scalar(state)/2147483648.0 - 1);
    }
};


//- Step times of the measured dam break (busyMachine at 40770bb: 9223
//  steps), per step [s]: 2 threads idle 16.8 s, 1 thread idle 25.0 s,
//  2 threads with a competitor 29.2 s, 1 thread with it 25.3 s
const scalar idle2 = 16.8/9223, idle1 = 25.0/9223;
const scalar busy2 = 29.2/9223, busy1 = 25.3/9223;

} // End anonymous namespace


TEST_CASE("adaptive threads keep the faster count and probe the other back", "[threads]")
{
    const label nSteps = 4000;

    SECTION("busy machine: 1 thread is faster")
    {
        SPH::adaptiveThreads threads(2, SPH::adaptiveThreads::modeType::adaptive, testSettings());
        const labelList used = drive
        (
            threads, nSteps, [](label n, label){ return n == 1 ? busy1 : busy2; }
        );
        // The run starts on 1 thread (one below the maximum); the first
        // window (8 steps) and the probe at 2 threads (8 steps: 1.15 times
        // slower, it would need 14 steps to lose abandonLoss = 2 steps)
        // after one unmeasured step each: back on 1 thread from step 18 on
        CHECK(used[0] == 1);
        CHECK(used[nSteps - 1] == 1);
        CHECK(threads.nChanges() == 0);
        CHECK(!runsAt(used, 2, 18, 18 + 4*8));
        // ... and 2 threads tried again in the second half of the run
        CHECK(runsAt(used, 2, nSteps/2, nSteps));
        // Probes back off to one in 8*4 windows of 8 steps, each 9 steps
        // long: about 3 % of the steps at 2 threads
        INFO("steps at 2 threads " << threads.stepsAt(2) << ", probes " << threads.nProbes());
        CHECK(threads.stepsAt(2) < 0.05*nSteps);
    }

    SECTION("idle machine: 2 threads are faster")
    {
        SPH::adaptiveThreads threads(2, SPH::adaptiveThreads::modeType::adaptive, testSettings());
        const labelList used = drive
        (
            threads, nSteps, [](label n, label){ return n == 1 ? idle1 : idle2; }
        );
        // On 1 thread for the first window, 2 threads from the first probe
        CHECK(used[0] == 1);
        CHECK(used[nSteps - 1] == 2);
        CHECK(threads.nChanges() == 1);
        CHECK(runsAt(used, 1, nSteps/2, nSteps));
        INFO("steps at 1 thread " << threads.stepsAt(1) << ", probes " << threads.nProbes());
        CHECK(threads.stepsAt(1) < 0.05*nSteps);
    }

    SECTION("fixed: OMP_NUM_THREADS throughout")
    {
        SPH::adaptiveThreads threads(2, SPH::adaptiveThreads::modeType::fixed, testSettings());
        const labelList used = drive
        (
            threads, nSteps, [](label n, label){ return n == 1 ? busy1 : busy2; }
        );
        CHECK(!runsAt(used, 1, 0, nSteps));
        CHECK(threads.nProbes() == 0);
        CHECK(threads.probeSteps() == 0);
    }

    SECTION("one thread: nothing to choose")
    {
        SPH::adaptiveThreads threads(1, SPH::adaptiveThreads::modeType::adaptive, testSettings());
        CHECK(!threads.active());
        drive(threads, 100, [](label, label){ return idle1; });
        CHECK(threads.nThreads() == 1);
        CHECK(threads.nProbes() == 0);
    }
}


TEST_CASE("adaptive threads do not alternate between counts of about the same speed", "[threads]")
{
    // Step times 2 % apart (the 5 % margin: no switch) with +-2 % noise on
    // each step (a window's mean of 8 steps varies by about 0.4 %)
    const label nSteps = 20000;
    noise rand;
    for (const scalar gap : {0.0, 0.02, -0.02})
    {
        SPH::adaptiveThreads threads(2, SPH::adaptiveThreads::modeType::adaptive, testSettings());
        drive
        (
            threads, nSteps,
            [&](label n, label){ return idle2*((n == 1 ? 1 + gap : 1) + rand(0.02)); }
        );
        INFO("gap " << gap << ": probes " << threads.nProbes());
        CHECK(threads.nChanges() == 0);
        CHECK(threads.nProbes() > 10);
    }
}


TEST_CASE("adaptive threads follow a change of load", "[threads]")
{
    // Idle, a competitor from step 1000 to 3000, idle again
    const label nSteps = 5000;
    SPH::adaptiveThreads threads(2, SPH::adaptiveThreads::modeType::adaptive, testSettings());
    const auto busy = [](label i){ return i >= 1000 && i < 3000; };
    const labelList used = drive
    (
        threads, nSteps,
        [&](label n, label i)
        {
            return busy(i) ? (n == 1 ? busy1 : busy2) : (n == 1 ? idle1 : idle2);
        }
    );
    CHECK(!runsAt(used, 1, 18, 50));
    CHECK(used[999] == 2);
    // 2 threads 1.74 times slower: a probe as soon as two windows cost
    // more than the rise factor (1.25) times the one 2 threads were chosen
    // on (the window under way, the next one), then 1 skipped step and the
    // probe's window: on 1 thread within 3 windows and 2 skipped steps,
    // until the next probe, 4 windows later
    const label switched = 1000 + 3*8 + 2;
    CHECK(used[switched] == 1);
    CHECK(!runsAt(used, 2, switched, switched + 3*8));
    CHECK(used[2999] == 1);
    // Idle again: 1 thread is not slower than before (its own core), the
    // periodic probe finds 2 threads faster: within the longest interval
    // (8 probeInterval windows) and a probe
    const label longest = SPH::adaptiveThreads::maxBackoff*4*8 + 2*8 + 2;
    CHECK(used[3000 + longest] == 2);
    // 1 -> 2 at the first probe (the run starts on 1 thread), 2 -> 1 with
    // the competitor, 1 -> 2 after it
    CHECK(threads.nChanges() == 3);
}


TEST_CASE("adaptive threads abandon a probe of a count that stalls", "[threads]")
{
    // 1 thread 10 times slower: the run starts on it (one below the
    // maximum), the first probe moves it to 2 threads; each later probe of
    // 1 thread stops after its unmeasured first step and abandonSteps (2)
    // measured ones (they lost 18 steps of 2 threads' time)
    SPH::adaptiveThreads threads(2, SPH::adaptiveThreads::modeType::adaptive, testSettings());
    const labelList used =
        drive(threads, 4000, [](label n, label){ return n == 1 ? 10*idle2 : idle2; });
    const labelList runs = runsOf(used, 1);
    INFO("steps at 1 thread " << threads.stepsAt(1) << ", probes " << threads.nProbes()
        << ", runs at 1 thread " << str(runs));
    CHECK(used[0] == 1);
    CHECK(threads.nChanges() == 1);
    CHECK(threads.nProbes() > 5);
    REQUIRE(runs.size() == threads.nProbes());
    CHECK(runs[0] == 1 + 8);
    for (label i = 1; i < runs.size(); ++i)
    {
        CHECK(runs[i] == 1 + SPH::adaptiveThreads::abandonSteps);
    }
}


TEST_CASE("adaptive threads abandon a slow 2-thread probe within a few steps", "[threads]")
{
    // The default windows (16 steps and 0.2 s, a probe every 10 windows)
    // and the busy machine's step times of issue 19: 2.3 ms per step on
    // 1 thread, 23 ms on 2 threads whose barriers wait for a descheduled
    // thread.  The run starts on 1 thread and every probe of 2 threads
    // ends after its unmeasured first step and abandonSteps (2) measured
    // ones: 3 steps at 2 threads per probe, the first one included (before
    // this rule: a first window of 17 steps and probes of 5)
    const label nSteps = 20000;
    const scalar t1 = 2.3e-3, t2 = 23e-3;
    SPH::adaptiveThreads threads(2, SPH::adaptiveThreads::modeType::adaptive);
    const labelList used = drive(threads, nSteps, [&](label n, label){ return n == 1 ? t1 : t2; });
    const labelList runs = runsOf(used, 2);
    INFO("runs at 2 threads " << str(runs) << ", probes " << threads.nProbes());
    CHECK(used[0] == 1);
    CHECK(used[nSteps - 1] == 1);
    CHECK(threads.nChanges() == 0);
    CHECK(threads.nProbes() >= 3);
    REQUIRE(runs.size() == threads.nProbes());
    for (const label r : runs)
    {
        CHECK(r == 1 + SPH::adaptiveThreads::abandonSteps);
    }
    CHECK(threads.probeSteps() == threads.stepsAt(2));
    CHECK(threads.probeTime() == Approx(t2*threads.stepsAt(2)).epsilon(1e-12));

    SECTION("a probe 1.3 times slower stops once it lost abandonLoss steps")
    {
        // It is behind by 0.3 t1 a step: 7 measured steps lose 2.1 t1 > 2 t1
        // (a window at 2 threads would be 67 steps)
        SPH::adaptiveThreads slower(2, SPH::adaptiveThreads::modeType::adaptive);
        const labelList u =
            drive(slower, nSteps, [&](label n, label){ return n == 1 ? t1 : 1.3*t1; });
        const labelList r = runsOf(u, 2);
        INFO("runs at 2 threads " << str(r));
        CHECK(slower.nChanges() == 0);
        REQUIRE(r.size() >= 3);
        for (const label ri : r)
        {
            CHECK(ri == 1 + 7);
        }
    }
}


TEST_CASE("adaptive threads back off a losing probe", "[threads]")
{
    // Constant step times, 2 threads 10 times slower: the windows at
    // 1 thread between two probes (each after the probe's return and its
    // unmeasured step) are 1, then probeInterval (4) windows, doubled
    // after every lost probe up to maxBackoff (8) probeInterval: 1 + 8
    // times 1, 4, 8, 16, 32, 32, ... steps
    SPH::adaptiveThreads threads(2, SPH::adaptiveThreads::modeType::adaptive, testSettings());
    const labelList used = drive(threads, 3000, [](label n, label){ return n == 1 ? idle1 : 10*idle1; });
    const labelList runs = runsOf(used, 1);
    INFO("runs at 1 thread " << str(runs));
    const label expected[] = {1, 4, 8, 16, 32, 32, 32};
    REQUIRE(runs.size() > 7);
    for (label i = 0; i < 7; ++i)
    {
        CHECK(runs[i] == 1 + 8*expected[i]);
    }
    CHECK(SPH::adaptiveThreads::maxBackoff*4 == 32);
}


TEST_CASE("adaptive threads keep a faster probe", "[threads]")
{
    // Idle machine: 2 threads 1.67 times faster; the probe's first measured
    // step (step 10: step 9 is its unmeasured first) stalls 3 times the
    // 1-thread step, within the loss the probe may have (after 2 steps
    // 7.5 + 1.5 ms < (2 + 2) 2.5 ms), and its window's mean (2.25 ms) still
    // wins: the probe is kept from its window's end (step 17) on
    const auto cost = [](label n, label i)
    {
        return n == 1 ? 2.5e-3 : (i == 10 ? 7.5e-3 : 1.5e-3);
    };
    SPH::adaptiveThreads threads(2, SPH::adaptiveThreads::modeType::adaptive, testSettings());
    const labelList used = drive(threads, 2000, cost);
    CHECK(!runsAt(used, 2, 0, 9));
    CHECK(used[9] == 2);
    CHECK(threads.nChanges() == 1);
    CHECK(!runsAt(used, 1, 9, 9 + 5*8));
    CHECK(used[1999] == 2);
}


TEST_CASE("adaptive threads find the fastest of several counts", "[threads]")
{
    // 4 threads, two of the cores taken: 2 is the fastest count.  The run
    // starts on 3 (one below the maximum), probes 4 (slower), then 2
    // (faster) and stays there
    const scalar cost[] = {4.0e-3, 1.6e-3, 1.8e-3, 2.0e-3};
    SPH::adaptiveThreads threads(4, SPH::adaptiveThreads::modeType::adaptive, testSettings());
    const labelList used = drive(threads, 4000, [&](label n, label){ return cost[n - 1]; });
    CHECK(used[0] == 3);
    CHECK(used[3999] == 2);
    CHECK(threads.nChanges() == 1);
    CHECK(startsOf(used, 4).size() > 0);
    CHECK(startsOf(used, 4)[0] < startsOf(used, 2)[0]);
    // Both neighbours probed from 2
    CHECK(runsAt(used, 1, 2000, 4000));
    CHECK(runsAt(used, 3, 2000, 4000));
}


TEST_CASE("bad threads entries stop with FatalIOError", "[threads][input]")
{
    SPHtest::testCase tc("tutorials/water/damBreak", "threadsInput");
    checkNames
    (
        tc.cloudError([](dictionary& d){ d.set("threads", "sometimes"); }),
        {"sometimes", "fixed", "adaptive"}
    );
    checkNames
    (
        tc.cloudError([](dictionary& d)
        {
            d.set("threads", dictionary(IStringStream("type adaptive; windowSteps 0;")()));
        }),
        {"windowSteps", ">= 1"}
    );
    checkNames
    (
        tc.cloudError([](dictionary& d)
        {
            d.set("threads", dictionary(IStringStream("type adaptive; window 4;")()));
        }),
        {"window", "valid keywords", "probeInterval"}
    );
}


TEST_CASE("a run whose thread count changes gives the 1-thread results bitwise", "[threads][openmp][damBreak]")
{
    // The dam break at a/dp = 10 to 0.05 s (threads for any particle
    // count: ompMinParticles 0): 1 thread fixed, and 2 threads adaptive
    // with probes every 2 windows of 4 steps, so that the run changes its
    // count many times (the probes at least) whatever the machine's load
    #ifdef _OPENMP
    const int threads = omp_get_max_threads();
    struct result
    {
        pointField x;
        vectorField u;
        scalarField rho;
        label at1, at2, probes;
    };
    const auto run = [](const word& name, const word& mode)
    {
        SPHtest::testCase tc("tutorials/water/damBreak", name);
        tc.sphProperties().set("dp", 0.05715/10);
        tc.setFastThreads(mode);
        autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
        tc.run(cloud.ref(), 0.05, [](const SPH::sphCloud&){});
        const SPH::adaptiveThreads& t = cloud->threads();
        return result
        {
            cloud->x(), cloud->u(), cloud->rho(),
            t.stepsAt(1), t.nMax() > 1 ? t.stepsAt(2) : 0, t.nProbes()
        };
    };
    omp_set_num_threads(1);
    const result one = run("threadsFixed1", "fixed");
    omp_set_num_threads(2);
    const result adaptive = run("threadsAdaptive2", "adaptive");
    const int after = omp_get_max_threads();
    omp_set_num_threads(threads);

    INFO("adaptive run: " << adaptive.at2 << " steps at 2 threads, "
        << adaptive.at1 << " at 1, " << adaptive.probes << " probes");
    CHECK(adaptive.at1 > 0);
    CHECK(adaptive.at2 > 0);
    CHECK(adaptive.probes > 5);
    CHECK(after == 2);      // the cloud gave back the count it was made with
    CHECK(one.x == adaptive.x);
    CHECK(one.u == adaptive.u);
    CHECK(one.rho == adaptive.rho);
    #else
    WARN("built without OpenMP: nothing to compare");
    #endif
}
