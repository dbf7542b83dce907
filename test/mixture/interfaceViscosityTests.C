// The water's shear stress across the grain skeleton's surface
// (interfaceViscosity laminar, doc/model.md §3.4): a Couette shear across a
// packed bed's surface transfers the laminar stress rho nu du/dy to the bed
// with it, and the artificial viscosity's (two orders larger) without it;
// pairs that do not cross the surface are unchanged; bad input; off costs
// nothing.

#include "catch.hpp"
#include "testCase.H"
#include "sphTestErrors.H"
#include "mixtureCloud.H"
#include "volFields.H"
#include "OFstream.H"

using namespace Foam;

namespace
{

//- A mixture cloud whose water velocity a test can set
class shearedMixture
:
    public SPH::mixtureCloud
{
public:

    using SPH::mixtureCloud::mixtureCloud;

    //- u^f = (gammaDot max(y - y0, 0), 0, 0) on every fluid particle
    void setShear(const scalar gammaDot, const scalar y0)
    {
        for (label i = 0; i < nFluid_; ++i)
        {
            u_[i] = vector(gammaDot*max(x_[i].y() - y0, 0), 0, 0);
        }
    }
};

void setZeroGravity(SPHtest::testCase& tc)
{
    OFstream os(tc.dir()/"constant"/"g");
    os  << "FoamFile { version 2.0; format ascii;"
        << " class uniformDimensionedVectorField; object g; }" << nl
        << "dimensions [0 1 -2 0 0 0 0];" << nl << "value (0 0 0);" << nl;
}

// test/cases/submergedSlope: a closed tank 0.2 x 0.1 m, dp 4 mm, full of
// water; here a packed bed alpha^s 0.56 below y = 0.048 m (12 rows), clear
// water above, no gravity, the water at pressure 0 (rho = rho0)
const scalar alphaBed = 0.56, ySurface = 0.048;
const scalar xLo = 0.051, xHi = 0.149;  // the window (24 columns), more than
                                        // 2h = 9.6 mm from the side walls

void setBed(SPHtest::testCase& tc, const word& mode)
{
    setZeroGravity(tc);
    tc.sphProperties().subDict("equationOfState").set("c0", 10.0);
    tc.sphProperties().set("sedimentInitialisation", "given");
    if (mode != "unset") tc.sphProperties().set("interfaceViscosity", mode);
    auto alphaS = [](const point& c) { return c.y() < ySurface ? alphaBed : 0.0; };
    tc.setField("alpha.sediment", alphaS);
    tc.setField("alpha.water", [=](const point& c) { return 1 - alphaS(c); });
}

struct shearResult
{
    scalar tau = 0;             //!< x force on the window's bed per length
    label nColumns = 0;
    vectorField dudt;
    scalarField alphaS;
    pointField x;
};

//- One evaluation of the rates with u^f = gammaDot (y - y0)^+, y0 = ySurface
//  - 2h: linear over every pair that crosses the surface, at rest in the
//  bed's lower rows and at the bottom wall.  The x force on the bed's
//  water in the window, sum (1 - alpha^s) rho V du^f/dt (the water mass
//  times its acceleration; no gravity, no pressure): its pairs inside the
//  bed cancel (antisymmetric), those across the window's sides cancel
//  (the field and the lattice are invariant along x), the wall's are 0
//  (at rest): what is left is the force of the pairs across the surface
shearResult shearAcrossSurface(const word& mode, const scalar gammaDot)
{
    SPHtest::testCase tc("test/cases/submergedSlope", "interfaceVisc" + mode);
    setBed(tc, mode);
    tc.runTime().setTime(0, 0);
    shearedMixture cloud("sphCloud", tc.mesh(), tc.sphProperties());
    const scalar h = cloud.h(), dp = cloud.dp();
    cloud.setShear(gammaDot, ySurface - 2*h);
    cloud.updateRates();

    shearResult r;
    const label n = cloud.nFluid();
    r.dudt = vectorField(SubList<vector>(cloud.dudt(), n));
    r.alphaS = scalarField(SubList<scalar>(cloud.alphaS(), n));
    r.x = pointField(SubList<point>(cloud.x(), n));
    scalar force = 0;
    for (label i = 0; i < n; ++i)
    {
        const point& x = cloud.x()[i];
        if (cloud.alphaS()[i] < 0.5 || x.x() < xLo || x.x() > xHi) continue;
        force +=
            (1 - cloud.alphaS()[i])*cloud.rho()[i]*cloud.particleVolume(i)
           *cloud.dudt()[i].x();
        if (x.y() > ySurface - dp) ++r.nColumns;
    }
    r.tau = force/(r.nColumns*dp);
    return r;
}

} // End anonymous namespace


TEST_CASE("interfaceViscosity laminar: a shear across the bed's surface transfers the laminar stress rho nu du/dy", "[mixture][physics][interfaceViscosity]")
{
    // Expected: the water's laminar stress rho0 nu gammaDot (nu 1e-6).
    // The Morris sum over the pairs across a plane of a lattice in a
    // uniform shear is 0.981 of it (cubic spline, h 1.2 dp, eta^2 0.01
    // h^2; the lattice sum against the integral): tolerance 5 %.  The
    // artificial viscosity (alpha 0.05, c0 10 m/s) acts as a shear
    // viscosity of order alpha h c0/8 = 3e-4 m^2/s (300 nu; on a lattice in
    // pure shear about 0.4 of it, only the approaching pairs): more than
    // 20 times the laminar stress without the option.  Fails if the option
    // does nothing (118 times), if it drops the pairs across the surface
    // (0) or counts them twice.
    const scalar gammaDot = 10;
    const scalar rho0 = 1000, nu = 1e-6;
    const scalar tauLaminar = rho0*nu*gammaDot;

    const shearResult off = shearAcrossSurface("viscosityModel", gammaDot);
    const shearResult on = shearAcrossSurface("laminar", gammaDot);

    INFO("window " << on.nColumns << " columns; stress on the bed: laminar "
        << on.tau << " Pa, artificial " << off.tau << " Pa, rho nu du/dy "
        << tauLaminar << " Pa");
    REQUIRE(on.nColumns == 24);
    CHECK(std::abs(on.tau/tauLaminar - 1) < 0.05);
    CHECK(off.tau > 20*tauLaminar);

    // Pairs that do not cross the surface keep the artificial viscosity:
    // the particles farther than the support 2h from the surface have
    // bitwise the rates of the run without the option; those next to it
    // differ
    REQUIRE(on.x.size() == off.x.size());
    const scalar support = 2*1.2*0.004;
    label nFar = 0, nFarChanged = 0, nNear = 0, nNearChanged = 0;
    label nMoved = 0;
    forAll(on.x, i)
    {
        if (!(on.x[i] == off.x[i])) ++nMoved;
        const scalar d = std::abs(on.x[i].y() - ySurface);
        const bool changed = !(on.dudt[i] == off.dudt[i]);
        if (d > support + 1e-9)
        {
            ++nFar;
            if (changed) ++nFarChanged;
        }
        else if (d < 0.5*0.004 + 1e-9 && on.x[i].x() > xLo && on.x[i].x() < xHi)
        {
            ++nNear;
            if (changed) ++nNearChanged;
        }
    }
    INFO(nFar << " particles beyond 2h of the surface, " << nFarChanged
        << " changed; " << nNear << " next to it, " << nNearChanged << " changed");
    REQUIRE(nMoved == 0);
    CHECK(nFar > 0);
    CHECK(nFarChanged == 0);
    CHECK(nNear > 0);
    CHECK(nNearChanged == nNear);
}


TEST_CASE("interfaceViscosity: bad input stops with FatalIOError; off costs nothing", "[mixture][input][interfaceViscosity]")
{
    SECTION("a word other than viscosityModel or laminar")
    {
        SPHtest::testCase tc("test/cases/submergedSlope", "interfaceViscBadWord");
        tc.sphProperties().set("interfaceViscosity", "turbulent");
        SPHtest::checkNames
        (
            SPHtest::ioErrorOf([&]{ tc.makeCloud(); }),
            {"interfaceViscosity", "turbulent", "viscosityModel", "laminar", "sphProperties"}
        );
    }
    SECTION("laminar without a sediment stress model")
    {
        SPHtest::testCase tc("test/cases/submergedSlope", "interfaceViscNoStress");
        tc.sphProperties().set("interfaceViscosity", "laminar");
        tc.sphProperties().set("sedimentStress", "none");
        SPHtest::checkNames
        (
            SPHtest::ioErrorOf([&]{ tc.makeCloud(); }),
            {"interfaceViscosity", "laminar", "sedimentStress", "none"}
        );
    }
    SECTION("laminar with the Morris viscosity (laminar already)")
    {
        SPHtest::testCase tc("test/cases/submergedSlope", "interfaceViscMorris");
        tc.sphProperties().set("interfaceViscosity", "laminar");
        dictionary visc;
        visc.set("type", "Morris");
        tc.sphProperties().set("viscosity", visc);
        SPHtest::checkNames
        (
            SPHtest::ioErrorOf([&]{ tc.makeCloud(); }),
            {"interfaceViscosity", "laminar", "viscosity", "Morris", "artificial"}
        );
    }
    SECTION("counted only when named; unnamed and viscosityModel are the same to the bit")
    {
        const shearResult unset = shearAcrossSurface("unset", 10);
        const shearResult named = shearAcrossSurface("viscosityModel", 10);
        label nDiffer = 0;
        forAll(unset.dudt, i) if (!(unset.dudt[i] == named.dudt[i])) ++nDiffer;
        CHECK(nDiffer == 0);
        for (const word mode : {"viscosityModel", "laminar"})
        {
            SPHtest::testCase tc("test/cases/submergedSlope", "interfaceViscCount" + mode);
            setBed(tc, mode);
            autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
            cloudPtr.ref().updateRates();
            const HashTable<double>& counts = cloudPtr().termEvaluations();
            const wordList terms(cloudPtr().activeTerms());
            INFO(mode);
            if (mode == "viscosityModel")
            {
                CHECK_FALSE(counts.found("interfaceViscosity(laminar)"));
                CHECK_FALSE(terms.found("interfaceViscosity(laminar)"));
            }
            else
            {
                CHECK(counts.lookup("interfaceViscosity(laminar)", 0) == cloudPtr().nFluid());
                CHECK(terms.found("interfaceViscosity(laminar)"));
            }
        }
    }
}
