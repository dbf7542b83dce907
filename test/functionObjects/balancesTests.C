// sphBalances: on the settling column at rest (uniform suspension,
// alpha^s 0.01) the kinetic energies are zero and the potential energy is
// the column's rho_mix g L T H^2/2; moving the reference point by dz
// changes it by the total weight times dz; in the closed column with the
// conservative sediment form the water mass is constant to round-off and
// the sediment volume to 1e-10 while the sediment settles.

#include "catch.hpp"
#include "functionObjectsTestTools.H"
#include "mixtureCloud.H"
#include "sphBalances.H"
#include <cmath>

using namespace Foam;

namespace
{

//- test/cases/settlingColumn: 0.02 x 0.06 m, alpha^s 0.01
const scalar columnWidth = 0.02;
const scalar columnHeight = 0.06;
const scalar alphaS0 = 0.01;

//- Column index of a quantity in sphBalances.dat (Time first)
label column(const word& quantity)
{
    const auto& names = functionObjects::sphBalances::quantityNames;
    for (label i = 0; i < names.size(); ++i)
    {
        if (names[i] == quantity) return i + 1;
    }
    FAIL("no quantity " << quantity);
    return -1;
}

} // End anonymous namespace


TEST_CASE("sphBalances: a column at rest", "[functionObjects][balances]")
{
    SPHtest::testCase tc("test/cases/settlingColumn", "foBalancesStatic");
    tc.sphProperties().set("writeFormats", wordList());
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    const SPH::mixtureCloud& cloud =
        dynamic_cast<const SPH::mixtureCloud&>(cloudPtr());

    auto fo = SPHtest::makeFunctionObject
    (
        tc, "balances", "type sphBalances; writePrecision 16;"
    );
    // Height zero at the top of the column
    auto foTop = SPHtest::makeFunctionObject
    (
        tc, "balancesTop",
        "type sphBalances; writePrecision 16; referencePoint (0.3 0.06 -7);"
    );
    REQUIRE(fo->write());
    REQUIRE(foTop->write());

    const auto r =
        SPHtest::readRows(tc.dir()/"postProcessing/balances/0/sphBalances.dat").at(0);
    const auto rTop =
        SPHtest::readRows(tc.dir()/"postProcessing/balancesTop/0/sphBalances.dat").at(0);

    const scalar T = SPHtest::emptyThickness(tc.mesh());
    const scalar g = mag(cloud.g());
    const scalar rhoW = cloud.water().rho();
    const scalar rhoS = cloud.sediment().rho();
    const scalar rhoMix = alphaS0*rhoS + (1 - alphaS0)*rhoW;
    const scalar V = columnWidth*columnHeight*T;

    // Column integrals; the particles' water is compressed by at most
    // rho0 g H/(rho0 c0^2) = 1/c0Coeff^2 = 1 %
    const scalar tol = 0.01;
    const scalar pe = rhoMix*g*columnWidth*T*sqr(columnHeight)/2;
    INFO("potential " << r[column("potential")] << " (column " << pe
        << "), water mass " << r[column("waterMass")] << " ("
        << (1 - alphaS0)*rhoW*V << "), sediment volume "
        << r[column("sedimentVolume")] << " (" << alphaS0*V << ")");
    CHECK(r[column("kineticWater")] == 0);
    CHECK(r[column("kineticSediment")] == 0);
    CHECK(std::abs(r[column("potential")] - pe) < tol*pe);
    CHECK(std::abs(r[column("total")] - r[column("potential")]) == 0);
    CHECK(std::abs(r[column("waterMass")] - (1 - alphaS0)*rhoW*V) < tol*rhoW*V);
    CHECK(std::abs(r[column("waterVolume")] - (1 - alphaS0)*V) < tol*V);
    CHECK(std::abs(r[column("sedimentVolume")] - alphaS0*V) < tol*alphaS0*V);
    CHECK
    (
        std::abs(r[column("sedimentMass")] - rhoS*r[column("sedimentVolume")])
      < 1e-14*r[column("sedimentMass")]
    );

    // The reference point only shifts the potential energy by M g dz
    const scalar M = r[column("waterMass")] + r[column("sedimentMass")];
    const scalar shifted = r[column("potential")] - M*g*columnHeight;
    CHECK(std::abs(rTop[column("potential")] - shifted) < 1e-12*pe);
}


TEST_CASE("sphBalances: water mass and sediment volume conserved in a closed column", "[functionObjects][balances]")
{
    SPHtest::testCase tc("test/cases/settlingColumn", "foBalancesConservation");
    tc.sphProperties().set("writeFormats", wordList());
    tc.sphProperties().set("sedimentConservation", "conservative");
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();

    auto fo = SPHtest::makeFunctionObject
    (
        tc, "balances", "type sphBalances; writePrecision 17;"
    );
    REQUIRE(fo->write());
    tc.run(cloudPtr.ref(), 0.05, [&](const SPH::sphCloud&)
    {
        REQUIRE(fo->write());
    });

    const auto rows =
        SPHtest::readRows(tc.dir()/"postProcessing/balances/0/sphBalances.dat");
    REQUIRE(rows.size() > 10);

    const auto& first = rows.front();
    scalar waterDrift = 0, sedimentDrift = 0, maxKinetic = 0;
    for (const auto& r : rows)
    {
        waterDrift = max
        (
            waterDrift,
            std::abs(r[column("waterMass")]/first[column("waterMass")] - 1)
        );
        sedimentDrift = max
        (
            sedimentDrift,
            std::abs(r[column("sedimentVolume")]/first[column("sedimentVolume")] - 1)
        );
        maxKinetic = max(maxKinetic, r[column("kineticSediment")]);
    }
    const auto& last = rows.back();
    INFO(rows.size() << " rows: water mass drift " << waterDrift
        << ", sediment volume drift " << sedimentDrift
        << ", potential " << first[column("potential")] << " -> "
        << last[column("potential")] << ", largest sediment kinetic energy "
        << maxKinetic);
    CHECK(waterDrift < 1e-12);
    CHECK(sedimentDrift < 1e-10);

    // The sediment settles: it moves and the potential energy drops
    CHECK(maxKinetic > 0);
    CHECK(last[column("potential")] < first[column("potential")]);
}
