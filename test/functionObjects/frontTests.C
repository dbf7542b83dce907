// sphFront with a field threshold (the water-sediment mixing front): on a
// settling column whose lower half holds sediment, the front of the
// particles with alpha.sediment >= 0.05 is the top of the sediment region,
// without the field it is the water surface; bad entries stop with
// FatalIOError naming the entry and the valid fields.

#include "catch.hpp"
#include "functionObjectsTestTools.H"
#include "mixtureCloud.H"
#include <cmath>

using namespace Foam;

namespace
{

//- Column 0.02 x 0.06 m, sediment (alpha 0.3) below y = 0.03, clear above
const scalar sedimentTop = 0.03;
const scalar columnHeight = 0.06;

scalar sedimentAlpha(const point& c)
{
    return c.y() < sedimentTop ? 0.3 : 0;
}

void setLayeredColumn(SPHtest::testCase& tc)
{
    SPHtest::setCellField(tc, "alpha.sediment", sedimentAlpha);
    SPHtest::setCellField
    (
        tc, "alpha.water", [](const point& c) { return 1 - sedimentAlpha(c); }
    );
    tc.sphProperties().set("writeFormats", wordList());
}

//- Front and particle count of the last row written by front object name
std::vector<double> lastFront(SPHtest::testCase& tc, const word& name)
{
    const auto rows =
        SPHtest::readRows(tc.dir()/"postProcessing"/name/"0/sphFront.dat");
    REQUIRE_FALSE(rows.empty());
    REQUIRE(rows.back().size() == 3);
    return rows.back();
}

} // End anonymous namespace


TEST_CASE("sphFront: a field threshold gives the mixing front", "[functionObjects][front]")
{
    SPHtest::testCase tc("test/cases/settlingColumn", "foFrontThreshold");
    setLayeredColumn(tc);
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    const SPH::mixtureCloud& cloud =
        dynamic_cast<const SPH::mixtureCloud&>(cloudPtr());

    label nSediment = 0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        if (cloud.alphaS()[i] >= 0.05) ++nSediment;
    }
    REQUIRE(nSediment > 0);
    REQUIRE(nSediment < cloud.nFluid());

    auto surface = SPHtest::makeFunctionObject
    (
        tc, "surface", "type sphFront; direction (0 1 0);"
    );
    auto mixing = SPHtest::makeFunctionObject
    (
        tc, "mixing",
        "type sphFront; direction (0 2 0); field alpha.sediment; threshold 0.05;"
    );
    auto mixingLeft = SPHtest::makeFunctionObject
    (
        tc, "mixingLeft",
        "type sphFront; direction (-1 0 0); field alpha.sediment; threshold 0.05;"
        "box (0 -1 -1) (0.01 1 1);"
    );
    auto moving = SPHtest::makeFunctionObject
    (
        tc, "moving", "type sphFront; direction (0 1 0); field U; threshold 1e-3;"
    );
    for (auto* fo : {&surface, &mixing, &mixingLeft, &moving})
    {
        REQUIRE((*fo)->write());
    }

    // Without a field: the water surface, over every fluid particle
    const auto s = lastFront(tc, "surface");
    CHECK(std::abs(s[1] - columnHeight) < 1e-9);
    CHECK(s[2] == cloud.nFluid());

    // alpha.sediment >= 0.05: the top of the sediment region
    const auto m = lastFront(tc, "mixing");
    CHECK(std::abs(m[1] - sedimentTop) < 1e-9);
    CHECK(m[2] == nSediment);

    // Along -x over the left half: -(left wall) = 0 up to dp/2
    const auto l = lastFront(tc, "mixingLeft");
    CHECK(std::abs(l[1] - 0) < 1e-9);
    CHECK(l[2] == nSediment/2);

    // A vector field by its magnitude: nothing moves at the start
    const auto u = lastFront(tc, "moving");
    CHECK(std::isnan(u[1]));
    CHECK(u[2] == 0);
}


TEST_CASE("sphFront: bad field entries stop with FatalIOError", "[functionObjects][front][input]")
{
    SPHtest::testCase tc("test/cases/settlingColumn", "foFrontBadInput");
    tc.sphProperties().set("writeFormats", wordList());
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();

    SECTION("unknown field names the valid ones")
    {
        const std::string msg = SPHtest::ioErrorOf([&]
        {
            SPHtest::makeFunctionObject
            (
                tc, "front",
                "type sphFront; direction (1 0 0); field alpha.sand; threshold 0.1;"
            )->write();
        });
        INFO(msg);
        REQUIRE_FALSE(msg.empty());
        for
        (
            const char* w
          : {"controlDict", "field", "alpha.sand", "alpha.sediment",
             "U.sediment", "U.water", "p.sediment", "rho", "mass"}
        )
        {
            CHECK(msg.find(w) != std::string::npos);
        }
    }

    SECTION("threshold without field")
    {
        const std::string msg = SPHtest::ioErrorOf([&]
        {
            SPHtest::makeFunctionObject
            (
                tc, "front", "type sphFront; direction (1 0 0); threshold 0.1;"
            );
        });
        INFO(msg);
        CHECK(msg.find("threshold") != std::string::npos);
        CHECK(msg.find("field") != std::string::npos);
        CHECK(msg.find("controlDict") != std::string::npos);
    }

    SECTION("field without threshold")
    {
        const std::string msg = SPHtest::ioErrorOf([&]
        {
            SPHtest::makeFunctionObject
            (
                tc, "front", "type sphFront; direction (1 0 0); field rho;"
            );
        });
        INFO(msg);
        CHECK(msg.find("threshold") != std::string::npos);
        CHECK(msg.find("controlDict") != std::string::npos);
    }
}
