// The two-phase mixture cloud: settling against the drag model's analytic
// (hindered) settling velocity, sediment conservation of both forms, the
// water-only path equal to the single-phase engine, bad input.

#include "catch.hpp"
#include "testCase.H"
#include "mixtureCloud.H"
#include "contactStressGradient.H"
#include "volFields.H"
#include "OFstream.H"
#include "Map.H"
#include "coulombWedge.H"
#include "unitConversion.H"
#include <functional>

using namespace Foam;

namespace
{

SPH::mixtureCloud& asMixture(SPH::sphCloud& cloud)
{
    return dynamic_cast<SPH::mixtureCloud&>(cloud);
}

//- Mean slip (u^s - u^f) . up and mean alpha^s over particles with
//  yLo < y < yHi
Tuple2<scalar, scalar> meanSlip
(
    const SPH::mixtureCloud& c,
    const scalar yLo,
    const scalar yHi
)
{
    scalar slip = 0, alpha = 0;
    label n = 0;
    for (label i = 0; i < c.nFluid(); ++i)
    {
        const scalar y = c.x()[i].y();
        if (y > yLo && y < yHi)
        {
            slip += c.Us()[i].y() - c.u()[i].y();
            alpha += c.alphaS()[i];
            ++n;
        }
    }
    return Tuple2<scalar, scalar>(slip/max(n, 1), alpha/max(n, 1));
}

//- The WenYu drag law's steady settling slip at alpha^s, built from the
//  case's phase dictionaries independently of the cloud
scalar WenYuSettling
(
    const dictionary& sphProperties,
    const scalar alpha,
    const vector& g
)
{
    dictionary phases;
    phases.add("sediment", sphProperties.subDict("sediment"));
    phases.add("water", sphProperties.subDict("water"));
    phases.add("drag", "WenYu");
    const SPH::phase sediment(phases, "sediment", SPH::phase::kind::dispersed);
    const SPH::phase water(phases, "water", SPH::phase::kind::continuous);
    autoPtr<SPH::dragModel> drag = SPH::dragModel::New(phases, sediment, water);
    return drag->settlingVelocity(alpha, mag(g));
}

} // End anonymous namespace


TEST_CASE("suspensions settle at the drag model's settling velocity", "[mixture][physics]")
{
    // Column 0.02 x 0.06 m, dp = 2 mm; d = 0.3 mm sand in water.  After
    // 0.15 s the middle of the column (y in [0.015, 0.035] m, below the
    // clear-water front and above the deposit) is a uniform suspension
    // whose slip must equal the drag model's steady slip:
    //   beta(alpha, w) w = alpha (1 - alpha)(rho^s - rho^f) g
    for (const auto& c : {Tuple2<scalar, scalar>(0.01, 0.02),
                          Tuple2<scalar, scalar>(0.1, 0.05),
                          Tuple2<scalar, scalar>(0.3, 0.05)})
    {
        const scalar alpha0 = c.first(), tolerance = c.second();
        DYNAMIC_SECTION("alpha^s = " << alpha0)
        {
            SPHtest::testCase tc("test/cases/settlingColumn", "settling");
            tc.setUniform("alpha.sediment", alpha0);
            tc.setUniform("alpha.water", 1 - alpha0);
            tc.sphProperties().set("drag", "WenYu");
            autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
            SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());

            REQUIRE(cloud.hasSediment());

            tc.run(cloud, 0.15, [](const SPH::sphCloud&){});

            const Tuple2<scalar, scalar> s = meanSlip(cloud, 0.015, 0.035);
            const scalar wSph = -s.first();

            // The same drag law, evaluated independently of the cloud
            const scalar wExact = WenYuSettling(tc.sphProperties(), alpha0, cloud.g());

            // WARN: the figures of doc/validation.md §2.1, read from the log
            WARN("alpha " << alpha0 << " (middle mean " << s.second() << "): SPH slip "
                << wSph << " m/s, model " << wExact << " m/s ("
                << 100*(wSph/wExact - 1) << " %)");
            CHECK(std::abs(s.second() - alpha0) < 0.01*alpha0);
            CHECK(std::abs(wSph - wExact) < tolerance*wExact);
        }
    }
}


TEST_CASE("every time scheme settles at the drag model's settling velocity", "[mixture][physics][timeScheme]")
{
    // The settling of the test above at alpha^s = 0.1 (tolerance 5 %) with
    // the one-evaluation schemes.  Each update starts the implicit drag
    // exchange from the velocities at the start of the update; before, an
    // update from the current state (Euler, and the predictors of
    // symplectic and leapfrog) started it from the water velocity the base
    // class had already advanced, adding the explicit acceleration twice
    // (Euler's slip then erred by -25.7 %, leapfrog's by -0.70 %; now -0.65 %).
    const scalar alpha0 = 0.1;
    for (const word scheme : {"Euler", "leapfrog", "Verlet"})
    {
        DYNAMIC_SECTION("timeScheme " << scheme)
        {
            SPHtest::testCase tc("test/cases/settlingColumn", "settling_" + scheme);
            tc.setUniform("alpha.sediment", alpha0);
            tc.setUniform("alpha.water", 1 - alpha0);
            tc.sphProperties().set("drag", "WenYu");
            tc.sphProperties().set("timeScheme", scheme);
            autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
            SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
            const scalar v0 = cloud.sedimentVolume();

            tc.run(cloud, 0.15, [](const SPH::sphCloud&){});

            const Tuple2<scalar, scalar> s = meanSlip(cloud, 0.015, 0.035);
            const scalar wSph = -s.first();
            const scalar wExact = WenYuSettling(tc.sphProperties(), alpha0, cloud.g());

            INFO(scheme << ": SPH slip " << wSph << " m/s, model " << wExact << " m/s");
            WARN(scheme << ": settling slip " << wSph << " m/s, model " << wExact
                << " m/s (" << 100*(wSph/wExact - 1) << " %)");
            CHECK(std::abs(s.second() - alpha0) < 0.01*alpha0);
            CHECK(std::abs(wSph - wExact) < 0.05*wExact);
            CHECK(std::abs(cloud.sedimentVolume() + cloud.clippedVolume() - v0) < 1e-10*v0);
        }
    }
}


TEST_CASE("implicit drag keeps the acoustic step, explicit drag's step follows the grains' relaxation time", "[mixture][physics][dragIntegration]")
{
    // The settling column (alpha^s 0.1, WenYu) to 0.01 s with fine grains.
    // At these grain Reynolds numbers (< 1e-3) WenYu is Stokes drag, the
    // relaxation time rho^s d^2/(18 rho^f nu) scales with d^2: explicit
    // drag's stability limit takes 4x the steps when d halves.  The
    // implicit exchange is unconditionally stable: its step is the
    // acoustic one, the same for every d.
    auto stepsTo = [](const scalar d, const word& integration)
    {
        SPHtest::testCase tc
        (
            "test/cases/settlingColumn", "dragSteps_" + integration
        );
        tc.setUniform("alpha.sediment", 0.1);
        tc.setUniform("alpha.water", 0.9);
        tc.sphProperties().set("drag", "WenYu");
        tc.sphProperties().subDict("sediment").set("d", d);
        tc.sphProperties().set("dragIntegration", integration);
        autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
        tc.run(cloud.ref(), 0.01, [](const SPH::sphCloud&){});
        return scalar(cloud->nSteps());
    };
    const scalar implicit50 = stepsTo(5e-5, "implicit");
    const scalar implicit10 = stepsTo(1e-5, "implicit");
    const scalar explicit20 = stepsTo(2e-5, "explicit");
    const scalar explicit10 = stepsTo(1e-5, "explicit");
    // WARN: the figures of doc/validation.md §2.3, read from the test log
    WARN("steps to 0.01 s: implicit d 50/10 um " << implicit50 << " / "
        << implicit10 << "; explicit d 20/10 um " << explicit20 << " / "
        << explicit10 << " (ratio " << explicit10/explicit20 << ", d^2: 4)");
    // the acoustic step moves only with the (tiny) settling speed
    CHECK(std::abs(implicit10/implicit50 - 1) < 0.01);
    // d^2 within 10 %: the steps counted include the acoustic ones of the
    // start and a step rounded to reach 0.01 s
    CHECK(std::abs(explicit10/explicit20/4 - 1) < 0.1);
    CHECK(explicit10 > 4*implicit10);
}


TEST_CASE("sediment volume: paper form drifts, conservative form does not", "[mixture][conservation]")
{
    // The conservative form with either pairwise flux (sedimentFlux:
    // Godunov, the default, and meanDrift)
    for (const word form : {"paper", "conservative", "conservativeMeanDrift"})
    {
        DYNAMIC_SECTION(form)
        {
            SPHtest::testCase tc("test/cases/settlingColumn", "conservation");
            // A sediment slab in the upper half: sharp alpha gradients
            tc.setUniform("alpha.sediment", 0.0);
            tc.setUniform("alpha.water", 1.0);
            const bool meanDrift = form == "conservativeMeanDrift";
            tc.sphProperties().set
            (
                "sedimentConservation", meanDrift ? word("conservative") : form
            );
            if (meanDrift) tc.sphProperties().set("sedimentFlux", "meanDrift");
            tc.sphProperties().set("drag", "WenYu");

            // alpha 0.3 above y = 0.03 m
            tc.setField
            (
                "alpha.sediment",
                [](const point& c) { return c.y() > 0.03 ? 0.3 : 0.0; }
            );
            autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
            SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());

            const scalar v0 = cloud.sedimentVolume();
            const scalar water0 = cloud.waterMass();
            tc.run(cloud, 0.05, [](const SPH::sphCloud&){});
            const scalar drift =
                (cloud.sedimentVolume() + cloud.clippedVolume() - v0)/v0;
            const scalar waterDrift = cloud.waterMass()/water0 - 1;
            // WARN: the figures of doc/validation.md §2.2, read from the log
            WARN(form << ": relative water mass drift " << waterDrift);

            WARN(form << ": relative sediment volume drift " << drift
                << " after 0.05 s (clipped " << cloud.clippedVolume()/v0 << ")");
            if (form != "paper")
            {
                CHECK(std::abs(drift) < 1e-10);
                // Each particle keeps its water mass: round-off only
                CHECK(std::abs(waterDrift) < 1e-12);
            }
            else
            {
                // Measured and reported, not bounded: eq. (18) is not
                // antisymmetric.  It must still be a small drift.
                CHECK(std::abs(drift) < 0.05);
            }
        }
    }
}


TEST_CASE("particle shifting carries sediment and water without creating or losing any", "[mixture][conservation][shifting]")
{
    // test/cases/sedimentBed (0.04 x 0.08 m, dp = 4 mm) with the left half
    // of its lower half a packed column (alpha^s 0.55) that slumps into the
    // clear water beside it; Lind's shifting, 0.1 s.
    // Each particle keeps its sediment volume s and water mass m^f through
    // the shift: the totals stay those of the start to round-off, alpha^s
    // stays in [0, alphaMax] and nothing is clipped.  The same run without
    // shifting shows that the shift did move the particles.
    auto collapse = [](SPHtest::testCase& tc, const word& shifting)
    {
        tc.sphProperties().set("sedimentConservation", "conservative");
        tc.sphProperties().set("sedimentInitialisation", "lithostatic");
        tc.sphProperties().set("particleShifting", shifting);
        auto packed = [](const point& c) { return c.x() < 0.02 && c.y() < 0.04; };
        tc.setField("alpha.sediment", [&](const point& c) { return packed(c) ? 0.55 : 0.0; });
        tc.setField("alpha.water", [&](const point& c) { return packed(c) ? 0.45 : 1.0; });
    };

    SPHtest::testCase tc("test/cases/sedimentBed", "shiftingConservation");
    collapse(tc, "Lind");
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
    const scalar v0 = cloud.sedimentVolume();
    const scalar water0 = cloud.waterMass();
    const scalar alphaMax = cloud.sediment().alphaMax();
    scalar worstSediment = 0, worstWater = 0, alphaLo = GREAT, alphaHi = -GREAT;
    tc.run(cloud, 0.1, [&](const SPH::sphCloud&)
    {
        worstSediment = max(worstSediment, std::abs(cloud.sedimentVolume()/v0 - 1));
        worstWater = max(worstWater, std::abs(cloud.waterMass()/water0 - 1));
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            alphaLo = min(alphaLo, cloud.alphaS()[i]);
            alphaHi = max(alphaHi, cloud.alphaS()[i]);
        }
    });
    INFO("largest relative drift: sediment " << worstSediment << ", water "
        << worstWater << "; alpha^s in [" << alphaLo << ", " << alphaHi
        << "]; clipped " << cloud.clippedVolume()/v0);
    WARN("shifting on: largest relative drift: sediment " << worstSediment << ", water "
        << worstWater << "; alpha^s in [" << alphaLo << ", " << alphaHi
        << "]; clipped " << cloud.clippedVolume()/v0);
    CHECK(worstSediment < 1e-12);
    CHECK(worstWater < 1e-12);
    CHECK(cloud.clippedVolume() == 0);
    CHECK(alphaLo >= 0);
    CHECK(alphaHi <= alphaMax);
    CHECK(cloud.termEvaluations().lookup("particleShifting(Lind)", 0) > 0);

    // The positions against a run without shifting, particle by particle
    SPHtest::testCase tcOff("test/cases/sedimentBed", "shiftingConservationOff");
    collapse(tcOff, "none");
    autoPtr<SPH::sphCloud> offPtr = tcOff.makeCloud();
    tcOff.run(offPtr.ref(), 0.1, [](const SPH::sphCloud&){});
    Map<point> xOff;
    for (label i = 0; i < offPtr->nFluid(); ++i) xOff.set(offPtr->id()[i], offPtr->x()[i]);
    scalar largest = 0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        largest = max(largest, mag(cloud.x()[i] - xOff[cloud.id()[i]]));
    }
    // (D = A h |u| dt: the slow slump, cm/s, shifts little -- measured
    // 0.003 dp -- but far more than the round-off by which two runs of the
    // same scene could differ)
    INFO("largest distance to the unshifted run's particle " << largest/cloud.dp() << " dp");
    CHECK(largest > 1e-4*cloud.dp());
}


namespace
{

//- Bed surface per lattice column: top (centre + dp/2) of the highest
//  particle holding alpha^s >= alphaBed
Map<scalar> bedColumns(const SPH::mixtureCloud& c, const scalar alphaBed)
{
    Map<scalar> top;
    for (label i = 0; i < c.nFluid(); ++i)
    {
        if (c.alphaS()[i] < alphaBed) continue;
        const label column = label(floor(c.x()[i].x()/c.dp()));
        const scalar y = c.x()[i].y() + 0.5*c.dp();
        auto iter = top.find(column);
        if (iter.found()) *iter = max(*iter, y); else top.insert(column, y);
    }
    return top;
}

//- Top of the sediment bed: mean of the column tops
scalar bedSurface(const SPH::mixtureCloud& c, const scalar alphaBed)
{
    const Map<scalar> top(bedColumns(c, alphaBed));
    scalar sum = 0;
    forAllConstIters(top, iter) { sum += *iter; }
    return sum/max(top.size(), 1);
}

} // End anonymous namespace


TEST_CASE("a packed bed under still water carries its submerged weight for 2 s", "[mixture][physics][bed]")
{
    // 0.04 m of sand (alpha about 0.53-0.55, compacted under its own
    // weight) under 0.04 m of water in a closed tank, dp = 4 mm, muI
    // stress, GidaspowErgunWenYu drag, conservative form.  At rest the
    // skeleton must carry the submerged weight,
    //   dP^s/dy = -alpha^s (rho^s - rho^f) g,
    // alpha^s must stay <= alphaMax and the surface must not move.
    SPHtest::testCase tc("test/cases/sedimentBed", "bedAtRest");
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());

    const scalar alphaMax = cloud.sediment().alphaMax();
    const scalar alphaBed = 0.25;   // bed particles start above 0.52
    const scalar surface0 = bedSurface(cloud, alphaBed);
    const scalar depth = surface0;  // the bed rests on y = 0
    const scalar sediment0 = cloud.sedimentVolume();
    const scalar water0 = cloud.waterMass();

    scalar maxAlpha = 0;
    tc.run
    (
        cloud,
        2.0,
        [&](const SPH::sphCloud&)
        {
            maxAlpha = max(maxAlpha, max(SubList<scalar>(cloud.alphaS(), cloud.nFluid())));
        }
    );

    // The interior of the bed: away from the floor's and the surface's
    // truncated kernels
    const Tuple2<scalar, scalar> grad =
        SPHtest::contactStressGradient(cloud, 0.2*depth, 0.7*depth);
    const scalar submerged =
        (cloud.sediment().rho() - cloud.water().rho())*mag(cloud.g());
    const scalar expected = -grad.second()*submerged;
    const scalar surfaceMove = bedSurface(cloud, alphaBed) - surface0;

    // WARN: the figures of doc/validation.md §2.4, read from the test log
    WARN("dPs/dy " << grad.first() << " Pa/m, submerged weight " << expected
        << " Pa/m (ratio " << grad.first()/expected << "); surface moved "
        << surfaceMove << " m of " << depth << " m; max alpha " << maxAlpha);
    CHECK(std::abs(grad.first()/expected - 1) < 0.05);
    CHECK(maxAlpha <= alphaMax);
    CHECK(std::abs(surfaceMove) < 0.02*depth);
    // Conserved to round-off, and nothing clipped at 0 or alphaMax
    CHECK(std::abs(cloud.sedimentVolume()/sediment0 - 1) < 1e-10);
    CHECK(std::abs(cloud.clippedVolume()/sediment0) < 1e-10);
    CHECK(std::abs(cloud.waterMass()/water0 - 1) < 1e-12);
}


namespace
{

//- Mean contact pressure of the particles with yLo < y < yHi
scalar meanContactPressure
(
    const SPH::mixtureCloud& c,
    const scalar yLo,
    const scalar yHi
)
{
    scalar sum = 0, n = 0;
    for (label i = 0; i < c.nFluid(); ++i)
    {
        const scalar y = c.x()[i].y();
        if (y <= yLo || y >= yHi) continue;
        sum += c.Ps()[i];
        n += 1;
    }
    return sum/max(n, scalar(1));
}

} // End anonymous namespace


TEST_CASE("the acoustic step follows the mixture's fastest linear wave, not c0 + c_s", "[mixture][stepLimit]")
{
    // The packed bed of the test above (alpha^s 0.53-0.55 under its own
    // weight, c0 = 10 sqrt(g H) = 8.9 m/s, the skeleton's wave speed c_s
    // about 4.7 m/s at its foot).  Linearised about a particle's state,
    // the drag-free modes (u^f, u^s) of the equations the cloud integrates
    // (mixtureCloud.H: water mass and sediment volume of the particle, its
    // water at rho^f = m^f/(DeltaV - s), eqs. 17 and 19) obey
    //   c^2 (u^f, u^s) = M (u^f, u^s),
    //   M = [c0^2, c0^2 a; r c0^2, r c0^2 a + c_s^2],
    // a = alpha/(1 - alpha), r = rho^f/rho^s, c_s^2 = (dP^s/dalpha)/rho^s.
    // The step after an evaluation must be CFL h/(c + |u|max), c the
    // largest over the particles of M's largest eigenvalue's root (built
    // here from the matrix, with the stress model made from the case's
    // dictionary independently of the cloud).  Physics bounds: c at least
    // max(c0, c_s), and at least the equilibrium speed of the mixture with
    // u^f = u^s (the sub-characteristic condition); c0 + c_s, the bound
    // before, overstates it here by more than 10 %.
    SPHtest::testCase tc("test/cases/sedimentBed", "stepLimit");
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
    // One step: its evaluation sets the closures of the next step's bound
    SPH::solveStep(tc.runTime(), cloud, GREAT);

    dictionary phases;
    phases.add("sediment", tc.sphProperties().subDict("sediment"));
    phases.add("water", tc.sphProperties().subDict("water"));
    phases.add("sedimentStress", tc.sphProperties().subDict("sedimentStress"));
    const SPH::phase sediment(phases, "sediment", SPH::phase::kind::dispersed);
    const SPH::phase water(phases, "water", SPH::phase::kind::continuous);
    autoPtr<SPH::sedimentStressModel> stress =
        SPH::sedimentStressModel::New(phases, sediment, water);

    const scalar c0 = cloud.eos().c0(), rhoS = sediment.rho();
    scalar c = 0, csMax = 0, cLocked = 0, cSum = 0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        const scalar alpha = cloud.alphaS()[i];
        const scalar rhoF = cloud.rho()[i];
        const scalar cs2 = stress->pressureModulus(alpha)/rhoS;
        const scalar a = alpha/(1 - alpha), r = rhoF/rhoS;
        const scalar M11 = sqr(c0), M12 = sqr(c0)*a;
        const scalar M21 = r*sqr(c0), M22 = r*sqr(c0)*a + cs2;
        const scalar tr = M11 + M22, det = M11*M22 - M12*M21;
        c = max(c, std::sqrt(0.5*tr + std::sqrt(0.25*sqr(tr) - det)));
        csMax = max(csMax, std::sqrt(cs2));
        cSum = max(cSum, c0 + std::sqrt(cs2));
        const scalar rhoM = alpha*rhoS + (1 - alpha)*rhoF;
        cLocked = max
        (
            cLocked,
            std::sqrt((sqr(c0)*rhoF/(1 - alpha) + alpha*rhoS*cs2)/rhoM)
        );
    }
    const scalar CFL = tc.sphProperties().get<scalar>("CFL");
    const scalar expected = CFL*cloud.h()/(c + cloud.maxSpeed());
    const scalar dt = cloud.deltaT(GREAT);

    INFO("c " << c << " m/s (c0 " << c0 << ", c_s " << csMax << ", c0 + c_s "
        << cSum << ", locked " << cLocked << "); dt " << dt << " expected "
        << expected << " (" << cloud.deltaTLimiter() << ")");
    CHECK(cloud.deltaTLimiter() == "mixture acoustic");
    // The closures are those of the step's evaluation, the state the
    // end of the step: the bed barely moves in one step
    CHECK(std::abs(dt/expected - 1) < 1e-3);
    CHECK(c >= max(c0, csMax));
    CHECK(c >= cLocked);
    CHECK(csMax > 0.3*c0);      // a stiff skeleton: the case tests the sum
    CHECK(cSum > 1.1*c);
}


TEST_CASE("a bed keeps its contact pressure when its pore water is decompressed (contactPacking referenceWater)", "[mixture][physics][bed][contactPacking]")
{
    // The packed bed of the test above, settled for 0.02 s; then the
    // pressure of all the water (pores and above) is lowered by 500 Pa,
    // as where 5 cm of water drain from above a bed, at fixed masses of
    // sediment and water in every particle.  With incompressible water
    // the grains' packing, and so their contact pressure, would not
    // change (Terzaghi: a pore-pressure change moves the total stress, not
    // the contact stress).  The weakly compressible water expands by
    // 500 Pa/c0^2 (0.6 % at c0 = 8.9 m/s), which lowers alpha^s by
    // alpha^s(1 - alpha^s) 0.006 = 0.0016: compressedWater then loses
    // about a fifth of P^s (the law's dlnP^s/dalpha^s is about 150 here);
    // referenceWater keeps it (alpha_c = s/(s + m^f/rho0) is independent
    // of rho^f; what remains is the bed's own motion over 4 steps).
    scalar Ps0[2], Ps1[2];
    const word modes[2] = {"compressedWater", "referenceWater"};
    for (label m = 0; m < 2; ++m)
    {
        SPHtest::testCase tc("test/cases/sedimentBed", "bedDecompressed" + modes[m]);
        tc.sphProperties().set("contactPacking", modes[m]);
        autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
        SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
        const scalar depth = bedSurface(cloud, 0.25);

        tc.run(cloud, 0.02, [](const SPH::sphCloud&) {});
        Ps0[m] = meanContactPressure(cloud, 0.2*depth, 0.7*depth);

        const SPH::equationOfState& eos = cloud.eos();
        scalarField& rho = cloud.rhoRef();
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            rho[i] = eos.rho(eos.p(rho[i]) - 500);
        }
        tc.run(cloud, tc.runTime().value() + 3e-4, [](const SPH::sphCloud&) {});
        Ps1[m] = meanContactPressure(cloud, 0.2*depth, 0.7*depth);
    }

    INFO("mean P^s in the bed before / after the decompression: "
        << modes[0] << " " << Ps0[0] << " / " << Ps1[0] << " Pa, "
        << modes[1] << " " << Ps0[1] << " / " << Ps1[1] << " Pa");
    // Both start from the lithostatic packing: the same contact pressure
    CHECK(std::abs(Ps0[1]/Ps0[0] - 1) < 0.02);
    // The artefact: the decompressed water unloads the skeleton
    CHECK(Ps1[0]/Ps0[0] < 0.9);
    // referenceWater: the contact pressure stays
    CHECK(std::abs(Ps1[1]/Ps0[1] - 1) < 0.02);
}


namespace
{

//- Slope angle [deg] of the least-squares line through the column tops
//  whose height lies between 20 % and 80 % of the highest (the face of
//  the wedge, away from the wall and the toe)
scalar slopeAngle(const Map<scalar>& top, const scalar dp)
{
    scalar hMax = 0;
    forAllConstIters(top, iter) { hMax = max(hMax, *iter); }
    scalar n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    forAllConstIters(top, iter)
    {
        const scalar h = *iter;
        if (h < 0.2*hMax || h > 0.8*hMax) continue;
        const scalar x = (iter.key() + 0.5)*dp;
        n += 1; sx += x; sy += h; sxx += x*x; sxy += x*h;
    }
    const scalar slope = (n*sxy - sx*sy)/(n*sxx - sx*sx);
    return radToDeg(std::atan(-slope));
}

//- The slope case with a wedge of sediment (alpha 0.55 before compaction)
//  against the left wall: given height, face at angle theta
void setWedge
(
    SPHtest::testCase& tc,
    const scalar thetaDeg,
    const scalar height
)
{
    const scalar waterDepth = 0.08;
    const scalar tanTheta = std::tan(degToRad(thetaDeg));
    auto alphaS = [=](const point& c)
    {
        return c.y() < height - c.x()*tanTheta ? 0.55 : 0.0;
    };
    tc.setField("alpha.sediment", alphaS);
    tc.setField
    (
        "alpha.water",
        [=](const point& c) { return c.y() < waterDepth ? 1 - alphaS(c) : 0.0; }
    );
}

} // End anonymous namespace


TEST_CASE("a submerged slope flatter than the friction angle stands, a steeper one fails", "[mixture][physics][slope]")
{
    // muI with mu_s = tan(25 deg); wedges against the left wall under
    // 0.08 m of water, dp = 4 mm; the pressure-scaled viscosity
    // (viscosityRegularisation pressureScaled, the default Dsmall) makes a
    // slope below yield creep at Dsmall r/sqrt(1 - r^2), r =
    // tan(theta)/mus (a 15 deg slope: 0.7 Dsmall).  Asserted: the flat
    // slope keeps its angle (within 2 deg) and moves less than 1 dp in
    // 2 s; the steep one fails (loses more than 10 deg), has come to rest
    // by 2 s (no bed particle, alpha^s >= 0.5, faster than 2 cm/s: less
    // than 1 dp in 0.2 s, where the failing face moves at 5-30 cm/s) and
    // rests within 3 deg of the friction angle.  (With sedimentFlux
    // meanDrift the slumped bed liquefied from 1.2 s on and ran out to
    // 6-9 deg: README, "Submerged slopes".)
    // The bed speed bound, judged on the 40 deg wedge run to 6 s
    // (benchmarks/submergedWedge/Allrun -endTime 6, doc/notes/skeleton.md):
    // the largest |u^s| over particles with alpha^s >= 0.5 does not decay
    // after 2 s but fluctuates between 0.2 and 2.3 cm/s to 6 s, in step
    // with the clear water's spurious currents (largest water speed 0.4-3
    // cm/s in the same snapshots); the fastest "bed" particles are surface
    // particles at alpha^s 0.500-0.518 (P^s 0-4 Pa) carried by that water.
    // The skeleton itself (P^s >= 10 Pa) has a mean speed of 0.4-2 mm/s
    // from 2 s on (11 mm/s at 0.2 s).  The bound is kept at 2 cm/s: it
    // holds at 2 s (1.5-1.9 cm/s measured) but is near the water's noise.
    const scalar frictionAngle = 25;
    const scalar dp = 0.004;

    struct wedgeResult
    {
        scalar angle0, angle1, maxMove, bedSpeed;
    };

    auto largestMove = [](const Map<scalar>& from, const Map<scalar>& to)
    {
        scalar maxMove = 0;
        forAllConstIters(from, iter)
        {
            maxMove = max(maxMove, std::abs(to.lookup(iter.key(), 0) - *iter));
        }
        return maxMove;
    };

    auto runWedge = [&](const word& name, const scalar theta, const scalar height)
    {
        SPHtest::testCase tc("test/cases/submergedSlope", name);
        setWedge(tc, theta, height);
        autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
        SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
        const Map<scalar> top0 = bedColumns(cloud, 0.25);
        tc.run(cloud, 2.0, [](const SPH::sphCloud&){});
        const Map<scalar> top1 = bedColumns(cloud, 0.25);

        scalar bedSpeed = 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            if (cloud.alphaS()[i] >= 0.5)
            {
                bedSpeed = max(bedSpeed, mag(cloud.Us()[i]));
            }
        }
        return wedgeResult
        {
            slopeAngle(top0, dp), slopeAngle(top1, dp),
            largestMove(top0, top1), bedSpeed
        };
    };

    const wedgeResult flat = runWedge("slopeFlat", 15, 0.04);
    const wedgeResult steep = runWedge("slopeSteep", 40, 0.06);

    WARN("15 deg wedge: angle " << flat.angle0 << " -> " << flat.angle1
        << " deg, largest column-top move " << flat.maxMove << " m");
    WARN("40 deg wedge: angle " << steep.angle0 << " -> " << steep.angle1
        << " deg, largest column-top move " << steep.maxMove
        << " m, largest bed sediment speed at 2 s " << steep.bedSpeed << " m/s");

    // A slope steeper than the friction angle does not stand, comes to
    // rest, and rests near the friction angle
    CHECK(steep.angle0 - steep.angle1 > 10);
    CHECK(steep.bedSpeed < 0.02);
    CHECK(std::abs(steep.angle1 - frictionAngle) < 3);

    // A slope flatter than the friction angle stands (before the strain
    // rate ignored clear-water neighbours: 14.6 -> 6.8 deg at 2 s)
    CHECK(std::abs(flat.angle1 - flat.angle0) < 2);
    CHECK(flat.maxMove < dp);
}


namespace
{

//- Write constant/g of a test case
void setGravity(SPHtest::testCase& tc, const vector& g)
{
    OFstream os(tc.dir()/"constant"/"g");
    os  << "FoamFile { version 2.0; format ascii;"
        << " class uniformDimensionedVectorField; object g; }" << nl
        << "dimensions [0 1 -2 0 0 0 0];" << nl << "value " << g << ";" << nl;
}

//- Line integral of the kernel across a plane at distance d from the
//  particle, int W(sqrt(d^2 + y^2)) dy (2D): the smoothed gradient of a
//  unit step of a field at that plane
scalar kernelAcrossPlane(const SPH::kernel& W, const scalar d, const scalar h)
{
    const label n = 4000;
    const scalar L = 2*h;               // the support's radius
    scalar sum = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar y = -L + (i + 0.5)*2*L/n;
        sum += W.W(std::sqrt(d*d + y*y))*2*L/n;
    }
    return sum;
}

} // End anonymous namespace


TEST_CASE("the free face of a packed skeleton is pushed outward by its contact pressure", "[mixture][physics][face]")
{
    // Without gravity, a square block of packed sediment (alpha^s 0.56,
    // 10 x 10 particles, dp = 4 mm) in the middle of a tank full of clear
    // water, water and grains at rest, water pressure 0: one evaluation of
    // the rates.  P^s is P0 = P^s(0.56) in the block and 0 outside, a step
    // at the block's faces (midway between the face particles and the
    // first clear-water ones), so the grains' non-drag acceleration is
    // -grad(P^s)/(alpha^s rho^s):
    // - at a face particle (distance dp/2 from the face) the kernel-smoothed
    //   gradient of the step, P0 Wbar(dp/2)/(alpha^s rho^s) outward, Wbar(d)
    //   the kernel's integral across a plane at distance d (the lattice sum
    //   differs from the integral by 4 % for the cubic spline at
    //   h = 1.2 dp: tolerance 10 %);
    // - the total force on the grains of the block's right half, per unit
    //   length of the face (its mid-height rows), (P0 + 0)/2: the pair
    //   force's interface pressure (P^s_a + P^s_b)/2 with P^s_b = 0 beyond
    //   the face, by Gauss's theorem (the lattice sum gives 0.4955 P0 for
    //   the cubic spline at h = 1.2 dp: tolerance 2 %);
    // - none deep inside (uniform P^s).
    // With the pair-mean alpha^s of the form before, a clear-water
    // neighbour counted as a packed one and the face felt nothing.
    SPHtest::testCase tc("test/cases/submergedSlope", "packedFace");
    setGravity(tc, Zero);
    tc.sphProperties().subDict("equationOfState").set("c0", 10.0);
    tc.sphProperties().set("sedimentInitialisation", "given");
    const scalar alpha0 = 0.56;
    const scalar x0 = 0.08, x1 = 0.12, y0 = 0.03, y1 = 0.07;
    auto inBlock = [=](const point& c)
    {
        return c.x() > x0 && c.x() < x1 && c.y() > y0 && c.y() < y1;
    };
    tc.setField("alpha.sediment", [=](const point& c) { return inBlock(c) ? alpha0 : 0.0; });
    tc.setField("alpha.water", [=](const point& c) { return inBlock(c) ? 1 - alpha0 : 1.0; });

    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
    cloud.updateRates();

    const scalar dp = cloud.dp();
    const scalar rhoS = cloud.sediment().rho();
    scalar P0 = 0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        if (cloud.alphaS()[i] > 0) P0 = max(P0, cloud.Ps()[i]);
    }
    REQUIRE(P0 > 100);

    const scalar faceAccel =
        P0*kernelAcrossPlane(cloud.kern(), 0.5*dp, cloud.h())/(alpha0*rhoS);

    scalar minRight = GREAT, maxRight = -GREAT, minLeft = GREAT, maxLeft = -GREAT;
    scalar maxInterior = 0, maxTangential = 0, forceRight = 0;
    label nRight = 0, nLeft = 0, nInterior = 0;
    const scalar xc = 0.5*(x0 + x1);
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        const point& x = cloud.x()[i];
        if (!inBlock(x)) continue;
        const vector& a = cloud.dUsdt()[i];
        const bool midHeight = x.y() > y0 + 2.5*dp && x.y() < y1 - 2.5*dp;
        if (x.x() > xc && midHeight)
        {
            // alpha^s rho^s V du^s/dt: the force on the particle's grains
            forceRight +=
                cloud.alphaS()[i]*rhoS*cloud.particleVolume(i)*a.x();
        }
        if (midHeight && x.x() > x1 - dp)
        {
            minRight = min(minRight, a.x()); maxRight = max(maxRight, a.x());
            maxTangential = max(maxTangential, std::abs(a.y()));
            ++nRight;
        }
        if (midHeight && x.x() < x0 + dp)
        {
            minLeft = min(minLeft, a.x()); maxLeft = max(maxLeft, a.x());
            maxTangential = max(maxTangential, std::abs(a.y()));
            ++nLeft;
        }
        if (x.x() > x0 + 2.5*dp && x.x() < x1 - 2.5*dp && midHeight)
        {
            maxInterior = max(maxInterior, mag(a));
            ++nInterior;
        }
    }
    // The mid-height rows (away from the corners, where part of the
    // smoothed step lies beyond the top and bottom faces): a straight face
    const scalar faceHeight = nRight*dp;
    const scalar expectedForce = 0.5*P0*faceHeight;

    INFO("P0 " << P0 << " Pa; face particles' du^s/dt . n: right ["
        << minRight << ", " << maxRight << "], left [" << -maxLeft << ", "
        << -minLeft << "] m/s2, smoothed gradient " << faceAccel
        << " m/s2; largest tangential " << maxTangential << "; interior "
        << maxInterior << " m/s2; force on the right half's mid rows " << forceRight
        << " N/m, P0/2 x their height " << expectedForce << " N/m");
    REQUIRE(nRight >= 3);
    REQUIRE(nLeft >= 3);
    REQUIRE(nInterior >= 9);
    CHECK(minRight > 0.9*faceAccel);
    CHECK(maxRight < 1.1*faceAccel);
    CHECK(-maxLeft > 0.9*faceAccel);
    CHECK(-minLeft < 1.1*faceAccel);
    CHECK(maxTangential < 1e-6*faceAccel);
    CHECK(maxInterior < 1e-6*faceAccel);
    CHECK(std::abs(forceRight/expectedForce - 1) < 0.02);
}


namespace
{

//- Mean creep rate du^s/dy of a submerged infinite slope (the slope case's
//  tank, gravity tilted by theta so that the floor is the slope): a layer
//  of sediment of thickness H on the floor, compacted under its own weight,
//  the water's surface normal to g; the tangential sediment velocity of the
//  layer's skeleton (alpha^s >= 0.5) in the middle of the tank
//  (0.08 < x < 0.12 m), averaged per particle row over t1 < t < t2, and the
//  least-squares slope of the row means over the rows inside the layer
//  (the floor's row and the top row left out): over all of them, and over
//  the lower and the upper half
struct creepResult
{
    scalar rate, lowerRate, upperRate, Ptop, Pbottom;
};

creepResult infiniteSlopeCreep
(
    const word& name,
    const scalar tanTheta,
    const scalar H,
    const dictionary& stress,
    const scalar t1,
    const scalar t2
)
{
    SPHtest::testCase tc("test/cases/submergedSlope", name);
    const scalar theta = std::atan(tanTheta);
    setGravity(tc, 9.81*vector(std::sin(theta), -std::cos(theta), 0));
    dictionary stressDict(tc.sphProperties().subDict("sedimentStress"));
    stressDict.remove("nuMax");
    stressDict.merge(stress);
    tc.sphProperties().set("sedimentStress", stressDict);

    // Water surface normal to g: y = yS0 + x tan(theta)
    const scalar yS0 = H + 0.015;
    auto alphaS = [=](const point& c) { return c.y() < H ? 0.55 : 0.0; };
    tc.setField("alpha.sediment", alphaS);
    tc.setField
    (
        "alpha.water",
        [=](const point& c)
        {
            return c.y() < yS0 + c.x()*tanTheta ? 1 - alphaS(c) : 0.0;
        }
    );

    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
    const scalar dp = cloud.dp();
    const label nRows = label(std::round(H/dp));
    List<scalar> sumU(nRows, scalar(0)), sumY(nRows, scalar(0)), n(nRows, scalar(0));
    scalar Ptop = 0, Pbottom = 0;
    const Time& runTime = tc.runTime();

    tc.run(cloud, t2, [&](const SPH::sphCloud&)
    {
        if (runTime.value() < t1) return;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            const point& x = cloud.x()[i];
            if (x.x() < 0.08 || x.x() > 0.12 || cloud.alphaS()[i] < 0.5) continue;
            const label row = label(std::floor(x.y()/dp));
            if (row < 0 || row >= nRows) continue;
            sumU[row] += cloud.Us()[i].x();
            sumY[row] += x.y();
            n[row] += 1;
            if (row == 1) Pbottom = cloud.Ps()[i];
            if (row == nRows - 2) Ptop = cloud.Ps()[i];
        }
    });

    auto fit = [&](const label first, const label last)
    {
        scalar m = 0, sy = 0, su = 0, syy = 0, syu = 0;
        for (label row = first; row <= last; ++row)
        {
            if (n[row] == 0) continue;
            const scalar y = sumY[row]/n[row], u = sumU[row]/n[row];
            m += 1; sy += y; su += u; syy += y*y; syu += y*u;
        }
        return (m*syu - sy*su)/(m*syy - sy*sy);
    };
    const label mid = nRows/2;
    return creepResult
    {
        fit(1, nRows - 2), fit(1, mid), fit(mid - 1, nRows - 2), Ptop, Pbottom
    };
}

} // End anonymous namespace


TEST_CASE("an infinite submerged slope below yield creeps at the regularisation's rate, whatever its contact pressure", "[mixture][physics][creep]")
{
    // Infinite slope tan(theta) = r mus, r = 0.6 (15.6 deg for mus =
    // tan 25 deg), under water, dp = 4 mm; muI with viscosityRegularisation
    // pressureScaled: tau/P^s = tan(theta) at every depth, so the skeleton
    // shears at the uniform rate (sedimentStress regularisationTests)
    //     du/dy = Dsmall r/sqrt(1 - r^2)   (mu(I) ~ mus: I < 1e-4 here)
    // whatever its contact pressure: twice as large with twice Dsmall, the
    // same in the layer's lower and upper half (P^s differs by a factor 3
    // or more between them) and in a layer half as deep.  Dsmall 0.1 and
    // 0.2 1/s (creep 0.075 and 0.15 1/s): well above the particles' own
    // noise, which adds about 0.01 1/s (measured: a 0.02 m layer with
    // Dsmall 0.05 crept at 0.049 against 0.0375 1/s, with 0.1 at 0.085
    // against 0.075).  Tolerance 15 % (20 % for the thin layer and the
    // half layers, 3 and 4 rows): that noise, and the end walls, whose
    // compaction spreads towards the measured middle by the consolidation
    // diffusivity (dP^s/dalpha^s) alpha^s H^2/mu^s.  The constant cap
    // (viscosityRegularisation cap) would give du/dy = tau/(rho^s nuMax),
    // proportional to the depth.
    const scalar mus = std::tan(degToRad(25)), r = 0.6;
    auto stressWith = [](const scalar Ds)
    {
        dictionary d;
        d.add("viscosityRegularisation", word("pressureScaled"));
        d.add("Dsmall", Ds);
        return d;
    };
    const scalar t1 = 0.2, t2 = 0.5;
    const creepResult a = infiniteSlopeCreep("creepA", r*mus, 0.04, stressWith(0.1), t1, t2);
    const creepResult b = infiniteSlopeCreep("creepB", r*mus, 0.04, stressWith(0.2), t1, t2);
    const creepResult c = infiniteSlopeCreep("creepC", r*mus, 0.02, stressWith(0.1), t1, t2);
    const scalar factor = r/std::sqrt(1 - r*r);

    for (const auto& run : {std::make_pair("A: H 0.04 m, Dsmall 0.1", a),
                            std::make_pair("B: H 0.04 m, Dsmall 0.2", b),
                            std::make_pair("C: H 0.02 m, Dsmall 0.1", c)})
    {
        WARN("creep " << run.first << ": du/dy " << run.second.rate << " 1/s (lower half "
            << run.second.lowerRate << ", upper " << run.second.upperRate << "), P^s "
            << run.second.Pbottom << " .. " << run.second.Ptop << " Pa");
    }
    WARN("analytic: " << 0.1*factor << " 1/s (Dsmall 0.1), " << 0.2*factor << " 1/s (0.2)");

    CHECK(a.rate == Approx(0.1*factor).epsilon(0.15));
    CHECK(b.rate == Approx(0.2*factor).epsilon(0.15));
    CHECK(b.rate/a.rate == Approx(2).epsilon(0.15));
    CHECK(c.rate == Approx(0.1*factor).epsilon(0.2));
    // Uniform over the depth: the lower and the upper half alike
    CHECK(a.lowerRate == Approx(a.upperRate).epsilon(0.2));
    CHECK(b.lowerRate == Approx(b.upperRate).epsilon(0.2));
    CHECK(a.Pbottom > 3*a.Ptop);
}


TEST_CASE("a cohesionless vertical face cannot stand: a submerged column slumps at once", "[mixture][physics][face][column]")
{
    // Application I's column (tutorials/sediment/submergedCollapse: 0.1 m
    // wide, 0.08 m high, packed loose at alpha^s 0.53 as the paper's
    // uncompacted column, d 0.3 mm, muI with mus = tan 25 deg) at a coarse
    // resolution, column height/dp = 8 (dp = 10 mm), 0.2 s, twice: with
    // and without the dilatancy (each run sets its own compaction law and
    // dilatancy entry, whatever the tutorial's).
    //
    // Asserted with dilatancy PailhaPouliquen (K 4.09, alphaC 0.585, b
    // 0.31) on the stiff compaction law it needs (tutorials/sediment/
    // dilatantCollapse's: Fr 1000 Pa, alphaMax 0.64, elastic strain under
    // the weight ~0.005): the goal, the toe more than 2 dp out by
    // 0.2 s, and the bound of the model's own statics: the column is
    // looser than the critical packing alphaC, its friction is mu = mus +
    // K (alpha^s - alphaC) (about 0.25, 14 deg) and it contracts when
    // sheared (its weight goes onto the water: weaker still), so its toe
    // moves at least as far as the Coulomb wedge of that friction
    // (wedgeToe below; factor 1.5 as the [dilatancy] test).  The mean
    // structural packing is reported, not asserted: over the particles
    // with alpha^s > 0.3 it includes the face's diluted ones (0.53 ->
    // 0.522 at 0.2 s here); the contraction itself is asserted by the
    // [dilatancy] test.
    //
    // Asserted without it, on the tutorial's law before the dilatancy
    // (Fr 0.05 Pa, alphaMax 0.6: lithostatic compaction to alpha^s ~
    // 0.55): the face fails at once as the Coulomb wedge of mus.  The
    // contact pressure is isotropic and, at rest, lithostatic (P^s = the
    // vertical stress gamma' z, gamma' = alpha^s (rho^s - rho^f) g: no
    // static deviatoric stress in a viscous-regularised rheology), and the
    // friction resists mu P^s on any plane.  A wedge behind the face, cut
    // by a plane through the toe at beta to the horizontal, is pushed along
    // the plane by gamma' H^2 cos(beta)/2 (the P^s on the plane and its
    // weight: together the horizontal push gamma' H^2/2 of the face)
    // against mu gamma' H^2/(2 sin beta): it accelerates along the plane at
    //     a = gamma' tan(beta) (cos(beta) - mu/sin(beta))/rho_mix,
    // largest near beta = 46 deg for mu = tan 25 deg, and its toe moves
    // out by a cos(beta) t^2/2: 3.0 mm in 0.2 s (the added mass of the
    // displaced water neglected, the rate strengthening of mu(I) too: the
    // tolerance is a factor 1.5 either way).  The driving/resisting ratio
    // sin(2 beta)/(2 mus) is only 1.07: without the dilatancy the face
    // fails at once, but slowly, 0.3 dp in 0.2 s at any resolution, and
    // the loose column with it moves more than 3 times as far (Rondon et
    // al. 2011's loose collapse; doc/notes/dilatantI.md).
    const scalar dp = 0.01, t = 0.2;
    const scalar mus = std::tan(degToRad(25)), K = 4.09, alphaC = 0.585;
    struct slump { scalar alpha, moved, sedimentChange, packing0, packing; };
    auto runSlump = [&](const word& name, const bool dilatant)
    {
        SPHtest::testCase tc("tutorials/sediment/submergedCollapse", name);
        dictionary& dict = tc.sphProperties();
        dict.set("dp", dp);
        dictionary& stress = dict.subDict("sedimentStress");
        stress.set("alphaMinFriction", 0.5);
        stress.set("eta", 2);
        stress.set("p", 5);
        if (dilatant)
        {
            dict.subDict("sediment").set("alphaMax", 0.64);
            stress.set("Fr", 1000);
            dictionary dilatancy;
            dilatancy.add("type", "PailhaPouliquen");
            dilatancy.add("K", K);
            dilatancy.add("alphaC", alphaC);
            dilatancy.add("b", 0.31);
            dict.set("dilatancy", dilatancy);
        }
        else
        {
            dict.subDict("sediment").set("alphaMax", 0.6);
            stress.set("Fr", 0.05);
            dict.remove("dilatancy");
        }
        autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
        SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
        auto toe = [&]()
        {
            scalar x = 0;
            for (label i = 0; i < cloud.nFluid(); ++i)
            {
                if (cloud.alphaS()[i] >= 0.3) x = max(x, cloud.x()[i].x() + 0.5*dp);
            }
            return x;
        };
        auto meanPacking = [&]()
        {
            scalar sum = 0;
            label n = 0;
            for (label i = 0; i < cloud.packing().size(); ++i)
            {
                if (cloud.alphaS()[i] > 0.3) { sum += cloud.packing()[i]; ++n; }
            }
            return n ? sum/n : 0.0;
        };
        slump r;
        r.alpha = 0;
        label n = 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            if (cloud.alphaS()[i] > 0.3) { r.alpha += cloud.alphaS()[i]; ++n; }
        }
        r.alpha /= n;
        r.packing0 = meanPacking();
        const scalar toe0 = toe();
        const scalar sediment0 = cloud.sedimentVolume();
        CHECK(toe0 == Approx(0.1).margin(1e-9));
        tc.run(cloud, t, [](const SPH::sphCloud&){});
        r.moved = toe() - toe0;
        r.packing = meanPacking();
        r.sedimentChange = cloud.sedimentVolume()/sediment0 - 1;
        return r;
    };

    // The wedge's largest toe move over beta
    SPHtest::testCase phases("tutorials/sediment/submergedCollapse", "columnSlumpPhases");
    phases.sphProperties().set("dp", dp);
    autoPtr<SPH::sphCloud> phasesCloud = phases.makeCloud();
    const SPH::mixtureCloud& pc = asMixture(phasesCloud.ref());
    auto wedgeToe = [&](const scalar alpha, const scalar mu)
    {
        return SPHtest::coulombWedgeToe
        (
            alpha, mu, t, pc.sediment(), pc.water(), mag(pc.g())
        );
    };

    const slump loose = runSlump("columnSlump", true);
    const scalar muLoose = mus + K*(loose.alpha - alphaC);
    const scalar wedgeLoose = wedgeToe(loose.alpha, muLoose);
    WARN("column with the dilatancy (dp " << dp << " m, mean alpha^s "
        << loose.alpha << ", packing " << loose.packing0 << " -> " << loose.packing
        << ", mu " << muLoose << "): toe moved " << loose.moved << " m ("
        << loose.moved/dp << " dp) at " << t << " s; wedge(mu) " << wedgeLoose
        << " m; goal 2 dp");
    CHECK(loose.moved > 2*dp);
    CHECK(loose.moved > wedgeLoose/1.5);
    CHECK(std::abs(loose.sedimentChange) < 1e-10);

    const slump off = runSlump("columnSlumpNoDilatancy", false);
    const scalar wedgeMus = wedgeToe(off.alpha, mus);
    WARN("column without dilatancy, law Fr 0.05 alphaMax 0.6 (mean alpha^s "
        << off.alpha << "): toe moved " << off.moved << " m (" << off.moved/dp
        << " dp); Coulomb wedge(mus) " << wedgeMus << " m");
    CHECK(off.moved > wedgeMus/1.5);
    CHECK(off.moved < 1.5*wedgeMus);
    CHECK(loose.moved > 3*off.moved);
    CHECK(std::abs(off.sedimentChange) < 1e-10);
}


TEST_CASE("turbulent dispersion spreads a sediment step as an error function", "[mixture][physics][dispersion]")
{
    // Without gravity, a suspension alpha0 = 0.1 above y0 = 0.03 m over
    // clear water, a constant eddy viscosity nu_t = 1e-4 m2/s and
    // sigma_c = 0.5: alpha^s diffuses with D_t = nu_t/sigma_c, so that
    //   alpha(y, t) = alpha0/2 (1 + erf((y - y0)/(2 sqrt(D_t t))))
    // (the walls, 0.03 m away, are 2.1 diffusion lengths from the step at
    // t = 0.25 s: erfc(2.1) = 0.3 % of alpha0 is their effect)
    const scalar alpha0 = 0.1, y0 = 0.03, nut = 1e-4, sigmaC = 0.5;
    const scalar t = 0.25;

    SPHtest::testCase tc("test/cases/settlingColumn", "dispersion");
    {
        OFstream os(tc.dir()/"constant"/"g");
        os  << "FoamFile { version 2.0; format ascii;"
            << " class uniformDimensionedVectorField; object g; }" << nl
            << "dimensions [0 1 -2 0 0 0 0];" << nl << "value (0 0 0);" << nl;
    }
    dictionary& dict = tc.sphProperties();
    dict.subDict("equationOfState").set("c0", 2.0);
    dictionary turbulence;
    turbulence.add("type", "constantEddyViscosity");
    turbulence.add("nut", nut);
    dict.set("turbulence", turbulence);
    dictionary dispersion;
    dispersion.add("type", "SchmidtNumber");
    dispersion.add("sigmaC", sigmaC);
    dict.set("turbulentDispersion", dispersion);
    auto alphaS = [=](const point& c) { return c.y() > y0 ? alpha0 : 0.0; };
    tc.setField("alpha.sediment", alphaS);
    tc.setField("alpha.water", [=](const point& c) { return 1 - alphaS(c); });

    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = asMixture(cloudPtr.ref());
    const scalar v0 = cloud.sedimentVolume();
    tc.run(cloud, t, [](const SPH::sphCloud&){});

    const scalar D = nut/sigmaC;
    scalar maxError = 0;
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        const scalar y = cloud.x()[i].y();
        const scalar exact = 0.5*alpha0*(1 + std::erf((y - y0)/(2*std::sqrt(D*t))));
        maxError = max(maxError, std::abs(cloud.alphaS()[i] - exact));
    }
    // WARN: the figures of doc/validation.md §2.6, read from the test log
    WARN("t " << t << " s: largest |alpha - erf solution| " << maxError << " (alpha0 " << alpha0
        << "); sediment volume drift " << cloud.sedimentVolume()/v0 - 1);
    CHECK(maxError < 0.05*alpha0);
    CHECK(std::abs(cloud.sedimentVolume()/v0 - 1) < 1e-10);
}


TEST_CASE("a water-only scene through the mixture cloud equals the single-phase engine", "[mixture]")
{
    auto runDamBreak = [](const word& cloudType, const word& name)
    {
        SPHtest::testCase tc("tutorials/water/damBreak", name);
        tc.sphProperties().set("dp", 0.05715/10);
        tc.sphProperties().set("cloudType", cloudType);
        if (cloudType == "mixture")
        {
            tc.sphProperties().set("phases", wordList(1, word("water")));
        }
        autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
        tc.run(cloud.ref(), 0.03, [](const SPH::sphCloud&){});
        label nSediment = 0;
        if (cloudType == "mixture")
        {
            nSediment = dynamic_cast<const SPH::mixtureCloud&>(cloud()).nSedimentFields();
        }
        return Tuple2<pointField, label>(pointField(SubList<point>(cloud->x(), cloud->nFluid())), nSediment);
    };

    const auto single = runDamBreak("singlePhase", "waterOnlySingle");
    const auto mixture = runDamBreak("mixture", "waterOnlyMixture");

    REQUIRE(single.first().size() == mixture.first().size());
    CHECK(max(mag(single.first() - mixture.first())) == 0);
    CHECK(mixture.second() == 0);
}


TEST_CASE("a scene evaluates and allocates only the terms it names", "[mixture][terms]")
{
    auto termsOf = [](const SPH::sphCloud& c)
    {
        return c.activeTerms();
    };
    auto joined = [](const wordList& words)
    {
        std::string s;
        for (const word& w : words) s += w + " ";
        return s;
    };

    SECTION("water dam break: no turbulence, no sediment")
    {
        SPHtest::testCase tc("tutorials/water/damBreak", "termsWater");
        tc.sphProperties().set("dp", 0.05715/10);
        autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
        const wordList terms(termsOf(cloud()));
        INFO("active terms " << joined(terms));
        CHECK(terms.found("pressure"));
        CHECK_FALSE(terms.found("turbulence(Smagorinsky)"));
        CHECK(dynamic_cast<const SPH::singlePhaseCloud&>(cloud()).nut().empty());
    }

    SECTION("Smagorinsky named: nut allocated and listed")
    {
        SPHtest::testCase tc("tutorials/water/damBreak", "termsTurbulent");
        tc.sphProperties().set("dp", 0.05715/10);
        tc.sphProperties().set("turbulence", "Smagorinsky");
        autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
        CHECK(termsOf(cloud()).found("turbulence(Smagorinsky)"));
        CHECK(dynamic_cast<const SPH::singlePhaseCloud&>(cloud()).nut().size() == cloud->x().size());
    }

    SECTION("suspension without sediment stress: drag only")
    {
        SPHtest::testCase tc("test/cases/settlingColumn", "termsSuspension");
        autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
        const wordList terms(termsOf(cloud()));
        INFO("active terms " << joined(terms));
        label nDrag = 0;
        for (const word& t : terms)
        {
            if (t.find("drag(") == 0) ++nDrag;
            CHECK(t.find("sedimentStress") == std::string::npos);
            CHECK(t.find("turbulentDispersion") == std::string::npos);
        }
        CHECK(nDrag == 1);
    }
}


TEST_CASE("a term the scene does not name never runs: evaluation counters", "[mixture][terms]")
{
    // Each term's loop counts the particles it evaluates (termEvaluations,
    // printed at the end of a run).  After a few steps every counted term
    // is one the scene lists, every listed term has run, and a term it
    // does not name has no count at all.
    auto runAndCount = []
    (
        SPHtest::testCase& tc,
        const scalar endTime,
        double* fluidParticleSteps = nullptr
    )
    {
        autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
        tc.run(cloud.ref(), endTime, [](const SPH::sphCloud&){});
        if (fluidParticleSteps)
        {
            *fluidParticleSteps = double(cloud->nFluid())*cloud->nSteps();
        }
        const wordList terms(cloud->activeTerms());
        const HashTable<double>& counts = cloud->termEvaluations();
        std::string listed, counted;
        for (const word& t : terms) listed += t + " ";
        for (const word& t : counts.sortedToc()) counted += t + " ";
        INFO("active: " << listed << "; counted: " << counted);
        CHECK(counts.size() == terms.size());
        for (const word& t : terms)
        {
            CHECK(counts.lookup(t, 0) > 0);
        }
        return HashTable<double>(counts);
    };
    auto hasKind = [](const HashTable<double>& counts, const std::string& kind)
    {
        for (const word& t : counts.toc())
        {
            if (t.find(kind) == 0) return true;
        }
        return false;
    };

    SECTION("water dam break: the water terms only")
    {
        SPHtest::testCase tc("tutorials/water/damBreak", "countsWater");
        tc.sphProperties().set("dp", 0.05715/10);
        const HashTable<double> counts = runAndCount(tc, 0.002);
        CHECK(counts.found("pressure"));
        CHECK_FALSE(hasKind(counts, "turbulence"));
        CHECK_FALSE(hasKind(counts, "drag"));
        CHECK_FALSE(hasKind(counts, "sedimentStress"));
    }

    SECTION("particle shifting: counted only when named")
    {
        SPHtest::testCase tc("tutorials/water/damBreak", "countsShifting");
        tc.sphProperties().set("dp", 0.05715/10);
        tc.sphProperties().set("particleShifting", "none");
        const HashTable<double> off = runAndCount(tc, 0.002);
        CHECK_FALSE(hasKind(off, "particleShifting"));

        SPHtest::testCase tcOn("tutorials/water/damBreak", "countsShiftingOn");
        tcOn.sphProperties().set("dp", 0.05715/10);
        dictionary shifting;
        shifting.add("type", "Lind");
        tcOn.sphProperties().set("particleShifting", shifting);
        double fluidParticleSteps = 0;
        const HashTable<double> on =
            runAndCount(tcOn, 0.002, &fluidParticleSteps);
        // one pass per step over every fluid particle, whatever the number
        // of rate evaluations the time scheme takes per step
        CHECK(on.lookup("particleShifting(Lind)", 0) > 0);
        CHECK(on.lookup("particleShifting(Lind)", 0) == fluidParticleSteps);
    }

    SECTION("packed bed: contact stresses counted where grains touch")
    {
        SPHtest::testCase tc("test/cases/sedimentBed", "countsBed");
        const HashTable<double> counts = runAndCount(tc, 0.002);
        const double nDrag = counts.lookup("drag(GidaspowErgunWenYu)", 0);
        const double nStress = counts.lookup("sedimentStress(muI)", 0);
        // the bed fills part of the tank: stresses on fewer particles than
        // the drag (evaluated on every particle)
        CHECK(nStress > 0);
        CHECK(nStress < nDrag);
        CHECK_FALSE(hasKind(counts, "turbulentDispersion"));
    }
}


TEST_CASE("bad two-phase input stops with FatalIOError", "[mixture][input]")
{
    auto errorOf = [](const std::function<void(SPHtest::testCase&)>& change)
    {
        SPHtest::testCase tc("test/cases/settlingColumn", "mixtureBadInput");
        change(tc);
        return SPHtest::ioErrorOf([&]{ tc.makeCloud(); });
    };
    using SPHtest::checkNames;

    checkNames(errorOf([](SPHtest::testCase& tc){ tc.setUniform("alpha.sediment", 0.7); }),
        {"alpha.sediment", "0.7", "alphaMax"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.setUniform("alpha.sediment", -0.1); }),
        {"alpha.sediment", "-0.1", "alphaMax"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.sphProperties().subDict("sediment").set("d", 0); }),
        {"d", "allowed range"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.sphProperties().subDict("sediment").set("alphaMax", 1.2); }),
        {"alphaMax", "1.2"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.sphProperties().set("drag", "Stokes"); }),
        {"drag", "Stokes", "SchillerNaumann", "WenYu", "Ergun"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.sphProperties().remove("drag"); }),
        {"drag"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.sphProperties().set("sedimentStress", "Bagnold"); }),
        {"sedimentStress", "Bagnold", "muI", "none"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.sphProperties().set("phases", wordList({"sediment", "air"})); }),
        {"phases", "water"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.sphProperties().set("dragIntegration", "semiImplicit"); }),
        {"semiImplicit", "implicit", "explicit"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.sphProperties().set("contactPacking", "incompressible"); }),
        {"incompressible", "compressedWater", "referenceWater"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.sphProperties().set("turbulence", "kEpsilon"); }),
        {"turbulence", "kEpsilon", "Smagorinsky", "laminar"});
    checkNames(errorOf([](SPHtest::testCase& tc){ tc.sphProperties().set("turbulentDispersion", "Burns"); }),
        {"turbulentDispersion", "Burns", "SchmidtNumber", "none"});
    checkNames(errorOf([](SPHtest::testCase& tc)
        {
            dictionary d; d.add("type", "SchmidtNumber"); d.add("sigmaC", 0.5);
            tc.sphProperties().set("turbulentDispersion", d);
        }),
        {"turbulentDispersion", "turbulence", "laminar", "Smagorinsky"});
    checkNames(errorOf([](SPHtest::testCase& tc)
        {
            tc.sphProperties().set("sedimentConservation", "paper");
            tc.sphProperties().set("sedimentFlux", "meanDrift");
        }),
        {"sedimentFlux", "meanDrift", "paper", "conservative"});
    checkNames(errorOf([](SPHtest::testCase& tc)
        {
            tc.sphProperties().set("turbulence", "Smagorinsky");
            dictionary d; d.add("type", "SchmidtNumber");
            tc.sphProperties().set("turbulentDispersion", d);
        }),
        {"sigmaC"});
    checkNames(errorOf([](SPHtest::testCase& tc)
        {
            dictionary d; d.add("type", "Smagorinsky"); d.add("Cs", -0.1);
            tc.sphProperties().set("turbulence", d);
        }),
        {"Cs", "-0.1"});
}
