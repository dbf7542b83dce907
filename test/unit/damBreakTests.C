// Water dam break (tutorials/water/damBreak, Martin & Moyce 1952 column of
// width a and height 2a) at a coarse test resolution a/dp = 20: surge front
// against the experiment, mass conservation, no wall penetration.

#include "catch.hpp"
#include "testCase.H"
#include "IFstream.H"
#include "Tuple2.H"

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
    // minNeighbours).  Each listed pair must be a pair of the current
    // storage: within the search radius, up to the motion of one step.
    const scalar a = 0.05715;
    SPHtest::testCase tc("tutorials/water/damBreak", "damBreakNeighbours");
    tc.sphProperties().set("dp", a/10);
    tc.sphProperties().set("reorderInterval", 10);

    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::sphCloud& cloud = cloudPtr.ref();

    label steps = 0, stalePairs = 0;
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
            for (label i = 0; i < c.nFluid(); ++i)
            {
                for (label k = start[i]; k < start[i + 1]; ++k)
                {
                    const scalar r = mag(c.x()[i] - c.x()[nbr[k]]);
                    worst = max(worst, r/radius);
                    if (r > 1.1*radius) ++stalePairs;
                }
            }
        }
    );
    INFO(steps << " steps, largest listed pair distance " << worst << " radii");
    CHECK(steps > 30);
    CHECK(stalePairs == 0);
}
