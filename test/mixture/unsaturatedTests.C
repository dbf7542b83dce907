// The unsaturated pore state of the mixture (poreWater unsaturated,
// mixtureCloud.H): a sand bed in air carries its bulk weight by contact
// stress with atmospheric pore pressure and no seepage; under ponded water
// it is wetted from the top at Green and Ampt's rate, with its sediment and
// water conserved to round-off; bad input; off costs nothing.

#include "catch.hpp"
#include "testCase.H"
#include "sphTestErrors.H"
#include "mixtureCloud.H"
#include "contactStressGradient.H"
#include "greenAmptFront.H"
#include "dragModel.H"
#include "volFields.H"
#include <functional>

using namespace Foam;

namespace
{

SPH::mixtureCloud& asMixture(SPH::sphCloud& cloud)
{
    return dynamic_cast<SPH::mixtureCloud&>(cloud);
}

//- Write the flag field unsaturated.sediment of the start time (the test
//  cases do not carry one): flagAt(cell centre)
template<class FlagAt>
void writeFlag(SPHtest::testCase& tc, const FlagAt& flagAt)
{
    volScalarField flag
    (
        IOobject
        (
            "unsaturated.sediment",
            tc.runTime().timeName(),
            tc.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        tc.mesh(),
        dimensionedScalar(dimless, Zero)
    );
    forAll(flag, celli)
    {
        flag[celli] = flagAt(tc.mesh().C()[celli]);
    }
    flag.write();
}

//- The bed of test/cases/sedimentBed (y < 0.04 m, alpha^s 0.55) with air
//  above it (water: alpha.water 0 there) or the case's water
void setBed(SPHtest::testCase& tc, const bool waterAbove)
{
    const scalar yBed = 0.04;
    tc.setField("alpha.sediment", [=](const point& c) { return c.y() < yBed ? 0.55 : 0.0; });
    tc.setField("alpha.water", [=](const point& c)
    {
        return c.y() < yBed ? 0.45 : (waterAbove ? 1.0 : 0.0);
    });
    writeFlag(tc, [=](const point& c) { return c.y() < yBed ? 1.0 : 0.0; });
    tc.sphProperties().set("poreWater", "unsaturated");
}

//- Highest particle centre holding sediment
scalar bedTop(const SPH::mixtureCloud& c)
{
    scalar top = -GREAT;
    for (label i = 0; i < c.nFluid(); ++i)
    {
        if (c.alphaS()[i] > 0.25) top = max(top, c.x()[i].y());
    }
    return top;
}

} // End anonymous namespace


TEST_CASE("an unsaturated bed in air carries its bulk weight by contact stress, with atmospheric pore pressure and no seepage", "[mixture][unsaturated][physics]")
{
    // 0.04 m of sand (alpha^s 0.55, compacted under its own weight) with
    // air in its pores, nothing above it, 0.5 s.  Atmospheric pore
    // pressure: it starts at 0 and, the bed at rest, stays within 2 % of
    // the bulk weight's pressure at the floor (a hydrostatic start would
    // put 45 % of it in the pore water); the pore water held: u^f = u^s
    // exactly (no seepage: water with its hydrostatic pressure would drain
    // from it, u^f - u^s about 1 mm/s downward); no buoyancy:
    // the skeleton carries the bulk weight,
    //   dP^s/dy = -(alpha^s rho^s + (1 - alpha^s) rho^f) g,
    // 2.2 times the submerged weight alpha^s (rho^s - rho^f) g that a
    // saturated bed carries (tolerance 5 %, as the saturated bed's test).
    // The surface stays (2 % of the depth), nothing is wetted (no free
    // water), sediment and water are conserved to round-off.
    SPHtest::testCase tc("test/cases/sedimentBed", "unsaturatedBedInAir");
    setBed(tc, false);
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());

    const label nUnsat0 = cloud.nUnsaturated();
    REQUIRE(nUnsat0 == cloud.nFluid());
    const scalar top0 = bedTop(cloud);
    const scalar depth = top0 + 0.5*cloud.dp();
    const scalar sediment0 = cloud.sedimentVolume();
    const scalar water0 = cloud.waterMass();

    scalar maxP = 0, maxSlip = 0;
    tc.run
    (
        cloud,
        0.5,
        [&](const SPH::sphCloud&)
        {
            for (label i = 0; i < cloud.nFluid(); ++i)
            {
                maxP = max(maxP, mag(cloud.p()[i]));
                maxSlip = max(maxSlip, mag(cloud.u()[i] - cloud.Us()[i]));
            }
        }
    );

    const Tuple2<scalar, scalar> grad =
        SPHtest::contactStressGradient(cloud, 0.2*depth, 0.7*depth);
    const scalar alpha = grad.second();
    const scalar g = mag(cloud.g());
    const scalar bulk =
        (alpha*cloud.sediment().rho() + (1 - alpha)*cloud.water().rho())*g;
    const scalar submerged =
        alpha*(cloud.sediment().rho() - cloud.water().rho())*g;
    const scalar surfaceMove = bedTop(cloud) - top0;

    WARN("dPs/dy " << grad.first() << " Pa/m, bulk weight " << -bulk
        << " Pa/m (ratio " << -grad.first()/bulk << "; submerged weight "
        << -submerged << "); surface moved " << surfaceMove << " m; max |p| "
        << maxP << ", max |u^f - u^s| " << maxSlip);
    CHECK(maxP < 0.02*bulk*depth);
    CHECK(maxSlip == 0);
    CHECK(std::abs(-grad.first()/bulk - 1) < 0.05);
    CHECK(std::abs(surfaceMove) < 0.02*depth);
    CHECK(cloud.nUnsaturated() == nUnsat0);
    CHECK(std::abs(cloud.sedimentVolume()/sediment0 - 1) < 1e-10);
    CHECK(std::abs(cloud.waterMass()/water0 - 1) < 1e-12);
}


namespace
{

//- Green and Ampt's (1911) front depth under a ponded head H0 without
//  suction: dL/dt = K (H0 + L)/(n L), i.e. t = (n/K)(L - H0 ln(1 + L/H0))
scalar GreenAmptDepth
(
    const scalar t,
    const scalar K,
    const scalar n,
    const scalar H0
)
{
    scalar lo = 0, hi = 1;
    for (label iter = 0; iter < 100; ++iter)
    {
        const scalar L = 0.5*(lo + hi);
        const scalar tL = n/K*(L - H0*std::log(1 + L/H0));
        (tL < t ? lo : hi) = L;
    }
    return 0.5*(lo + hi);
}

//- The ponded bed of the test below, 0.5 s with timeScheme scheme (empty:
//  the case's): its wetted depth against Green and Ampt's, sediment and
//  water conserved
void checkPondedBed(const word& caseName, const word& scheme)
{
    SPHtest::testCase tc("test/cases/sedimentBed", caseName);
    setBed(tc, true);
    if (!scheme.empty())
    {
        tc.sphProperties().set("timeScheme", scheme);
    }
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());

    const scalar dp = cloud.dp();
    const scalar top0 = bedTop(cloud);
    const scalar surface = top0 + 0.5*dp;
    const scalar sediment0 = cloud.sedimentVolume();
    const scalar water0 = cloud.waterMass();
    const label nUnsat0 = cloud.nUnsaturated();
    REQUIRE(nUnsat0 > 0);

    // Darcy's conductivity of the bed from its mean alpha^s
    scalar alpha = 0, nBed = 0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        if (cloud.alphaS()[i] > 0) { alpha += cloud.alphaS()[i]; nBed += 1; }
    }
    alpha /= nBed;
    dictionary phases;
    phases.add("sediment", tc.sphProperties().subDict("sediment"));
    phases.add("water", tc.sphProperties().subDict("water"));
    phases.add("drag", tc.sphProperties().subDict("drag"));
    const SPH::phase sediment(phases, "sediment", SPH::phase::kind::dispersed);
    const SPH::phase water(phases, "water", SPH::phase::kind::continuous);
    autoPtr<SPH::dragModel> drag = SPH::dragModel::New(phases, sediment, water);
    const scalar g = mag(cloud.g());
    const scalar K = sqr(1 - alpha)*water.rho()*g/drag->K(alpha, 0);
    const scalar H0 = 0.08 - surface;

    tc.run(cloud, 0.5, [](const SPH::sphCloud&) {});

    // Wetted depth: the wetted part of the bed's particles times its
    // depth (Green and Ampt's infiltrated volume n L per unit area)
    const label nWetted = nUnsat0 - cloud.nUnsaturated();
    const scalar wettedDepth = surface*nWetted/nBed;
    scalar deepest = 0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        if (cloud.alphaS()[i] > 0.25 && cloud.wetting()[i] >= 1)
        {
            deepest = max(deepest, surface - cloud.x()[i].y() + 0.5*dp);
        }
    }
    const scalar t = tc.runTime().value();
    const scalar L = GreenAmptDepth(t, K, 1 - alpha, H0);

    WARN((scheme.empty() ? word("symplectic") : scheme) << ": K " << K << " m/s, alpha " << alpha << ", H0 " << H0
        << " m: Green-Ampt depth " << L << " m at " << t << " s, wetted "
        << wettedDepth << " m (" << nWetted << " of " << nUnsat0
        << " particles; deepest wetted layer's bottom " << deepest
        << " m)");
    CHECK(wettedDepth >= L - dp);
    CHECK(wettedDepth <= L + 0.5*dp);
    CHECK(cloud.nUnsaturated() > 0);
    // The sediment volume update is the only sink (its clipping at 0):
    // what it clips is what the total lost, to round-off.  None clipped
    // except under Verlet, whose two-step rate overshoots (measured: 1.4e-6
    // of the total at 0.5 s, with and without the wetting carried,
    // doc/notes/wet2.md): less than 1e-3 of one particle's sediment
    CHECK
    (
        std::abs((cloud.sedimentVolume() + cloud.clippedVolume())/sediment0 - 1)
      < 1e-10
    );
    const scalar clipBound = scheme == "Verlet" ? 1e-3/nBed : 1e-10;
    CHECK(std::abs(cloud.clippedVolume()/sediment0) < clipBound);
    CHECK(std::abs(cloud.waterMass()/water0 - 1) < 1e-12);
}

} // End anonymous namespace


TEST_CASE("an unsaturated bed under ponded water is wetted at Green and Ampt's rate, conserving sediment and water", "[mixture][unsaturated][conservation]")
{
    // The bed of the test above under 0.04 m of still water, 0.5 s.  The
    // free water enters from the top: the wetted depth (the wetted share
    // of the bed's particles times the bed's depth: the infiltrated volume
    // per unit area over n) follows Green and Ampt's sharp front
    // under the head H0 = 0.04 m with the Darcy conductivity of the case's
    // drag law at rest, K = (1 - alpha)^2 rho^f g/beta(alpha, 0), built
    // here from the phase dictionaries independently of the cloud, and n =
    // 1 - alpha.  The front is resolved by layers of dp, and a layer counts
    // as wetted once the front has crossed it: the wetted depth lies
    // between L(t) - dp and L(t) + 0.5 dp (the discrete front crosses
    // layer k at (n/(K H0)) dp^2 k(k+1)/2, the continuous one at
    // (n/(K H0)) dp^2 k^2/2: a lag of about dp/2; measured 0.52 dp at
    // 0.5 s, 30 of the 100 particles.  The bound was L - 2 dp while
    // particles stalled just below saturation (the test below): 1.72 dp
    // then, 18 particles, the layers wetted unevenly across the tank's 10
    // columns; doc/notes/wet.md).  Fails for a front at
    // the unit-gradient speed K/n (no layer in 0.5 s, 3.5 dp short) or a
    // particle wetted on contact (the whole bed).  Across the switch nothing is transferred: the sediment volume
    // and the water mass stay to round-off.
    checkPondedBed("unsaturatedBedWetting", word::null);
}


TEST_CASE("the wetting progress crosses 1 in the step that takes it there: no particle stalls just below saturation", "[mixture][unsaturated]")
{
    // The ponded bed of the test above, 0.3 s with the symplectic scheme.
    // A particle whose progress the predictor (half step) takes past 1 is
    // saturated at mid-step; its rate must still be evaluated there, for
    // the corrector integrates omega from its start value with the
    // mid-step rate.  Without it (the mid-step rate 0) the corrector set
    // omega back to its start value, below 1, at every step: the particle
    // stayed unsaturated for good at omega just below 1 (in the barrier
    // dam 18 of its 130 particles at 3 s, omega 0.99997 and the like,
    // doc/notes/wet.md).  Here: no particle with 0 < omega < 1 keeps the
    // same omega over 20 consecutive steps (a particle under a positive
    // head gains dt d omega/dt > 0 every step), and by 0.3 s none is
    // within 1e-3 of 1 without being saturated for more than 20 steps.
    SPHtest::testCase tc("test/cases/sedimentBed", "unsaturatedNoStall");
    setBed(tc, true);
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
    const scalar sediment0 = cloud.sedimentVolume();
    const scalar water0 = cloud.waterMass();

    // By particle id: omega at the last change and the steps since
    Map<scalar> lastOmega;
    Map<label> unchanged;
    label longestStall = 0, nWettedIn = 0;
    const label nUnsat0 = cloud.nUnsaturated();
    tc.run
    (
        cloud,
        0.3,
        [&](const SPH::sphCloud&)
        {
            const scalarField& w = cloud.wetting();
            for (label i = 0; i < cloud.nFluid(); ++i)
            {
                const label id = cloud.id()[i];
                if (!(w[i] > 0 && w[i] < 1))
                {
                    unchanged.erase(id);
                    continue;
                }
                if (lastOmega.found(id) && lastOmega[id] == w[i])
                {
                    const label n = ++unchanged(id, 0);
                    longestStall = max(longestStall, n);
                }
                else
                {
                    unchanged.set(id, 0);
                }
                lastOmega.set(id, w[i]);
            }
        }
    );
    nWettedIn = nUnsat0 - cloud.nUnsaturated();
    WARN("wetted " << nWettedIn << " of " << nUnsat0 << " particles in "
        << tc.runTime().value() << " s; longest run of steps with an "
        << "unchanged omega in (0, 1): " << longestStall);
    REQUIRE(nWettedIn > 0);
    CHECK(longestStall < 20);
    CHECK(std::abs(cloud.sedimentVolume()/sediment0 - 1) < 1e-10);
    CHECK(std::abs(cloud.waterMass()/water0 - 1) < 1e-12);
}


namespace
{

//- The ponded bed with timeScheme scheme (verletSteps 7: Euler steps cross
//  the restart), no output files (a case is never deleted: a Time closes
//  the function-object library it loaded, which OpenFOAM cannot reload)
SPHtest::testCase* pondedBedCase(const word& name, const word& scheme)
{
    auto* tc = new SPHtest::testCase("test/cases/sedimentBed", name);
    setBed(*tc, true);
    tc->sphProperties().set("timeScheme", scheme);
    tc->sphProperties().set("verletSteps", 7);
    tc->sphProperties().set("writeFormats", wordList());
    return tc;
}

//- One step of the solver loop with the case's maxDeltaT
void step(SPHtest::testCase& tc, SPH::sphCloud& cloud)
{
    const scalar maxDeltaT =
        tc.runTime().controlDict().getOrDefault<scalar>("maxDeltaT", GREAT);
    SPH::solveStep(tc.runTime(), cloud, maxDeltaT);
}

//- The names of the state fields of b that differ from a's (bitwise)
std::string stateDifferences
(
    const SPH::mixtureCloud& a,
    const SPH::mixtureCloud& b
)
{
    std::string d;
    if (a.x() != b.x()) d += " x";
    if (a.u() != b.u()) d += " u";
    if (a.rho() != b.rho()) d += " rho";
    if (a.Us() != b.Us()) d += " Us";
    if (a.alphaS() != b.alphaS()) d += " alphaS";
    if (a.wetting() != b.wetting()) d += " wetting";
    return d;
}

} // End anonymous namespace


TEST_CASE("leapfrog and Verlet: the ponded bed wets at Green and Ampt's rate; the wetting rate is carried, a restart continues bitwise", "[mixture][unsaturated][timeScheme][restart]")
{
    // The wetting rate d omega/dt and the wetted length it hands on are
    // left by an evaluation for the update: leapfrog and Verlet reuse an
    // evaluation in the next step, so both are among the fields carried
    // (rateFields, as coefficients: the last evaluation's, not combined)
    // and written with the state.  Without them a restart lost them: the
    // first step after it predicted omega with rate 0 and the wetted
    // length 0.  (Combined as a rate, Verlet's 2 r^n - q^{n-1} of this
    // switch-like rate blew the ponded bed up at 0.30 s: measured,
    // doc/notes/wet2.md.)
    //
    // (1) The ponded bed of the symplectic test, under either scheme,
    // wets within the same lattice lag of Green and Ampt's depth
    // (L - dp .. L + 0.5 dp, 0.5 s); it holds with and without the carry
    // (the rate there is evaluated every step): it guards the schemes'
    // wetting, not the carry.
    // (2) The carry: a state written the step before the first particle
    // is wetted and continued 20 steps past it is the uninterrupted run
    // bitwise, with dwettingdt and wetLengthNext in the state.  Without
    // the carry the files are missing (both schemes) and, under leapfrog,
    // the restarted run differs (x, u, rho, u^s, alpha^s, omega: its
    // predictor does not wet the particle the uninterrupted one wets).
    for (const word scheme : {"leapfrog", "Verlet"})
    {
        INFO(scheme);
        SECTION(std::string(scheme) + ": Green and Ampt")
        {
            checkPondedBed(word("unsaturatedBedWetting_") + scheme, scheme);
        }
        SECTION(std::string(scheme) + ": restart")
        {
            SPHtest::testCase& tcA =
                *pondedBedCase(word("unsaturatedCarryA_") + scheme, scheme);
            autoPtr<SPH::sphCloud> a = tcA.makeCloud();
            const label nUnsat0 = asMixture(a.ref()).nUnsaturated();
            label firstWetted = -1, n = 0;
            while (n < 20000 && (firstWetted < 0 || n < firstWetted + 20))
            {
                step(tcA, a.ref());
                ++n;
                if (firstWetted < 0 && asMixture(a.ref()).nUnsaturated() < nUnsat0)
                {
                    firstWetted = n;
                }
            }
            REQUIRE(firstWetted > 1);
            WARN(scheme << ": first particle wetted in step " << firstWetted
                << " (t " << tcA.runTime().value() << " s at step " << n << ")");

            SPHtest::testCase& tcB =
                *pondedBedCase(word("unsaturatedCarryB_") + scheme, scheme);
            autoPtr<SPH::sphCloud> b = tcB.makeCloud();
            for (label i = 0; i < firstWetted - 1; ++i)
            {
                step(tcB, b.ref());
            }
            b->writeState();
            const fileName dir
            (
                tcB.runTime().timePath()/"uniform/sphState/sphCloud"
            );
            CHECK(isFile(dir/"dwettingdt"));
            CHECK(isFile(dir/"wetLengthNext"));
            b.clear();

            b = tcB.makeCloud();
            REQUIRE(b->restarted());
            CHECK(b->ratesValid());
            for (label i = firstWetted - 1; i < n; ++i)
            {
                step(tcB, b.ref());
            }
            CHECK(stateDifferences(asMixture(a.ref()), asMixture(b.ref())) == "");
            CHECK(asMixture(b.ref()).nUnsaturated() < nUnsat0);
        }
    }
}


TEST_CASE("saturated sand not connected to the free water does not wet the dry sand above it; its wetted length is the path from the free water", "[mixture][unsaturated][physics]")
{
    // The ponded bed with its bottom 3 layers saturated (y < 12 mm) under
    // 7 dry layers, 0.5 s.  A saturated particle's wetted length is the
    // shortest path from the free water through saturated particles
    // (L_a = min_b (L_b + l_ab) inside the sand, 0 in free water): the
    // saturated bottom is not connected to the free water, so its L grows
    // without bound (by about dp a step) and it wets none of the dry sand
    // above it; the dry layers wet from the top at Green and Ampt's rate,
    // as the bed without the saturated bottom (the bound of the test
    // above).  With L = 0 for every particle saturated at the start (the
    // rule before: so the water carried into the barrier dam wetted as its
    // face, doc/notes/wet2.md) the bottom kept L = 0.  The top's wetted
    // particles: L within 10 % of k dp, k their layer from the top (the
    // path's hops are at least dp, the layers a little closer after the
    // lithostatic start's compaction: measured 0.976 .. 1.025).
    SPHtest::testCase tc("test/cases/sedimentBed", "unsaturatedSaturatedBottom");
    setBed(tc, true);
    const scalar yBed = 0.04, yWet = 0.012;
    writeFlag(tc, [=](const point& c) { return c.y() < yBed && c.y() > yWet ? 1.0 : 0.0; });
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
    const scalar dp = cloud.dp();
    const label nDry0 = cloud.nUnsaturated();
    REQUIRE(nDry0 > 0);

    // Start state by particle id: saturated bottom, or layer from the top
    const scalar surface = bedTop(cloud) + 0.5*dp;
    Map<label> layer;
    labelHashSet bottom;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        if (cloud.alphaS()[i] < 0.25) continue;
        if (cloud.wetting()[i] >= 1) bottom.insert(cloud.id()[i]);
        else layer.set(cloud.id()[i], round((surface - cloud.x()[i].y())/dp + 0.5));
    }
    REQUIRE(bottom.size() > 0);

    tc.run(cloud, 0.5, [](const SPH::sphCloud&) {});

    scalar minBottomL = GREAT, worstRatio = 1, bestRatio = 1;
    label deepestWetted = 0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        const label id = cloud.id()[i];
        if (bottom.found(id))
        {
            minBottomL = min(minBottomL, cloud.wetLength()[i]);
        }
        else if (layer.found(id) && cloud.wetting()[i] >= 1)
        {
            const label k = layer[id];
            deepestWetted = max(deepestWetted, k);
            const scalar ratio = cloud.wetLength()[i]/(k*dp);
            worstRatio = max(worstRatio, ratio);
            bestRatio = min(bestRatio, ratio);
        }
    }
    const label nWetted = nDry0 - cloud.nUnsaturated();
    WARN("wetted " << nWetted << " of " << nDry0 << " dry particles, deepest"
        << " layer " << deepestWetted << "; L/(k dp) of the wetted "
        << bestRatio << " .. " << worstRatio << "; least L of the saturated"
        << " bottom " << minBottomL << " m");
    // The bottom's L: more than the dry sand above it (7 layers)
    CHECK(minBottomL > 7*dp);
    // Nothing wetted from below: only the top layers (Green and Ampt's
    // 14.1 mm at 0.5 s, 3.5 dp: at most 4 layers of the 10 columns, no
    // layer deeper than 5 of the 7)
    // (measured without the path rule: 60 of the 70 wetted, down to
    // layer 7, the bottom's L 0; with it 30, layer 3)
    CHECK(nWetted > 0);
    CHECK(nWetted <= 40);
    CHECK(deepestWetted <= 5);
    CHECK(bestRatio >= 0.9);
    CHECK(worstRatio <= 1.1);
}


TEST_CASE("the Green-Ampt front rule: on the lattice the k-th particle wets as the front passes its far edge; an overlapping free-water neighbour wets no faster than one at dp", "[mixture][unsaturated][physics]")
{
    // greenAmptFront.H.  Green and Ampt without suction behind a head H
    // (horizontal front, the head lost over the wetted length):
    // t(L) = n L^2/(2 K H).  The rule on a chain of particles dp apart,
    // each wetted from the previous one (the first from free water, L 0):
    // t_k = sum_j (n/(K H)) (j dp) dp = (n dp^2/(K H)) k(k+1)/2, Green and
    // Ampt's time for the front to pass the particle's far edge (k + 1/2)
    // dp less (n dp^2/(K H))/8: checked to 1e-12 relative for k = 1..40.
    const scalar K = 1.83e-3, n = 0.45, H = 0.12, dp = 0.01;
    const scalar frontSpeed = K/n;
    const scalar unit = n*sqr(dp)/(K*H);
    scalar t = 0, L = 0;
    for (label k = 1; k <= 40; ++k)
    {
        const scalar rate = SPH::greenAmptRate(frontSpeed, H, L, dp, dp);
        t += 1/rate;
        L += SPH::greenAmptCrossing(dp, dp);
        const scalar edge = (k + 0.5)*dp;
        const scalar tGA = n*sqr(edge)/(2*K*H);
        CHECK(std::abs((tGA - t)/unit - 0.125) < 1e-12);
    }
    CHECK(std::abs(L - 40*dp) < 1e-15);

    // The free-water neighbour pressed into the dry particle's cell
    // (|r| < dp: in the barrier dam 45 % of the wetting events by free
    // water) wets it at the lattice neighbour's rate, not as 1/|r|^2
    // (four times as fast at 0.5 dp); beyond dp the rate falls with |r|
    const scalar atDp = SPH::greenAmptRate(frontSpeed, 0.05, 0, dp, dp);
    CHECK(SPH::greenAmptRate(frontSpeed, 0.05, 0, 0.5*dp, dp) == atDp);
    CHECK(SPH::greenAmptRate(frontSpeed, 0.05, 0, 0.1*dp, dp) == atDp);
    CHECK(SPH::greenAmptRate(frontSpeed, 0.05, 0, 1.5*dp, dp) < atDp);
    CHECK(SPH::greenAmptRate(frontSpeed, 0.05, 0.02, dp, dp) < atDp);
    CHECK(SPH::greenAmptCrossing(0.5*dp, dp) == dp);
    // No wetting against the head
    CHECK(SPH::greenAmptRate(frontSpeed, 0, 0, dp, dp) == 0);
    CHECK(SPH::greenAmptRate(frontSpeed, -0.01, 0, dp, dp) == 0);
}


TEST_CASE("poreWater: bad input stops with FatalIOError; saturated, named or not, runs bitwise as before", "[mixture][unsaturated][input]")
{
    {
        SPHtest::testCase tc("test/cases/sedimentBed", "unsaturatedBadWord");
        setBed(tc, true);
        tc.sphProperties().set("poreWater", "dry");
        SPHtest::checkNames
        (
            SPHtest::ioErrorOf([&]{ tc.makeCloud(); }),
            {"poreWater", "dry", "saturated", "unsaturated"}
        );
    }
    {
        SPHtest::testCase tc("test/cases/sedimentBed", "unsaturatedBadFlag");
        setBed(tc, true);
        writeFlag(tc, [](const point& c) { return c.y() < 0.04 ? 0.5 : 0.0; });
        SPHtest::checkNames
        (
            SPHtest::ioErrorOf([&]{ tc.makeCloud(); }),
            {"unsaturated.sediment", "0.5", "0 (saturated) or 1 (unsaturated)"}
        );
    }

    // Off: the same state after 40 steps, bitwise, and no field allocated
    auto stateAfter = [](const bool named, label& nFields)
    {
        SPHtest::testCase tc("test/cases/sedimentBed", named ? "poreNamed" : "poreUnnamed");
        if (named) tc.sphProperties().set("poreWater", "saturated");
        autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
        SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
        for (label step = 0; step < 40; ++step)
        {
            SPH::solveStep(tc.runTime(), cloud, GREAT);
        }
        nFields = cloud.nSedimentFields();
        CHECK(cloud.wetting().empty());
        return List<vector>(SubList<vector>(cloud.Us(), cloud.nFluid()));
    };
    label nNamed = 0, nUnnamed = 0;
    const List<vector> named(stateAfter(true, nNamed));
    const List<vector> unnamed(stateAfter(false, nUnnamed));
    CHECK(nNamed == nUnnamed);
    REQUIRE(named.size() == unnamed.size());
    label nDiffer = 0;
    forAll(named, i)
    {
        if (named[i] != unnamed[i]) ++nDiffer;
    }
    CHECK(nDiffer == 0);
}


TEST_CASE("poreWater unsaturated: the wetting state is restarted exactly; a state without it stops the run", "[mixture][unsaturated][restart]")
{
    SECTION("a state written with the unsaturated pores")
    {
        // The ponded bed after 0.15 s: its top layer wetted, the rest not
        SPHtest::testCase tc("test/cases/sedimentBed", "unsaturatedRestart");
        setBed(tc, true);
        autoPtr<SPH::sphCloud> first = tc.makeCloud();
        tc.run(first.ref(), 0.15, [](const SPH::sphCloud&){});
        first->writeState();
        const SPH::mixtureCloud& a = asMixture(first.ref());
        const scalarField wetting(a.wetting());
        const scalarField alphaS(a.alphaS());
        const label nUnsat = a.nUnsaturated();
        REQUIRE(nUnsat > 0);
        REQUIRE(nUnsat < a.nFluid());
        first.clear();

        autoPtr<SPH::sphCloud> second = tc.makeCloud();
        REQUIRE(second->restarted());
        const SPH::mixtureCloud& b = asMixture(second.ref());
        REQUIRE(b.wetting().size() == wetting.size());
        CHECK(max(mag(b.wetting() - wetting)) == 0);
        CHECK(max(mag(b.alphaS() - alphaS)) == 0);
        CHECK(b.nUnsaturated() == nUnsat);
    }

    SECTION("suctionStress is read on a restart too")
    {
        SPHtest::testCase tc("test/cases/sedimentBed", "unsaturatedRestartSuction");
        setBed(tc, true);
        tc.sphProperties().set("suctionStress", 300.0);
        autoPtr<SPH::sphCloud> first = tc.makeCloud();
        CHECK(asMixture(first.ref()).suctionStress() == 300);
        tc.run(first.ref(), 0.002, [](const SPH::sphCloud&){});
        first->writeState();
        first.clear();

        autoPtr<SPH::sphCloud> second = tc.makeCloud();
        REQUIRE(second->restarted());
        CHECK(asMixture(second.ref()).suctionStress() == 300);
    }

    SECTION("a state written without it")
    {
        SPHtest::testCase tc("test/cases/sedimentBed", "unsaturatedRestartNone");
        autoPtr<SPH::sphCloud> first = tc.makeCloud();
        tc.run(first.ref(), 0.002, [](const SPH::sphCloud&){});
        first->writeState();
        first.clear();

        tc.sphProperties().set("poreWater", "unsaturated");
        const std::string msg = SPHtest::errorOf([&]{ tc.makeCloud(); });
        INFO(msg);
        REQUIRE_FALSE(msg.empty());
        CHECK(msg.find("poreWater unsaturated") != std::string::npos);
        CHECK(msg.find("wetting.sediment") != std::string::npos);
        CHECK(msg.find("missing") != std::string::npos);
    }
}


namespace
{

//- The column of the suction-stress test: sand (alpha^s 0.55, air in its
//  pores) against the left wall of test/cases/submergedSlope, width W,
//  height H, air elsewhere; suctionStress sigmaS (0: the keyword not
//  named).  Runs 0.5 s; returns the largest horizontal displacement of a
//  column particle [m]
scalar columnDisplacement
(
    const word& name,
    const scalar W,
    const scalar H,
    const scalar sigmaS,
    scalar& gammaBulk,
    scalar& mus
)
{
    SPHtest::testCase tc("test/cases/submergedSlope", name);
    tc.sphProperties().set("sedimentInitialisation", "lithostatic");
    tc.sphProperties().set("poreWater", "unsaturated");
    if (sigmaS > 0) tc.sphProperties().set("suctionStress", sigmaS);
    const scalar alpha0 = 0.55;
    auto inColumn = [=](const point& c) { return c.x() < W && c.y() < H; };
    tc.setField("alpha.sediment", [=](const point& c) { return inColumn(c) ? alpha0 : 0.0; });
    tc.setField("alpha.water", [=](const point& c) { return inColumn(c) ? 1 - alpha0 : 0.0; });
    writeFlag(tc, [=](const point& c) { return inColumn(c) ? 1.0 : 0.0; });

    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
    REQUIRE(cloud.nUnsaturated() == cloud.nFluid());
    // Start positions by particle id (the cloud reorders its particles)
    Map<point> x0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        x0.set(cloud.id()[i], cloud.x()[i]);
    }
    scalar alphaMean = 0;
    for (label i = 0; i < cloud.nFluid(); ++i) alphaMean += cloud.alphaS()[i];
    alphaMean /= cloud.nFluid();
    gammaBulk =
        (alphaMean*cloud.sediment().rho() + (1 - alphaMean)*cloud.water().rho())
       *mag(cloud.g());
    mus = tc.sphProperties().subDict("sedimentStress").get<scalar>("mus");

    tc.run(cloud, 0.5, [](const SPH::sphCloud&){});

    scalar maxDx = 0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        maxDx = max(maxDx, cloud.x()[i].x() - x0[cloud.id()[i]].x());
    }
    return maxDx;
}

} // End anonymous namespace


TEST_CASE("suctionStress: a moist vertical face below the depth at which its face yields stands; a cohesionless one and one three times the critical height of a Coulomb wedge fail", "[mixture][unsaturated][physics]")
{
    // The model's skeleton stress is -P^s I + 2 mu^s D, its yield
    // tau = mu(I) (P^s + sigma_s) with the suction stress (Description;
    // Lu and Likos 2006), tau = mu^s |D| the deviator's magnitude.  In 2D
    // ((sigma_1 - sigma_3)/2 = tau, (sigma_1 + sigma_3)/2 = -P^s) this is
    // Mohr-Coulomb's criterion with sin(phi_e) = mus and the cohesion
    // c_e = mus sigma_s/cos(phi_e).
    // - Stands: at a vertical face the horizontal stress vanishes, so the
    //   Rankine state there has P^s = tau = gamma z/2 (gamma the bulk unit
    //   weight, z the depth): the face yields below the depth
    //       z_c = 2 mus sigma_s/(gamma (1 - mus)),
    //   and no point of a face of height H < z_c reaches yield.  Here
    //   z_c = 2 H: every particle moves less than dp/4 in 0.5 s (the
    //   regularised creep at |D| ~ Dsmall tau/tau_y is a fraction of it).
    // - Fails: a Coulomb wedge (Culmann's plane through the toe) of a
    //   vertical face slides above H_c = 4 c_e tan(45 deg + phi_e/2)/gamma
    //   (an upper bound of the critical height); H = 3 H_c here, and
    //   without suction (H_c = 0): the face runs out by more than 2 dp in
    //   0.5 s.
    // The column: 0.04 m wide (10 dp), H 0.06 m (15 dp) against the left
    // wall, in air.
    const scalar W = 0.04, H = 0.06, dp = 0.004;
    scalar gamma = 0, mus = 0;
    const scalar dxNone = columnDisplacement("suctionNone", W, H, 0, gamma, mus);
    const scalar phiE = std::asin(mus);
    const scalar sigmaStand = 2*H*gamma*(1 - mus)/(2*mus);
    const scalar HcPerSigma =
        4*mus/std::cos(phiE)*std::tan(0.25*constant::mathematical::pi + 0.5*phiE)
       /gamma;
    const scalar sigmaFail = H/(3*HcPerSigma);
    scalar g2, m2;
    const scalar dxStand =
        columnDisplacement("suctionStand", W, H, sigmaStand, g2, m2);
    const scalar dxFail =
        columnDisplacement("suctionFail", W, H, sigmaFail, g2, m2);
    WARN("bulk unit weight " << gamma << " N/m3, mus " << mus
        << "; largest x displacement at 0.5 s: cohesionless " << dxNone/dp
        << " dp; sigma_s " << sigmaStand << " Pa (z_c = 2 H) " << dxStand/dp
        << " dp; sigma_s " << sigmaFail << " Pa (H = 3 H_c, H/z_c "
        << H/(2*mus*sigmaFail/(gamma*(1 - mus))) << ") " << dxFail/dp
        << " dp");
    CHECK(dxNone > 2*dp);
    CHECK(dxStand < 0.25*dp);
    CHECK(dxFail > 2*dp);
}


TEST_CASE("suctionStress: bad input stops with FatalIOError", "[mixture][unsaturated][input]")
{
    // Named with poreWater saturated (no menisci: it would do nothing)
    {
        SPHtest::testCase tc("test/cases/submergedSlope", "suctionSaturated");
        tc.sphProperties().set("suctionStress", 500.0);
        SPHtest::checkNames
        (
            SPHtest::ioErrorOf([&]{ tc.makeCloud(); }),
            {"suctionStress", "poreWater unsaturated", "saturated"}
        );
    }
    // Negative
    {
        SPHtest::testCase tc("test/cases/submergedSlope", "suctionNegative");
        tc.sphProperties().set("poreWater", "unsaturated");
        tc.sphProperties().set("suctionStress", -1.0);
        writeFlag(tc, [](const point&) { return 0.0; });
        SPHtest::checkNames
        (
            SPHtest::ioErrorOf([&]{ tc.makeCloud(); }),
            {"suctionStress", "-1"}
        );
    }
}
