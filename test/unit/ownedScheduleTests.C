/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    ownedSchedule (sphOpenMP.H), the work sharing of the evaluation's fluid
    loops: every index of a loop is done exactly once, by loops that follow
    each other on the same object with a barrier between them (the reset
    without a barrier of its own), on a team of 2 and serially; a thread
    first does the range schedule(static) gives it, from the front, and a
    thread that is held up inside the loop loses only the back of its range
    to the other (stealing); one that starts the loop late, all of it.

\*---------------------------------------------------------------------------*/

#include "catch.hpp"
#include "sphOpenMP.H"
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#ifdef _OPENMP
    #include <omp.h>
#endif

using namespace Foam;
using namespace Foam::SPH;

namespace
{

//- The range schedule(static) gives thread t of nT over n
void staticRange(label n, label nT, label t, label& begin, label& end)
{
    const label q = n/nT;
    const label r = n % nT;
    begin = t*q + (t < r ? t : r);
    end = begin + q + (t < r ? 1 : 0);
}

} // End anonymous namespace


TEST_CASE("ownedSchedule does every index once", "[openmp][ownedSchedule]")
{
    ownedSchedule schedule;
    schedule.setThreads(2);

    for (const label n : {0, 1, 31, 32, 33, 1000, 4097})
    {
        for (const label chunk : {1, 32, 256})
        {
            std::vector<std::atomic<int>> visits(n);
            for (auto& v : visits) v = 0;
            std::vector<int> byThread(n, -1);

            // Three loops in a row on the same object, a barrier between
            #pragma omp parallel num_threads(2)
            {
                for (int loop = 0; loop < 3; ++loop)
                {
                    schedule.forChunks
                    (
                        n,
                        chunk,
                        [&](const label i)
                        {
                            ++visits[i];
                            if (loop == 0) byThread[i] = threadNo();
                        }
                    );
                    teamBarrier();
                }
            }

            label wrong = 0;
            for (label i = 0; i < n; ++i)
            {
                if (visits[i] != 3) ++wrong;
            }
            INFO("n " << n << ", chunk " << chunk);
            CHECK(wrong == 0);
        }
    }

    // Serially (outside a region): in order, once each
    std::vector<label> order;
    schedule.forChunks(100, 32, [&](const label i) { order.push_back(i); });
    REQUIRE(order.size() == 100);
    bool ascending = true;
    for (label i = 0; i < 100; ++i) ascending = ascending && order[i] == i;
    CHECK(ascending);
}


TEST_CASE
(
    "ownedSchedule keeps each thread on its static range and steals from"
    " the back of a held-up thread's range",
    "[openmp][ownedSchedule]"
)
{
    ownedSchedule schedule;
    schedule.setThreads(2);
    const label n = 4096;
    const label chunk = 32;
    std::vector<int> byThread(n, -1);
    int teamSize = 1;

    #pragma omp parallel num_threads(2)
    {
        #pragma omp master
        teamSize = nTeamThreads();
        schedule.forChunks
        (
            n,
            chunk,
            [&](const label i)
            {
                // Thread 1 is held up 300 ms in its first chunk (as if
                // the operating system descheduled it); thread 0 waits
                // 50 ms at its first index, so that thread 1 has started
                // its range before thread 0 looks for work in it
                static std::atomic<bool> slept0(false), slept1(false);
                std::atomic<bool>& slept = threadNo() == 0 ? slept0 : slept1;
                if (!slept.exchange(true))
                {
                    std::this_thread::sleep_for
                    (
                        std::chrono::milliseconds(threadNo() == 0 ? 50 : 300)
                    );
                }
                byThread[i] = threadNo();
            }
        );
    }

    if (teamSize < 2)
    {
        WARN("the team got one thread: stealing not tested");
        return;
    }

    label begin1, end1;
    staticRange(n, 2, 1, begin1, end1);

    // Every index done
    label undone = 0;
    for (label i = 0; i < n; ++i) if (byThread[i] < 0) ++undone;
    REQUIRE(undone == 0);

    // Thread 0 did its whole static range
    label begin0, end0;
    staticRange(n, 2, 0, begin0, end0);
    label notOwn0 = 0;
    for (label i = begin0; i < end0; ++i) if (byThread[i] != 0) ++notOwn0;
    CHECK(notOwn0 == 0);

    // Thread 1's range: its own part is a front block, the stolen part
    // the back block (one switch from 1 to 0 at most), and most of it was
    // stolen while thread 1 slept
    label switches = 0;
    label stolen = 0;
    for (label i = begin1; i < end1; ++i)
    {
        if (byThread[i] == 0) ++stolen;
        if (i > begin1 && byThread[i] != byThread[i - 1]) ++switches;
    }
    CHECK(byThread[begin1] == 1);
    CHECK(switches <= 1);
    CHECK(stolen > (end1 - begin1)/2);
}


TEST_CASE
(
    "ownedSchedule gives the whole range of a thread that starts the loop"
    " late to the others",
    "[openmp][ownedSchedule]"
)
{
    ownedSchedule schedule;
    schedule.setThreads(2);
    const label n = 4096;
    const label chunk = 32;
    std::vector<int> byThread(n, -1);
    std::vector<std::atomic<int>> visits(n);
    for (auto& v : visits) v = 0;
    int teamSize = 1;

    #pragma omp parallel num_threads(2)
    {
        #pragma omp master
        teamSize = nTeamThreads();

        // A first loop on the object (the second starts from a used-up
        // cursor of the previous loop, as in the solver)
        schedule.forChunks(n, chunk, [&](const label i) { ++visits[i]; });
        teamBarrier();

        // Thread 1 is held up 300 ms before the second loop (late out of
        // the barrier, or descheduled): its range must not wait for it
        if (threadNo() == 1)
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(300));
        }
        schedule.forChunks
        (
            n,
            chunk,
            [&](const label i)
            {
                ++visits[i];
                byThread[i] = threadNo();
            }
        );
    }

    label wrong = 0;
    for (label i = 0; i < n; ++i) if (visits[i] != 2) ++wrong;
    REQUIRE(wrong == 0);

    if (teamSize < 2)
    {
        WARN("the team got one thread: stealing not tested");
        return;
    }

    // Thread 0 did its own range and all of thread 1's
    label notByThread0 = 0;
    for (label i = 0; i < n; ++i) if (byThread[i] != 0) ++notByThread0;
    CHECK(notByThread0 == 0);
}


// ************************************************************************* //
