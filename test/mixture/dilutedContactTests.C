// The contact stress on diluted sediment beside the grain skeleton
// (dilutedContact reaction, mixtureCloud.H): the diluted neighbours of a
// packed block are pushed away from it by the reaction of the block's
// contact pairs, with the share alpha^s/alphaMinFriction of it (Newton's
// third law across the face, Gauss's theorem for its size); the skeleton's
// own terms are bitwise those without it; without it the diluted grains
// get no contact push; bad input; off costs nothing.

#include "catch.hpp"
#include "testCase.H"
#include "sphTestErrors.H"
#include "mixtureCloud.H"
#include "volFields.H"
#include "OFstream.H"

using namespace Foam;

namespace
{

SPH::mixtureCloud& asMixture(SPH::sphCloud& cloud)
{
    return dynamic_cast<SPH::mixtureCloud&>(cloud);
}

//- Write constant/g of a test case
void setZeroGravity(SPHtest::testCase& tc)
{
    OFstream os(tc.dir()/"constant"/"g");
    os  << "FoamFile { version 2.0; format ascii;"
        << " class uniformDimensionedVectorField; object g; }" << nl
        << "dimensions [0 1 -2 0 0 0 0];" << nl << "value (0 0 0);" << nl;
}

//- Line integral of the kernel across a plane at distance d (2D): the
//  smoothed gradient of a unit step of a field at that plane
scalar kernelAcrossPlane(const SPH::kernel& W, const scalar d, const scalar h)
{
    const label n = 4000;
    const scalar L = 2*h;
    scalar sum = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar y = -L + (i + 0.5)*2*L/n;
        sum += W.W(std::sqrt(d*d + y*y))*2*L/n;
    }
    return sum;
}

// The block of the "[face]" test: packed sediment alpha^s 0.56 (10 x 10
// particles, dp 4 mm), no gravity, water at rest at pressure 0; a strip
// of diluted sediment alpha^s 0.3 (below alphaMinFriction 0.5) three
// particles wide against its right face, clear water elsewhere
const scalar alphaBlock = 0.56, alphaDiluted = 0.3;
const scalar xLo = 0.08, xHi = 0.12, yLo = 0.03, yHi = 0.07;
const scalar stripWidth = 0.012;

bool inBlock(const point& c)
{
    return c.x() > xLo && c.x() < xHi && c.y() > yLo && c.y() < yHi;
}

bool inStrip(const point& c)
{
    return c.x() > xHi && c.x() < xHi + stripWidth && c.y() > yLo && c.y() < yHi;
}

void setBlockAndStrip(SPHtest::testCase& tc, const word& dilutedContact)
{
    setZeroGravity(tc);
    tc.sphProperties().subDict("equationOfState").set("c0", 10.0);
    tc.sphProperties().set("sedimentInitialisation", "given");
    tc.sphProperties().set("dilutedContact", dilutedContact);
    auto alphaS = [](const point& c)
    {
        return inBlock(c) ? alphaBlock : inStrip(c) ? alphaDiluted : 0.0;
    };
    tc.setField("alpha.sediment", alphaS);
    tc.setField("alpha.water", [=](const point& c) { return 1 - alphaS(c); });
}

} // End anonymous namespace


TEST_CASE("the skeleton's contact pairs push the sediment of diluted neighbours (dilutedContact reaction)", "[mixture][physics][face][dilutedContact]")
{
    // One evaluation of the rates with dilutedContact none and reaction.
    // P^s is P0 = P^s(0.56) in the block, 0 in the strip (alpha^s below the
    // onset) and beyond.  Asserted:
    // - none: the strip's grains get no contact push (the non-drag
    //   sediment acceleration is 0 there: no gravity, no water pressure);
    //   this is what fails without the option (the push below is 0);
    // - reaction: every fluid particle of the block and of the clear water
    //   has bitwise the acceleration of none (the skeleton's terms are
    //   unchanged); the strip's first column (distance dp/2 beyond the
    //   step of P^s at the face) is pushed away from the block by the
    //   kernel-smoothed step, P0 Wbar(dp/2)/(alphaMinFriction rho^s)
    //   (the lattice sum differs from the integral by 4 %: tolerance 10 %,
    //   as in "[face]"); the strip's particles farther than the support
    //   2h from the block's last column get nothing; the tangential push
    //   is 0 on the mid rows;
    // - Newton's third law across the face with the share: the force on
    //   the strip's grains of its mid rows is alpha_d/alphaMinFriction
    //   times the reaction of the pairs that push the block's face
    //   inwards, which Gauss's theorem gives as P0/2 per unit length of
    //   the face (the "[face]" test: the pairs across the face push the
    //   block with -(P0 + 0)/2, 0.4955 P0 for the lattice sum; tolerance
    //   2 %); the block feels the same forces whether the strip is there
    //   or clear water (its terms do not depend on it).
    auto makeAndEvaluate = [](SPHtest::testCase& tc)
    {
        autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
        asMixture(cloudPtr.ref()).updateRates();
        return cloudPtr;
    };

    SPHtest::testCase tcNone("test/cases/submergedSlope", "dilutedNone");
    setBlockAndStrip(tcNone, "none");
    autoPtr<SPH::sphCloud> nonePtr = makeAndEvaluate(tcNone);
    const SPH::mixtureCloud& none = asMixture(nonePtr.ref());

    SPHtest::testCase tcOn("test/cases/submergedSlope", "dilutedReaction");
    setBlockAndStrip(tcOn, "reaction");
    autoPtr<SPH::sphCloud> onPtr = makeAndEvaluate(tcOn);
    const SPH::mixtureCloud& on = asMixture(onPtr.ref());

    REQUIRE(none.nFluid() == on.nFluid());
    const scalar dp = on.dp();
    const scalar h = on.h();
    const scalar rhoS = on.sediment().rho();
    const scalar alphaMin = 0.5;    // the case's muI: the default onset

    scalar P0 = 0;
    for (label i = 0; i < on.nFluid(); ++i)
    {
        const scalar alphaI = on.alphaS()[i];
        if (alphaI >= alphaMin) P0 = max(P0, on.Ps()[i]);
        if (alphaI > 0 && alphaI < alphaMin) REQUIRE(on.Ps()[i] == 0);
    }
    REQUIRE(P0 > 100);
    const scalar pushFirst =
        P0*kernelAcrossPlane(on.kern(), 0.5*dp, h)/(alphaMin*rhoS);

    label nChanged = 0, nFirst = 0, nFar = 0, nStripMid = 0;
    scalar maxNoneStrip = 0, minFirst = GREAT, maxFirst = -GREAT;
    scalar maxFar = 0, maxTangential = 0, forceStrip = 0;
    for (label i = 0; i < on.nFluid(); ++i)
    {
        const point& x = on.x()[i];
        const vector& aOn = on.dUsdt()[i];
        const vector& aNone = none.dUsdt()[i];
        // The strip's particles (classified by their alpha^s: the
        // seeding puts rows on its edges)
        const scalar alphaI = on.alphaS()[i];
        if (!(alphaI > 0 && alphaI < alphaMin))
        {
            if (!(aOn == aNone)) ++nChanged;
            continue;
        }
        maxNoneStrip = max(maxNoneStrip, mag(aNone));
        const bool midHeight = x.y() > yLo + 2.5*dp && x.y() < yHi - 2.5*dp;
        if (!midHeight) continue;
        ++nStripMid;
        forceStrip += on.alphaS()[i]*rhoS*on.particleVolume(i)*aOn.x();
        maxTangential = max(maxTangential, std::abs(aOn.y()));
        if (x.x() < xHi + dp)
        {
            minFirst = min(minFirst, aOn.x());
            maxFirst = max(maxFirst, aOn.x());
            ++nFirst;
        }
        if (x.x() - (xHi - 0.5*dp) > 2*h)
        {
            maxFar = max(maxFar, mag(aOn));
            ++nFar;
        }
    }

    // The block's terms do not see alpha^s of its neighbours below the
    // onset: with clear water beyond the face instead of the strip it
    // feels the same contact forces (to the round-off of the neighbours'
    // volumes s + m^f/rho^f), those of the "[face]" test, whose pairs
    // across the face push it inward with P0/2 per unit length (Gauss)
    scalar maxBlockDiff = 0;
    {
        SPHtest::testCase tcClear("test/cases/submergedSlope", "dilutedClear");
        setBlockAndStrip(tcClear, "reaction");
        tcClear.setField("alpha.sediment", [](const point& c) { return inBlock(c) ? alphaBlock : 0.0; });
        tcClear.setField("alpha.water", [](const point& c) { return inBlock(c) ? 1 - alphaBlock : 1.0; });
        autoPtr<SPH::sphCloud> clearPtr = makeAndEvaluate(tcClear);
        const SPH::mixtureCloud& clear = asMixture(clearPtr.ref());
        REQUIRE(clear.nFluid() == on.nFluid());
        for (label i = 0; i < on.nFluid(); ++i)
        {
            if (on.alphaS()[i] >= alphaMin)
            {
                maxBlockDiff =
                    max(maxBlockDiff, mag(clear.dUsdt()[i] - on.dUsdt()[i]));
            }
        }
    }
    const scalar faceHeight = (nStripMid/3)*dp;
    const scalar expectedForce =
        alphaDiluted/alphaMin*0.5*P0*faceHeight;

    INFO("P0 " << P0 << " Pa; none: largest strip |du^s/dt| " << maxNoneStrip
        << "; reaction: particles changed outside the strip " << nChanged
        << ", first strip column du^s/dt.x [" << minFirst << ", " << maxFirst
        << "] m/s2 vs " << pushFirst << ", beyond 2h " << maxFar
        << ", tangential " << maxTangential << "; block strip vs clear "
        << maxBlockDiff << "; force on the strip's mid rows "
        << forceStrip << " N/m vs (alpha_d/alphaMin) P0/2 x height "
        << expectedForce << " N/m");
    REQUIRE(nFirst >= 3);
    REQUIRE(nFar >= 3);
    REQUIRE(nStripMid == 3*nFirst);

    // Without it: no contact push on the diluted grains
    CHECK(maxNoneStrip < 1e-9*pushFirst);

    // With it: the skeleton's and the clear water's terms unchanged, the
    // diluted grains pushed away from the skeleton within the support only
    CHECK(nChanged == 0);
    CHECK(minFirst > 0.9*pushFirst);
    CHECK(maxFirst < 1.1*pushFirst);
    CHECK(maxFar < 1e-9*pushFirst);
    CHECK(maxTangential < 1e-6*pushFirst);
    CHECK(maxBlockDiff < 1e-9*pushFirst);
    CHECK(std::abs(forceStrip/expectedForce - 1) < 0.02);
}


TEST_CASE("dilutedContact: bad input stops with FatalIOError; off costs nothing", "[mixture][input][dilutedContact]")
{
    SECTION("a word other than none or reaction")
    {
        SPHtest::testCase tc("test/cases/submergedSlope", "dilutedBadWord");
        tc.sphProperties().set("dilutedContact", "full");
        SPHtest::checkNames
        (
            SPHtest::ioErrorOf([&]{ tc.makeCloud(); }),
            {"full", "none", "reaction"}
        );
    }
    SECTION("reaction without a sediment stress model")
    {
        SPHtest::testCase tc("test/cases/submergedSlope", "dilutedNoStress");
        tc.sphProperties().set("dilutedContact", "reaction");
        tc.sphProperties().set("sedimentStress", "none");
        SPHtest::checkNames
        (
            SPHtest::ioErrorOf([&]{ tc.makeCloud(); }),
            {"dilutedContact", "reaction", "sedimentStress", "none"}
        );
    }
    SECTION("counted only when named, on the diluted particles")
    {
        for (const word mode : {"none", "reaction"})
        {
            SPHtest::testCase tc("test/cases/submergedSlope", "dilutedCount" + mode);
            setBlockAndStrip(tc, mode);
            autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
            SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
            cloud.updateRates();
            label nDiluted = 0;
            for (label i = 0; i < cloud.nFluid(); ++i)
            {
                const scalar a = cloud.alphaS()[i];
                if (a > 0 && a < 0.5) ++nDiluted;
            }
            REQUIRE(nDiluted > 0);
            const HashTable<double>& counts = cloud.termEvaluations();
            const wordList terms(cloud.activeTerms());
            INFO(mode << ": " << nDiluted << " diluted particles");
            if (mode == "none")
            {
                CHECK_FALSE(counts.found("dilutedContact(reaction)"));
                CHECK_FALSE(terms.found("dilutedContact(reaction)"));
            }
            else
            {
                CHECK(counts.lookup("dilutedContact(reaction)", 0) == nDiluted);
                CHECK(terms.found("dilutedContact(reaction)"));
            }
        }
    }
}
