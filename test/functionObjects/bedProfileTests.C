// sphBedProfile: on a stepped sediment bed (0.04 m deep over the left half
// of the tank, 0.02 m over the right half) the profile is the step, the
// crest its top, the bed area the area under it, the bed volume the
// particles' volume; on a flat bed at rest the surface stays at the bed
// depth; bad entries stop with FatalIOError naming the entry.

#include "catch.hpp"
#include "functionObjectsTestTools.H"
#include "mixtureCloud.H"
#include <cmath>
#include <cstdlib>

using namespace Foam;

namespace
{

//- test/cases/sedimentBed: tank 0.04 x 0.08 m, dp 0.004
const scalar tankWidth = 0.04;
const scalar deepBed = 0.04;
const scalar shallowBed = 0.02;

//- Bed depth of the stepped bed at x
scalar steppedDepth(const scalar x)
{
    return x < 0.5*tankWidth ? deepBed : shallowBed;
}

scalar steppedAlpha(const point& c)
{
    return c.y() < steppedDepth(c.x()) ? 0.55 : 0;
}

} // End anonymous namespace


TEST_CASE("sphBedProfile: the profile of a stepped bed", "[functionObjects][bedProfile]")
{
    SPHtest::testCase tc("test/cases/sedimentBed", "foBedStep");
    SPHtest::setCellField(tc, "alpha.sediment", steppedAlpha);
    SPHtest::setCellField
    (
        tc, "alpha.water", [](const point& c) { return 1 - steppedAlpha(c); }
    );
    tc.sphProperties().set("writeFormats", wordList());
    tc.sphProperties().set("sedimentConservation", "conservative");
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    const SPH::mixtureCloud& cloud =
        dynamic_cast<const SPH::mixtureCloud&>(cloudPtr());
    const scalar dp = cloud.dp();
    const scalar t = SPHtest::emptyThickness(tc.mesh());

    // Bins of 0.01 m: two over the deep part, two over the shallow part
    const scalar binWidth = 0.01;
    auto fo = SPHtest::makeFunctionObject
    (
        tc, "bed", "type sphBedProfile; direction (1 0 0); binWidth 0.01; writePrecision 12;"
    );
    // A write time, as the solver's loop would reach it
    tc.runTime().writeNow();
    REQUIRE(tc.runTime().writeTime());
    REQUIRE(fo->write());

    const auto profile =
        SPHtest::readRows(tc.dir()/"postProcessing/bed/0/bedProfile.dat");
    REQUIRE(profile.size() == 4);

    // The bed particles: the set region's lattice, columns of dp
    const label nBed =
        label(std::round(0.5*tankWidth/dp))
       *label(std::round((deepBed + shallowBed)/dp));
    label nProfile = 0;
    scalar area = 0;
    for (const auto& row : profile)
    {
        const scalar s = row[0];
        INFO("bin at " << s << ": h " << row[1]);
        CHECK(std::abs(row[1] - steppedDepth(s)) < 1e-9);
        CHECK(std::abs(row[2] - steppedDepth(s)) < 1e-9);   // base 0
        nProfile += label(row[3]);
        area += steppedDepth(s)*binWidth;
    }
    CHECK(nProfile == nBed);

    const auto rows =
        SPHtest::readRows(tc.dir()/"postProcessing/bed/0/sphBedProfile.dat");
    REQUIRE(rows.size() == 1);
    const auto& r = rows[0];
    INFO("crest " << r[1] << " at " << r[2] << ", area " << r[3]
        << ", volume " << r[4] << " (area x thickness " << area*t
        << "), sediment " << r[5]);
    CHECK(std::abs(r[1] - deepBed) < 1e-9);
    CHECK(std::abs(r[2] - 0.5*binWidth) < 1e-9);
    CHECK(std::abs(r[3] - area) < 1e-9*area);

    // The particles' volumes fill the area under the profile: they differ
    // from dp^2 by the water's compression, |rho/rho0 - 1| < 1 %
    CHECK(std::abs(r[4] - area*t) < 0.01*area*t);

    // Every sediment particle is in the bed
    CHECK(std::abs(r[5] - t*cloud.sedimentVolume()) < 1e-12*r[5]);
    CHECK(r[6] == nBed);
    CHECK(r[7] == 0);
}


TEST_CASE("sphBedProfile: a flat bed at rest keeps its surface", "[functionObjects][bedProfile]")
{
    SPHtest::testCase tc("test/cases/sedimentBed", "foBedFlat");
    tc.sphProperties().set("writeFormats", wordList());
    tc.sphProperties().set("sedimentConservation", "conservative");
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    const scalar dp = cloudPtr->dp();

    // A first write time at 0.02 s, to keep the run short
    const scalar endTime = 0.02;
    const std::string cmd
    (
        "foamDictionary -entry writeInterval -set 0.02 '"
      + tc.dir() + "/system/controlDict' > /dev/null"
    );
    REQUIRE(std::system(cmd.c_str()) == 0);
    tc.runTime().read();

    // Defaults: bins of 2 dp, alpha.sediment >= 0.5 alphaMax
    auto fo = SPHtest::makeFunctionObject(tc, "bed", "type sphBedProfile; direction (1 0 0); writePrecision 12;");
    label nCalls = 0;
    tc.run(cloudPtr.ref(), endTime, [&](const SPH::sphCloud&)
    {
        REQUIRE(fo->execute());
        REQUIRE(fo->write());
        ++nCalls;
    });

    const auto rows =
        SPHtest::readRows(tc.dir()/"postProcessing/bed/0/sphBedProfile.dat");
    CHECK(label(rows.size()) == nCalls);
    REQUIRE(isFile(tc.dir()/"postProcessing/bed/0.02/bedProfile.dat"));
    const auto profile =
        SPHtest::readRows(tc.dir()/"postProcessing/bed/0.02/bedProfile.dat");
    REQUIRE(label(profile.size()) == label(std::round(tankWidth/(2*dp))));

    scalar crest = -GREAT, area = 0;
    for (const auto& row : profile)
    {
        INFO("t = " << endTime << ": bin at " << row[0] << ": h " << row[1]);
        CHECK(std::abs(row[1] - deepBed) <= 0.5*dp);
        crest = max(crest, row[1]);
        area += row[2]*2*dp;
    }
    const auto& last = rows.back();
    CHECK(std::abs(last[1] - crest) < 1e-10*crest);
    CHECK(std::abs(last[3] - area) < 1e-10*area);
}


TEST_CASE("sphBedProfile: bad entries stop with FatalIOError", "[functionObjects][bedProfile][input]")
{
    SPHtest::testCase tc("test/cases/sedimentBed", "foBedBadInput");
    tc.sphProperties().set("writeFormats", wordList());
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();

    const auto error = [&](const std::string& entries)
    {
        return SPHtest::ioErrorOf([&]
        {
            SPHtest::makeFunctionObject
            (
                tc, "bed", "type sphBedProfile; " + entries
            )->write();
        });
    };

    for
    (
        const auto& c
      : std::vector<std::pair<std::string, std::vector<std::string>>>
        {
            {"direction (0 -1 0);", {"direction", "height"}},
            {"direction (0 0 0);", {"direction", "zero"}},
            {"direction (1 0 0); binWidth -0.01;", {"binWidth", "> 0"}},
            {"direction (1 0 0); threshold -1;", {"threshold", ">= 0"}},
            {"direction (1 0 0); field alpha.sand;", {"field", "alpha.sand", "alpha.sediment"}},
            {"direction (1 0 0); box (1 1 1) (2 2 2);", {"box"}},
            {"direction (1 0 0); heightDirection (0 0 0);", {"heightDirection"}},
        }
    )
    {
        const std::string msg = error(c.first);
        INFO(c.first << " -> " << msg);
        REQUIRE_FALSE(msg.empty());
        CHECK(msg.find("controlDict") != std::string::npos);
        for (const std::string& w : c.second)
        {
            CHECK(msg.find(w) != std::string::npos);
        }
    }
}


TEST_CASE("sphBedProfile: a cloud without sediment needs field and threshold", "[functionObjects][bedProfile][input]")
{
    SPHtest::testCase tc("tutorials/water/damBreak", "foBedWater");
    tc.sphProperties().set("dp", 0.011430);
    tc.sphProperties().set("writeFormats", wordList());
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();

    const std::string msg = SPHtest::ioErrorOf([&]
    {
        SPHtest::makeFunctionObject
        (
            tc, "bed", "type sphBedProfile; direction (1 0 0);"
        )->write();
    });
    INFO(msg);
    CHECK(msg.find("no sediment") != std::string::npos);
    CHECK(msg.find("threshold") != std::string::npos);
    CHECK(msg.find("controlDict") != std::string::npos);

    // With a field of its own it profiles the water (rho >= 0: every particle)
    auto fo = SPHtest::makeFunctionObject
    (
        tc, "water", "type sphBedProfile; direction (1 0 0); field rho; threshold 0;"
    );
    CHECK(fo->write());
}
