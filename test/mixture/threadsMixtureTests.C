// The mixture cloud gives the same bits whatever its thread count, also when
// the count changes during the run (threads adaptive, adaptiveThreads.H):
// its team reductions (stress wave speed, viscosity, contact count) and its
// own parallel loop (the drag's velocity update) under count changes.

#include "catch.hpp"
#include "testCase.H"
#include "mixtureCloud.H"
#ifdef _OPENMP
    #include <omp.h>
#endif

using namespace Foam;

TEST_CASE("a mixture run whose thread count changes gives the 1-thread results bitwise", "[mixture][threads][openmp]")
{
    // test/cases/sedimentBed with the left half of its lower half a packed
    // column that slumps into the clear water beside it (skeleton stress,
    // drag, conservative sediment form), 0.05 s; threads for any particle
    // count (ompMinParticles 0).  1 thread fixed against 2 threads adaptive
    // with a probe every 2 windows of 4 steps: the count changes many times
    // (the probes at least), whatever the machine's load.
    #ifdef _OPENMP
    struct result
    {
        pointField x;
        vectorField u, Us;
        scalarField rho, alphaS;
        label probes;
    };
    const auto run = [](const word& name, const word& mode)
    {
        SPHtest::testCase tc("test/cases/sedimentBed", name);
        tc.setFastThreads(mode);
        const auto packed = [](const point& c) { return c.x() < 0.02 && c.y() < 0.04; };
        tc.setField("alpha.sediment", [&](const point& c) { return packed(c) ? 0.55 : 0.0; });
        tc.setField("alpha.water", [&](const point& c) { return packed(c) ? 0.45 : 1.0; });
        autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
        tc.run(cloudPtr.ref(), 0.05, [](const SPH::sphCloud&){});
        const SPH::mixtureCloud& c = dynamic_cast<const SPH::mixtureCloud&>(cloudPtr());
        return result
        {
            c.x(), c.u(), c.Us(), c.rho(), c.alphaS(), c.threads().nProbes()
        };
    };
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const result one = run("threadsMixture1", "fixed");
    omp_set_num_threads(2);
    const result adaptive = run("threadsMixture2", "adaptive");
    omp_set_num_threads(threads);

    INFO("adaptive run: " << adaptive.probes << " probes");
    CHECK(adaptive.probes > 5);
    CHECK(one.x == adaptive.x);
    CHECK(one.u == adaptive.u);
    CHECK(one.Us == adaptive.Us);
    CHECK(one.rho == adaptive.rho);
    CHECK(one.alphaS == adaptive.alphaS);
    #else
    WARN("built without OpenMP: nothing to compare");
    #endif
}
