// The adaptive thread count (adaptiveThreads.H): the decision logic fed with
// synthetic step times (it keeps the faster count, probes the other one
// back, does not alternate between counts of the same speed, follows a
// change of load), and a dam break whose thread count changes during the
// run gives the 1-thread run's results bit for bit.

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
        // The first window (8 steps) and the first probe (8 steps) after
        // one unmeasured step each: on 1 thread from step 18 on
        CHECK(used[nSteps - 1] == 1);
        CHECK(threads.nChanges() == 1);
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
        CHECK(used[nSteps - 1] == 2);
        CHECK(threads.nChanges() == 0);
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
    CHECK(threads.nChanges() == 2);
}


TEST_CASE("adaptive threads abandon a probe of a count that stalls", "[threads]")
{
    // 1 thread 10 times slower: each probe stops after a quarter of its
    // window (2 steps) and the unmeasured first step
    SPH::adaptiveThreads threads(2, SPH::adaptiveThreads::modeType::adaptive, testSettings());
    drive(threads, 4000, [](label n, label){ return n == 1 ? 10*idle2 : idle2; });
    INFO("steps at 1 thread " << threads.stepsAt(1) << ", probes " << threads.nProbes());
    CHECK(threads.nProbes() > 5);
    CHECK(threads.stepsAt(1) <= 3*threads.nProbes());
    CHECK(threads.nChanges() == 0);
}


TEST_CASE("adaptive threads find the fastest of several counts", "[threads]")
{
    // 4 threads, one of the cores taken: 3 is the fastest count
    const scalar cost[] = {4.0e-3, 2.2e-3, 1.6e-3, 2.0e-3};
    SPH::adaptiveThreads threads(4, SPH::adaptiveThreads::modeType::adaptive, testSettings());
    const labelList used = drive(threads, 4000, [&](label n, label){ return cost[n - 1]; });
    CHECK(used[3999] == 3);
    CHECK(threads.nChanges() == 1);
    // Both neighbours probed from 3
    CHECK(runsAt(used, 2, 2000, 4000));
    CHECK(runsAt(used, 4, 2000, 4000));
    CHECK(!runsAt(used, 1, 0, 4000));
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
