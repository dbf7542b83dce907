// sphMeshFields with projection kernel: the integral of alpha.sediment is
// the particles' sediment volume (within 1 %, the bound; exact up
// to the written precision and the clipping, which is reported), alpha
// stays in [0, 1], the particle weights sum to the particle count, and on
// cells half the particle spacing (where binning clips) the particles fill
// the volume of the cells inside the bed.

#include "catch.hpp"
#include "functionObjectsTestTools.H"
#include "mixtureCloud.H"
#include "volFields.H"
#include <cmath>

using namespace Foam;

namespace
{

//- A volScalarField as written in the current time folder
scalarField readCells(const fvMesh& mesh, const word& name)
{
    return volScalarField
    (
        IOobject(name, mesh.time().timeName(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false),
        mesh
    ).primitiveField();
}

//- Sediment and water volumes of the particles
std::pair<scalar, scalar> particleVolumes
(
    const SPH::mixtureCloud& cloud,
    const scalar thickness
)
{
    scalar sediment = 0, water = 0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        const scalar dV = cloud.particleVolume(i)*thickness;
        sediment += cloud.alphaS()[i]*dV;
        water += (1 - cloud.alphaS()[i])*dV;
    }
    return {sediment, water};
}

//- The projected fields of the current write time against the particles
void checkProjection
(
    SPHtest::testCase& tc,
    const SPH::mixtureCloud& cloud,
    const word& name
)
{
    const fvMesh& mesh = tc.mesh();
    const scalarField& V = mesh.V();
    const scalarField alphaS(readCells(mesh, "alpha.sediment"));
    const scalarField alphaW(readCells(mesh, "alpha.water"));
    const scalarField count(readCells(mesh, "sphParticleCount"));

    const auto vol = particleVolumes(cloud, SPHtest::emptyThickness(mesh));
    const scalar sedimentField = sum(alphaS*V);
    const scalar waterField = sum(alphaW*V);

    const auto rows = SPHtest::readRows
    (
        tc.dir()/"postProcessing"/name/"0/sphMeshFields.dat"
    );
    REQUIRE(rows.size() == 1);
    const auto& r = rows[0];   // Time, particle/field/clipped sediment, water

    INFO(name << ": sediment particles " << vol.first << ", field "
        << sedimentField << " (clipped " << r[3] << "); water particles "
        << vol.second << ", field " << waterField << " (clipped " << r[6]
        << "); alpha.sediment in [" << min(alphaS) << ", " << max(alphaS)
        << "], alpha sum max " << max(alphaS + alphaW));

    CHECK(std::abs(sedimentField - vol.first) < 0.01*vol.first);
    // The difference is the clipped volume (and the written precision)
    CHECK(std::abs(sedimentField + r[3] - vol.first) < 1e-6*vol.first);
    CHECK(std::abs(waterField + r[6] - vol.second) < 1e-6*vol.second);
    CHECK(min(alphaS) >= 0);
    CHECK(max(alphaS) <= 1);
    CHECK(min(alphaW) >= 0);
    CHECK(max(alphaS + alphaW) <= 1 + 1e-7);

    // The weights of each particle sum to 1; no weight, no field
    CHECK(std::abs(sum(count) - cloud.nFluid()) < 1e-6*cloud.nFluid());
    forAll(count, celli)
    {
        if (count[celli] == 0)
        {
            CHECK(alphaS[celli] == 0);
            CHECK(alphaW[celli] == 0);
        }
    }
}

} // End anonymous namespace


TEST_CASE("sphMeshFields kernel: settling column on cells of dp", "[functionObjects][meshFields]")
{
    SPHtest::testCase tc("test/cases/settlingColumn", "foMeshFieldsKernel");
    tc.sphProperties().set("writeFormats", wordList());
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    const SPH::mixtureCloud& cloud =
        dynamic_cast<const SPH::mixtureCloud&>(cloudPtr());

    tc.run(cloudPtr.ref(), 0.05, [](const SPH::sphCloud&){});
    REQUIRE(tc.runTime().writeTime());

    auto fo = SPHtest::makeFunctionObject
    (
        tc, "meshFields", "type sphMeshFields; projection kernel; writePrecision 12;"
    );
    REQUIRE(fo->write());

    checkProjection(tc, cloud, "meshFields");

    // The kernel smooths: in the uniform suspension, no cell far from the
    // walls and the surface differs from the particles' mean fraction by
    // more than the particles themselves do
    const scalarField alphaS(readCells(tc.mesh(), "alpha.sediment"));
    scalar aMin = GREAT, aMax = -GREAT;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        aMin = min(aMin, cloud.alphaS()[i]);
        aMax = max(aMax, cloud.alphaS()[i]);
    }
    INFO("particle alpha in [" << aMin << ", " << aMax << "]");
    CHECK(max(alphaS) <= aMax*(1 + 0.05));
}


TEST_CASE("sphMeshFields kernel: a packed bed on cells of dp/2", "[functionObjects][meshFields]")
{
    SPHtest::testCase tc("test/cases/sedimentBed", "foMeshFieldsKernelBed");
    tc.sphProperties().set("writeFormats", wordList());
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    const SPH::mixtureCloud& cloud =
        dynamic_cast<const SPH::mixtureCloud&>(cloudPtr());

    // The seeded state at a write time
    tc.runTime().writeNow();
    REQUIRE(tc.runTime().writeTime());

    auto kernel = SPHtest::makeFunctionObject
    (
        tc, "kernel", "type sphMeshFields; projection kernel; writePrecision 12;"
    );
    REQUIRE(kernel->write());
    checkProjection(tc, cloud, "kernel");

    // The particles fill the tank: in every cell, up to the walls (the
    // kernel is folded back at the sides of the box), the phase fractions
    // add up to 1 within 2 % (the particle volumes differ from dp^2 by the
    // water's compression, < 1 %, and the lattice sums of the kernel)
    const scalarField alphaS(readCells(tc.mesh(), "alpha.sediment"));
    const scalarField alphaW(readCells(tc.mesh(), "alpha.water"));
    const scalar worst = max(mag(alphaS + alphaW - 1));
    INFO("largest |alpha.sediment + alpha.water - 1| " << worst);
    CHECK(worst < 0.02);

    // Binning on the same cells (a quarter of a particle volume each)
    // must clip: the reason for the kernel
    auto binning = SPHtest::makeFunctionObject
    (
        tc, "binning", "type sphMeshFields; writePrecision 12;"
    );
    REQUIRE(binning->write());
    const auto b =
        SPHtest::readRows(tc.dir()/"postProcessing/binning/0/sphMeshFields.dat").at(0);
    INFO("binning: sediment clipped " << b[3] << " of " << b[1]);
    CHECK(b[3] > 0.1*b[1]);
}


TEST_CASE("sphMeshFields: bad projection entries stop with FatalIOError", "[functionObjects][meshFields][input]")
{
    SPHtest::testCase tc("test/cases/settlingColumn", "foMeshFieldsBadInput");
    tc.sphProperties().set("writeFormats", wordList());

    for
    (
        const auto& c
      : std::vector<std::pair<std::string, std::vector<std::string>>>
        {
            {"projection nearest;", {"projection", "nearest", "binning", "kernel"}},
            {"projection kernel; smoothingLength -1;", {"smoothingLength", "> 0"}},
        }
    )
    {
        const std::string msg = SPHtest::ioErrorOf([&]
        {
            SPHtest::makeFunctionObject(tc, "meshFields", "type sphMeshFields; " + c.first);
        });
        INFO(c.first << " -> " << msg);
        REQUIRE_FALSE(msg.empty());
        CHECK(msg.find("controlDict") != std::string::npos);
        for (const std::string& w : c.second)
        {
            CHECK(msg.find(w) != std::string::npos);
        }
    }
}

