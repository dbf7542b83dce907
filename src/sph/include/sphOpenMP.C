/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphOpenMP.H"

#include "IOstreams.H"
#include <cstdlib>
#include <cstring>
#include <time.h>

#ifdef _OPENMP
    #include <omp.h>
#endif

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::SPH::inParallel()
{
    #ifdef _OPENMP
    return omp_in_parallel();
    #else
    return false;
    #endif
}


Foam::label Foam::SPH::threadNo()
{
    #ifdef _OPENMP
    return omp_get_thread_num();
    #else
    return 0;
    #endif
}


Foam::label Foam::SPH::nTeamThreads()
{
    #ifdef _OPENMP
    return omp_get_num_threads();
    #else
    return 1;
    #endif
}


Foam::label Foam::SPH::maxThreads()
{
    #ifdef _OPENMP
    return omp_get_max_threads();
    #else
    return 1;
    #endif
}


void Foam::SPH::setMaxThreads(const label n)
{
    #ifdef _OPENMP
    omp_set_num_threads(n);
    #endif
}


void Foam::SPH::teamBarrier()
{
    #pragma omp barrier
}


// * * * * * * * * * * * * * * * Thread profile  * * * * * * * * * * * * * * //

namespace
{

using namespace Foam::SPH::threadProfile;

const int profileThreads = 64;

const char* phaseNames[nPhases] =
{
    "serial", "storeOld", "advanceFields", "advancePositions", "keepRates",
    "pressure", "search", "walls", "volumes", "eddyViscosity", "closures",
    "skeletonShear", "rates", "acceleration", "blendRates", "checkState",
    "endStep"
};

//- One thread's clock and sums, a cache line apart from the next thread's
struct alignas(64) threadRow
{
    double last = -1;
    double cpu[nPhases] = {};
};

threadRow rows[profileThreads];
double lastWall = -1;
double wallOf[nPhases] = {};
long callsOf[nPhases] = {};
int threadsSeen = 1;

double threadCpuNow()
{
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9*t.tv_nsec;
}

double wallNow()
{
    timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9*t.tv_nsec;
}

bool profileRequested()
{
    const char* v = std::getenv("SPH_THREAD_PROFILE");
    return v && std::strcmp(v, "1") == 0;
}

} // End anonymous namespace


const bool Foam::SPH::threadProfile::on = profileRequested();

const bool Foam::SPH::ownedScheduleOn =
    !(std::getenv("SPH_OWNED_SCHEDULE")
   && std::strcmp(std::getenv("SPH_OWNED_SCHEDULE"), "0") == 0);


void Foam::SPH::threadProfile::enterImpl()
{
    const label t = threadNo();
    if (t == 0)
    {
        markImpl(serial);
    }
    else if (t < profileThreads)
    {
        rows[t].last = threadCpuNow();
    }
}


void Foam::SPH::threadProfile::markImpl(const phase p)
{
    const label t = threadNo();
    if (t >= profileThreads)
    {
        return;
    }
    const double c = threadCpuNow();
    if (rows[t].last >= 0)
    {
        rows[t].cpu[p] += c - rows[t].last;
    }
    rows[t].last = c;
    if (t == 0)
    {
        const double w = wallNow();
        if (lastWall >= 0)
        {
            wallOf[p] += w - lastWall;
        }
        lastWall = w;
        ++callsOf[p];
        const int n = nTeamThreads();
        if (n > threadsSeen) threadsSeen = n < profileThreads ? n : profileThreads;
    }
}


void Foam::SPH::threadProfile::report()
{
    if (!on)
    {
        return;
    }
    const int n = threadsSeen;
    Info<< nl << "Thread profile (SPH_THREAD_PROFILE; CPU time per thread [s],"
        << " wall of thread 0 [s], imbalance = max/mean of the threads' CPU)"
        << nl << "    phase calls wall";
    for (int t = 0; t < n; ++t) Info<< " cpu" << t;
    Info<< " cpuSum imbalance" << nl;
    double totalWall = 0;
    double totalCpu = 0;
    for (int p = 0; p < nPhases; ++p)
    {
        double sum = 0, mx = 0;
        for (int t = 0; t < n; ++t)
        {
            sum += rows[t].cpu[p];
            mx = rows[t].cpu[p] > mx ? rows[t].cpu[p] : mx;
        }
        totalWall += wallOf[p];
        totalCpu += sum;
        Info<< "    " << phaseNames[p] << ' ' << callsOf[p] << ' ' << wallOf[p];
        for (int t = 0; t < n; ++t) Info<< ' ' << rows[t].cpu[p];
        Info<< ' ' << sum << ' ' << (sum > 0 ? mx/(sum/n) : 0) << nl;
    }
    Info<< "    total - " << totalWall;
    for (int t = 0; t < n; ++t) Info<< " -";
    Info<< ' ' << totalCpu << " -" << nl << endl;
}

// ************************************************************************* //
