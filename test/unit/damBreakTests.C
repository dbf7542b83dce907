// Water dam break (tutorials/water/damBreak, Martin & Moyce 1952 column of
// width a and height 2a) at a coarse test resolution a/dp = 20: surge front
// against the experiment, mass conservation, no wall penetration.

#include "catch.hpp"
#include "testCase.H"
#include "IFstream.H"
#include "Tuple2.H"
#include "HashSet.H"
#include "IStringStream.H"
#ifdef _OPENMP
    #include <omp.h>
#endif

using namespace Foam;

namespace
{

//- (T, Z) pairs of the Martin & Moyce front data shipped with the tutorial
List<Tuple2<scalar, scalar>> readMartinMoyce()
{
    std::ifstream in
    (
        SPHtest::projectDir()/"tutorials/water/damBreak/data/martin_moyce_1952_front.csv"
    );
    List<Tuple2<scalar, scalar>> data;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
        const size_t comma = line.find(',');
        data.append
        (
            Tuple2<scalar, scalar>
            (
                std::stod(line.substr(0, comma)),
                std::stod(line.substr(comma + 1))
            )
        );
    }
    return data;
}

//- Linear interpolation of y(x) in sampled (x, y)
scalar interpolate(const DynamicList<scalar>& xs, const DynamicList<scalar>& ys, const scalar x)
{
    for (label i = 1; i < xs.size(); ++i)
    {
        if (xs[i] >= x)
        {
            const scalar w = (x - xs[i-1])/(xs[i] - xs[i-1]);
            return (1 - w)*ys[i-1] + w*ys[i];
        }
    }
    return ys.last();
}

} // End anonymous namespace


TEST_CASE("dam break front follows Martin & Moyce", "[physics][damBreak]")
{
    const scalar a = 0.05715;
    const scalar L = 5*a, H = 3*a;      // tank of the tutorial
    const scalar dp = a/20;

    SPHtest::testCase tc("tutorials/water/damBreak", "damBreak");
    tc.sphProperties().set("dp", dp);

    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::sphCloud& cloud = cloudPtr.ref();
    const scalar g = mag(cloud.g());
    const scalar mass0 = cloud.totalMass();
    const scalar Tscale = std::sqrt(2*g/a);

    DynamicList<scalar> Ts, Zs;
    label outside = 0;
    tc.run
    (
        cloud,
        2.6/Tscale,
        [&](const SPH::sphCloud& c)
        {
            scalar front = 0;
            for (label i = 0; i < c.nFluid(); ++i)
            {
                const point& x = c.x()[i];
                front = max(front, x.x());
                if (x.x() <= 0 || x.x() >= L || x.y() <= 0 || x.y() >= H) ++outside;
            }
            Ts.append(c.mesh().time().value()*Tscale);
            Zs.append((front + 0.5*dp)/a);
        }
    );

    CHECK(outside == 0);
    CHECK(cloud.nRemoved() == 0);
    CHECK(cloud.totalMass() == Approx(mass0).epsilon(1e-12));

    // Against the experiment.  This model, like other SPH and inviscid
    // models (see README), runs ahead of Martin & Moyce by 10-17 % in
    // position while the gate is lifted and the surge forms; once formed the
    // surge moves at the experiment's speed.  Asserted: position within
    // 20 % for T <= 2.5, and front speed dZ/dT over T in [1.6, 2.5] within
    // 10 % of the experiment's.
    const List<Tuple2<scalar, scalar>> mm = readMartinMoyce();
    scalar zEarly = 0, zLate = 0, tEarly = 0, tLate = 0;
    for (const auto& point : mm)
    {
        const scalar T = point.first(), Z = point.second();
        if (T > 2.5) continue;
        const scalar Zsph = interpolate(Ts, Zs, T);
        INFO("T = " << T << ": Z = " << Zsph << ", Martin & Moyce " << Z);
        CHECK(std::abs(Zsph - Z) < 0.20*Z);
        if (T >= 1.6)
        {
            if (tEarly == 0) { tEarly = T; zEarly = Z; }
            tLate = T; zLate = Z;
        }
    }
    const scalar speedMM = (zLate - zEarly)/(tLate - tEarly);
    const scalar speedSPH =
        (interpolate(Ts, Zs, tLate) - interpolate(Ts, Zs, tEarly))/(tLate - tEarly);
    INFO("front speed dZ/dT: SPH " << speedSPH << ", Martin & Moyce " << speedMM);
    CHECK(std::abs(speedSPH - speedMM) < 0.10*speedMM);
}


TEST_CASE("between steps the neighbour list matches the particle storage", "[neighbourSearch][damBreak]")
{
    // The storage is reordered every reorderInterval steps (cell order);
    // function objects read the neighbour list between steps (sphFront's
    // minNeighbours).  Each listed candidate must be a pair of the current
    // storage: within the list radius (radius + skin at the build) plus
    // the motion since the build (at most skin/2 for each particle), and
    // every pair of fluid particles within the radius must be listed.
    const scalar a = 0.05715;
    SPHtest::testCase tc("tutorials/water/damBreak", "damBreakNeighbours");
    tc.sphProperties().set("dp", a/10);
    tc.sphProperties().set("reorderInterval", 10);

    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::sphCloud& cloud = cloudPtr.ref();

    label steps = 0, stalePairs = 0, missingPairs = 0;
    scalar worst = 0;
    tc.run
    (
        cloud,
        0.05,
        [&](const SPH::sphCloud& c)
        {
            ++steps;
            const labelList& start = c.search().neighbourStart();
            const labelList& nbr = c.search().neighbours();
            REQUIRE(start.size() >= c.nFluid() + 1);
            const scalar radius = c.search().radius();
            const scalar reach = c.search().listRadius() + c.search().skin();
            for (label i = 0; i < c.nFluid(); ++i)
            {
                labelHashSet listed;
                for (label k = start[i]; k < start[i + 1]; ++k)
                {
                    const scalar r = mag(c.x()[i] - c.x()[nbr[k]]);
                    worst = max(worst, r/radius);
                    if (r > reach) ++stalePairs;
                    listed.insert(nbr[k]);
                }
                for (label j = 0; j < c.nFluid(); ++j)
                {
                    if
                    (
                        j != i && magSqr(c.x()[i] - c.x()[j]) < sqr(radius)
                     && !listed.found(j)
                    )
                    {
                        ++missingPairs;
                    }
                }
            }
        }
    );
    INFO(steps << " steps, largest listed pair distance " << worst << " radii, "
        << cloud.search().nBuilds() << " list builds");
    CHECK(steps > 30);
    CHECK(stalePairs == 0);
    CHECK(missingPairs == 0);
    // The list was kept for several evaluations (2 per symplectic step)
    CHECK(cloud.search().nBuilds() < steps);
}


namespace
{

//- The dam break at a/dp = 10 to endTime with sphProperties changed by
//  change(dict): the final state
struct finalState
{
    pointField x;
    vectorField u;
    scalarField rho;
    label builds;
};

template<class Change>
finalState runDamBreak(const word& name, const scalar endTime, const Change& change)
{
    const scalar a = 0.05715;
    SPHtest::testCase tc("tutorials/water/damBreak", name);
    tc.sphProperties().set("dp", a/10);
    change(tc.sphProperties());
    autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
    tc.run(cloud.ref(), endTime, [](const SPH::sphCloud&){});
    return {cloud->x(), cloud->u(), cloud->rho(), cloud->search().nBuilds()};
}

bool bitwiseEqual(const finalState& a, const finalState& b)
{
    return a.x == b.x && a.u == b.u && a.rho == b.rho;
}

} // End anonymous namespace


TEST_CASE("a Verlet list gives the exact neighbour list's results bitwise", "[neighbourSearch][damBreak]")
{
    // The pair loops skip the listed candidates beyond the support and each
    // particle's candidates are listed in ascending order: a list kept
    // over many evaluations (skin 0.3 support) gives the sums, and so the
    // run, of the list rebuilt at every evaluation (skin 0), bit for bit.
    // (No storage reordering: it bins in cells of radius + skin, another
    // order for another skin.)
    const auto settings = [](const scalar skin)
    {
        return [skin](dictionary& d)
        {
            d.set("neighbourSkin", skin);
            d.set("reorderInterval", 0);
        };
    };
    const finalState exact = runDamBreak("damBreakSkin0", 0.05, settings(0));
    const finalState verlet = runDamBreak("damBreakSkin03", 0.05, settings(0.3));
    INFO("list builds: skin 0 " << exact.builds << ", skin 0.3 " << verlet.builds);
    CHECK(verlet.builds < exact.builds/5);
    CHECK(bitwiseEqual(exact, verlet));

    // With Lind's particle shifting: its pass updates the same list and
    // skips the candidates beyond the support in its wall and free-surface
    // tests, so the skin does not change the shift either
    const auto shifted = [](const scalar skin)
    {
        return [skin](dictionary& d)
        {
            d.set("neighbourSkin", skin);
            d.set("reorderInterval", 0);
            d.set("particleShifting", "Lind");
        };
    };
    const finalState exactShifted =
        runDamBreak("damBreakSkin0Lind", 0.05, shifted(0));
    const finalState verletShifted =
        runDamBreak("damBreakSkin03Lind", 0.05, shifted(0.3));
    INFO("with shifting, list builds: skin 0 " << exactShifted.builds
        << ", skin 0.3 " << verletShifted.builds);
    CHECK(!bitwiseEqual(exact, exactShifted));
    CHECK(bitwiseEqual(exactShifted, verletShifted));
}


TEST_CASE("the results do not depend on the OpenMP thread count", "[openmp][damBreak]")
{
    // One parallel region per evaluation, dynamic schedules: each particle's
    // sums are added by one thread in the order of its neighbour list, so 1
    // and 2 threads give the same bits (threads for any particle count:
    // ompMinParticles 0; threads fixed: 2 threads at every step, see
    // threadsTests.C for a count that changes).  Turbulence on, for the
    // eddy-viscosity pass.
    // Second scene: the DualSPHysics-like settings (dynamic walls, whose
    // density evolves: the walls' continuity pass)
    #ifdef _OPENMP
    const int threads = omp_get_max_threads();
    const auto turbulent = [](dictionary& d)
    {
        d.set("ompMinParticles", 0);
        d.set("threads", "fixed");
        d.set("turbulence", dictionary(IStringStream("type Smagorinsky; Cs 0.12;")()));
    };
    const auto dynamicWalls = [](dictionary& d)
    {
        d.set("ompMinParticles", 0);
        d.set("threads", "fixed");
        d.set("kernel", "WendlandC2");
        d.set("timeScheme", "Euler");
        d.set("viscosity", dictionary(IStringStream("type artificial; alpha 0.02;")()));
        d.set("wallBoundary", dictionary(IStringStream("type dynamic;")()));
    };
    // Third scene: Lind's particle shifting (its passes are parallel loops
    // over particles, each shift and correction summed by one thread)
    const auto shifted = [](dictionary& d)
    {
        d.set("ompMinParticles", 0);
        d.set("threads", "fixed");
        d.set("particleShifting", "Lind");
    };
    omp_set_num_threads(1);
    const finalState one = runDamBreak("damBreakThreads1", 0.05, turbulent);
    const finalState oneDyn = runDamBreak("damBreakThreads1d", 0.05, dynamicWalls);
    const finalState oneShift = runDamBreak("damBreakThreads1s", 0.05, shifted);
    omp_set_num_threads(2);
    const finalState two = runDamBreak("damBreakThreads2", 0.05, turbulent);
    const finalState twoDyn = runDamBreak("damBreakThreads2d", 0.05, dynamicWalls);
    const finalState twoShift = runDamBreak("damBreakThreads2s", 0.05, shifted);
    omp_set_num_threads(threads);
    CHECK(bitwiseEqual(one, two));
    CHECK(bitwiseEqual(oneDyn, twoDyn));
    CHECK(bitwiseEqual(oneShift, twoShift));
    #else
    WARN("built without OpenMP: nothing to compare");
    #endif
}
