// Dilatancy in the mixture (dilatancy PailhaPouliquen,
// tutorials/sediment/dilatantCollapse): a loose and a dense column of the
// same sand under water, at a coarse resolution.

#include "catch.hpp"
#include "testCase.H"
#include "sphTestErrors.H"
#include "mixtureCloud.H"
#include "unitConversion.H"
#include "coulombWedge.H"
#include "OFstream.H"
#include "DynamicList.H"

using namespace Foam;

namespace
{

//- A cloud of the case run to t with its state written: the first half of
//  every restart test below
autoPtr<SPH::sphCloud> cloudWithStateAt(SPHtest::testCase& tc, const scalar t)
{
    autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
    tc.run(cloud.ref(), t, [](const SPH::sphCloud&){});
    cloud->writeState();
    return cloud;
}

//- The tutorial's column: 0.1 m wide, 0.08 m high, in water 0.1 m deep
constexpr scalar columnWidth = 0.1, columnHeight = 0.08, waterDepth = 0.1;

struct columnRun
{
    scalar alpha0;      //!< mean alpha^s of the column at the start
    scalar packing0;    //!< mean structural packing at the start
    scalar moved;       //!< toe displacement [m]
    scalar excessP;     //!< mean excess pore pressure, lower half [Pa]
    scalar meanPacking; //!< mean structural packing at the end
    scalar sedimentChange;
    label dilatancyCount;
};

//- The column at packing alpha (given, or the tutorial's 0.55), dilatancy
//  on or off, run to t at dp; the excess pore pressure is sampled at
//  tPressure
columnRun runColumn
(
    const word& name,
    const scalar alpha,
    const bool dilatancy,
    const scalar dp,
    const scalar t,
    const scalar tPressure
)
{
    SPHtest::testCase tc("tutorials/sediment/dilatantCollapse/case", name);
    tc.sphProperties().set("dp", dp);
    if (!dilatancy)
    {
        tc.sphProperties().set("dilatancy", word("none"));
    }
    auto inColumn = [](const point& c)
    {
        return c.x() < columnWidth && c.y() < columnHeight;
    };
    tc.setField("alpha.sediment", [&](const point& c)
    {
        return inColumn(c) ? alpha : 0.0;
    });
    tc.setField("alpha.water", [&](const point& c)
    {
        return inColumn(c) ? 1 - alpha : (c.y() < waterDepth ? 1.0 : 0.0);
    });

    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    SPH::mixtureCloud& cloud = dynamic_cast<SPH::mixtureCloud&>(cloudPtr.ref());

    auto toe = [&]()
    {
        scalar x = 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            if (cloud.alphaS()[i] >= 0.3) x = max(x, cloud.x()[i].x() + 0.5*dp);
        }
        return x;
    };
    auto meanOverColumn = [&](const scalarField& f)
    {
        scalar sum = 0;
        label n = 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            if (cloud.alphaS()[i] >= 0.3) { sum += f[i]; ++n; }
        }
        return sum/max(n, 1);
    };
    // p - rho^f |g| (h - y) over the sediment in the lower half of the
    // column, h the top of the fluid
    auto excessPorePressure = [&]()
    {
        scalar top = 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            top = max(top, cloud.x()[i].y() + 0.5*dp);
        }
        const scalar rhoF = cloud.water().rho(), g = mag(cloud.g());
        scalar sum = 0;
        label n = 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            const scalar y = cloud.x()[i].y();
            if (cloud.alphaS()[i] >= 0.3 && y < 0.5*columnHeight)
            {
                sum += cloud.p()[i] - rhoF*g*(top - y);
                ++n;
            }
        }
        return sum/max(n, 1);
    };

    columnRun r;
    r.alpha0 = meanOverColumn(cloud.alphaS());
    r.packing0 = dilatancy ? meanOverColumn(cloud.packing()) : 0;
    const scalar toe0 = toe();
    const scalar sediment0 = cloud.sedimentVolume();
    tc.run(cloud, tPressure, [](const SPH::sphCloud&){});
    r.excessP = excessPorePressure();
    tc.run(cloud, t, [](const SPH::sphCloud&){});
    r.moved = toe() - toe0;
    r.meanPacking = dilatancy ? meanOverColumn(cloud.packing()) : 0;
    r.sedimentChange = cloud.sedimentVolume()/sediment0 - 1;
    r.dilatancyCount =
        label(cloud.termEvaluations().lookup("dilatancy(PailhaPouliquen)", 0));
    CHECK(dilatancy == !cloud.packing().empty());
    return r;
}

//- Toe displacement of the Coulomb wedge (coulombWedge.H) of this test's
//  columns (gravity 9.81 m/s^2)
scalar wedgeToe
(
    const scalar alpha,
    const scalar mu,
    const scalar t,
    const SPH::phase& sediment,
    const SPH::phase& water
)
{
    return SPHtest::coulombWedgeToe(alpha, mu, t, sediment, water, 9.81);
}

} // End anonymous namespace


TEST_CASE("dilatancy: a loose column flows, a dense one of the same sand holds", "[mixture][physics][dilatancy]")
{
    // tutorials/sediment/dilatantCollapse/case at a coarse resolution:
    // column height/dp = 8 (dp = 10 mm), 0.2 s.  The loose column (packing
    // 0.55) is looser than the critical packing alphaC = 0.585: tan(psi) <
    // 0 weakens it at once and it contracts (its contact pressure goes
    // onto the water: positive excess pore pressure).  The dense one (0.60)
    // has tan(psi) > 0 and must dilate to shear: its pore pressure falls
    // below hydrostatic and holds it.
    //
    // Bounds from the model's own statics (the Coulomb wedge of the [column]
    // test, friction mu on any plane through the toe, the added mass of the
    // water neglected):
    // - loose: mu = mus + K (alpha^s - alphaC) ~ 0.33 (18 deg); its wedge
    //   is a lower bound of its toe's move (the contraction only weakens
    //   it further): asserted moved > wedge(mu_loose)/1.5 (the factor of
    //   the [column] test);
    // - dense: mu = mus + K (alpha^s - alphaC) ~ 0.55 > 1/2: no wedge can
    //   fail (sin(2 beta)/(2 mu) < 1), and the dilation adds the pore
    //   pressure's hold: asserted moved < wedge(mus)/1.5 (a third less
    //   than the column without dilatancy slumps), the elastic settling
    //   and spray only;
    // - the loose toe moves more than 3 times the dense one's (the
    //   observable of Rondon et al. 2011);
    // - with dilatancy none the lithostatic initialisation forgets the
    //   packing: the two columns are the same (toes within 0.05 dp).
    const scalar dp = 0.01, t = 0.2, tP = 0.1;
    const scalar mus = std::tan(degToRad(25)), K = 4.09, alphaC = 0.585;

    const columnRun loose = runColumn("dilatancyLoose", 0.55, true, dp, t, tP);
    const columnRun dense = runColumn("dilatancyDense", 0.60, true, dp, t, tP);

    // The phases of the case, for the wedge
    SPHtest::testCase tc("tutorials/sediment/dilatantCollapse/case", "dilatancyPhases");
    tc.sphProperties().set("dp", dp);
    autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
    const SPH::mixtureCloud& c = dynamic_cast<const SPH::mixtureCloud&>(cloudPtr());

    const scalar muLoose = mus + K*(loose.alpha0 - alphaC);
    const scalar muDense = mus + K*(dense.alpha0 - alphaC);
    const scalar wedgeLoose = wedgeToe(loose.alpha0, muLoose, t, c.sediment(), c.water());
    const scalar wedgeMus = wedgeToe(dense.alpha0, mus, t, c.sediment(), c.water());

    WARN("loose: alpha^s " << loose.alpha0 << " (packing " << loose.packing0
        << " -> " << loose.meanPacking << "), mu " << muLoose << ", toe moved "
        << loose.moved << " m (" << loose.moved/dp << " dp; wedge " << wedgeLoose
        << " m), excess pore pressure " << loose.excessP << " Pa at " << tP << " s");
    WARN("dense: alpha^s " << dense.alpha0 << " (packing " << dense.packing0
        << " -> " << dense.meanPacking << "), mu " << muDense << ", toe moved "
        << dense.moved << " m (" << dense.moved/dp << " dp; wedge at mus "
        << wedgeMus << " m), excess pore pressure " << dense.excessP << " Pa at "
        << tP << " s");

    CHECK(loose.packing0 == Approx(0.55).margin(1e-9));
    CHECK(dense.packing0 == Approx(0.60).margin(1e-9));
    CHECK(muDense > 0.5);
    CHECK(loose.moved > wedgeLoose/1.5);
    CHECK(dense.moved < wedgeMus/1.5);
    CHECK(loose.moved > 3*dense.moved);
    // the loose packing contracted, the dense one dilated
    CHECK(loose.meanPacking > loose.packing0);
    CHECK(dense.meanPacking < dense.packing0);
    // pore pressure: above hydrostatic in the contracting column, below it
    // in the dilating one
    CHECK(loose.excessP > 0);
    CHECK(dense.excessP < 0);
    CHECK(std::abs(loose.sedimentChange) < 1e-10);
    CHECK(std::abs(dense.sedimentChange) < 1e-10);
    CHECK(loose.dilatancyCount > 0);

    // Without the model the packing is forgotten: the same column twice
    const columnRun looseOff = runColumn("noDilatancyLoose", 0.55, false, dp, t, tP);
    const columnRun denseOff = runColumn("noDilatancyDense", 0.60, false, dp, t, tP);
    WARN("dilatancy none: toes moved " << looseOff.moved << " (0.55), "
        << denseOff.moved << " m (0.60)");
    CHECK(std::abs(looseOff.moved - denseOff.moved) < 0.05*dp);
    CHECK(looseOff.dilatancyCount == 0);
    CHECK(denseOff.dilatancyCount == 0);
}


TEST_CASE("dilatancy none or absent allocates and evaluates nothing of it", "[mixture][terms][dilatancy]")
{
    // The packed bed (muI) a few steps: absent, none and PailhaPouliquen.
    // Off: no packing field (empty), the same count of sediment fields as
    // the case without the entry, no term listed or counted.  On: the
    // packing (and its rate; its start value once a step is stored)
    // allocated, the term listed and counted where grains touch.
    struct result
    {
        label nFields, packingSize, nParticles;
        bool listed;
        double count, stressCount;
    };
    auto runBed = [](const word& name, const word& dilatancy)
    {
        SPHtest::testCase tc("test/cases/sedimentBed", name);
        if (dilatancy == "PailhaPouliquen")
        {
            dictionary d;
            d.add("type", dilatancy);
            tc.sphProperties().set("dilatancy", d);
        }
        else if (dilatancy.size())
        {
            tc.sphProperties().set("dilatancy", dilatancy);
        }
        autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
        tc.run(cloudPtr.ref(), 0.002, [](const SPH::sphCloud&){});
        const SPH::mixtureCloud& c =
            dynamic_cast<const SPH::mixtureCloud&>(cloudPtr());
        result r;
        r.nFields = c.nSedimentFields();
        r.packingSize = c.packing().size();
        r.nParticles = c.x().size();
        r.listed = c.activeTerms().found("dilatancy(PailhaPouliquen)");
        r.count = c.termEvaluations().lookup("dilatancy(PailhaPouliquen)", 0);
        r.stressCount = c.termEvaluations().lookup("sedimentStress(muI)", 0);
        bool anyDilatancy = false;
        for (const word& t : c.termEvaluations().toc())
        {
            if (t.find("dilatancy") == 0) anyDilatancy = true;
        }
        CHECK(anyDilatancy == (dilatancy == "PailhaPouliquen"));
        return r;
    };

    const result absent = runBed("dilatancyAbsent", "");
    const result none = runBed("dilatancyNone", "none");
    const result on = runBed("dilatancyOn", "PailhaPouliquen");

    for (const result& off : {absent, none})
    {
        CHECK(off.packingSize == 0);
        CHECK_FALSE(off.listed);
        CHECK(off.count == 0);
    }
    CHECK(none.nFields == absent.nFields);

    CHECK(on.packingSize == on.nParticles);
    CHECK(on.listed);
    // the packing's rate is evaluated exactly where the contact stresses are
    CHECK(on.count > 0);
    CHECK(on.count == on.stressCount);
    // alpha_0, its rate and its start value: three fields more
    CHECK(on.nFields == absent.nFields + 3);
}


TEST_CASE("dilatancy: the structural packing is restarted exactly; a state without it stops the run", "[mixture][dilatancy][restart]")
{
    auto withDilatancy = [](SPHtest::testCase& tc)
    {
        dictionary d;
        d.add("type", word("PailhaPouliquen"));
        tc.sphProperties().set("dilatancy", d);
    };

    SECTION("a state written with the dilatancy")
    {
        SPHtest::testCase tc("test/cases/sedimentBed", "dilatancyRestart");
        withDilatancy(tc);
        autoPtr<SPH::sphCloud> first = cloudWithStateAt(tc, 0.004);
        const SPH::mixtureCloud& a =
            dynamic_cast<const SPH::mixtureCloud&>(first());
        const scalarField packing(a.packing());
        const scalarField alphaS(a.alphaS());
        first.clear();

        autoPtr<SPH::sphCloud> second = tc.makeCloud();
        REQUIRE(second->restarted());
        const SPH::mixtureCloud& b =
            dynamic_cast<const SPH::mixtureCloud&>(second());
        REQUIRE(b.packing().size() == packing.size());
        CHECK(max(mag(b.packing() - packing)) == 0);
        CHECK(max(mag(b.alphaS() - alphaS)) == 0);
    }

    SECTION("a state written without it")
    {
        SPHtest::testCase tc("test/cases/sedimentBed", "dilatancyRestartNone");
        autoPtr<SPH::sphCloud> first = cloudWithStateAt(tc, 0.002);
        first.clear();

        withDilatancy(tc);
        const std::string msg = SPHtest::errorOf([&]{ tc.makeCloud(); });
        INFO(msg);
        REQUIRE_FALSE(msg.empty());
        CHECK(msg.find("dilatancy PailhaPouliquen") != std::string::npos);
        CHECK(msg.find("packing.sediment") != std::string::npos);
        CHECK(msg.find("missing") != std::string::npos);
    }
}


TEST_CASE("dilatancy porePressure consolidation: a suction in a bed drains through its face at Terzaghi's rate, the total stress unchanged", "[mixture][physics][dilatancy][consolidation]")
{
    // Terzaghi's consolidation of a layer of height h, impermeable floor,
    // drained top, uniform initial excess pore pressure p0: the mean
    // excess pressure decays as sum_m 2/M^2 exp(-M^2 c_v t/h^2),
    // M = (2m + 1) pi/2, i.e. at exp(-pi^2 c_v t/(4 h^2)) once
    // c_v t/h^2 > 0.2 (the next mode 9 times faster).  The packed bed
    // (test/cases/sedimentBed, dp 4 mm, 10 rows) on a compaction law
    // continued linearly (maxStressWaveSpeed 3 m/s above the top row's
    // load: one modulus, c_v uniform within the spread printed), coarse
    // sand (d 3 mm: c_v ~ 0.3 m2/s) and K 1e-9 (no dilatancy source: the
    // drainage alone); clear water above is the drained face.
    struct result
    {
        List<scalar> t, meanPe;
        scalar cv, cvMin, cvMax, yTop, sumPs;
        label nBed;
    };
    auto runBed = [](const word& name, const scalar p0, const scalar endTime)
    {
        SPHtest::testCase tc("test/cases/sedimentBed", name);
        tc.sphProperties().subDict("sediment").set("d", 3e-3);
        tc.sphProperties().subDict("sediment").set("alphaMax", 0.64);
        dictionary& stress = tc.sphProperties().subDict("sedimentStress");
        stress.set("alphaMinFriction", 0.5);
        stress.set("Fr", 1000.0);
        stress.set("eta", 2.0);
        stress.set("p", 5.0);
        stress.set("maxStressWaveSpeed", 3.0);
        dictionary d;
        d.add("type", word("PailhaPouliquen"));
        d.add("K", 1e-9);
        d.add("porePressure", word("consolidation"));
        tc.sphProperties().set("dilatancy", d);
        const scalar alpha = 0.52, bedHeight = 0.04;
        tc.setField("alpha.sediment", [&](const point& c)
        {
            return c.y() < bedHeight ? alpha : 0.0;
        });
        tc.setField("alpha.water", [&](const point& c)
        {
            return c.y() < bedHeight ? 1 - alpha : 1.0;
        });

        autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
        SPH::mixtureCloud& cloud =
            dynamic_cast<SPH::mixtureCloud&>(cloudPtr.ref());
        REQUIRE(cloud.poreExcess().size() == cloud.x().size());

        result r;
        r.yTop = 0;
        r.nBed = 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            if (cloud.alphaS()[i] >= 0.5)
            {
                cloud.poreExcessRef()[i] = p0;
                r.yTop = max(r.yTop, cloud.x()[i].y());
                ++r.nBed;
            }
        }
        DynamicList<scalar> t, pe;
        scalar sumCv = 0, cvMin = GREAT, cvMax = 0;
        label nCv = 0;
        tc.run(cloudPtr.ref(), endTime, [&](const SPH::sphCloud&)
        {
            scalar sum = 0;
            label n = 0;
            for (label i = 0; i < cloud.nFluid(); ++i)
            {
                if (cloud.alphaS()[i] >= 0.5)
                {
                    sum += cloud.poreExcess()[i];
                    const scalar cv = cloud.consolidationCoeff()[i];
                    sumCv += cv;
                    cvMin = min(cvMin, cv);
                    cvMax = max(cvMax, cv);
                    ++nCv;
                    ++n;
                }
            }
            t.append(tc.runTime().value());
            pe.append(n ? sum/n : 0);
        });
        r.t = t;
        r.meanPe = pe;
        r.cv = nCv ? sumCv/nCv : 0;
        r.cvMin = cvMin;
        r.cvMax = cvMax;
        r.sumPs = 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            r.sumPs += cloud.Ps()[i] + cloud.p()[i];
        }
        return r;
    };

    const scalar p0 = -50;
    // a first short run for c_v, then to T_v = 1 with the drained
    // boundary as far as the first clear row
    const result probe = runBed("consolidationProbe", p0, 0.002);
    const scalar dp = 0.004;
    const scalar hFace = probe.yTop + 0.5*dp, hClear = probe.yTop + dp;
    const scalar endTime = sqr(hClear)/probe.cv;
    INFO("c_v " << probe.cv << " (" << probe.cvMin << " - " << probe.cvMax
        << ") m2/s, h " << hFace << " - " << hClear << " m, end " << endTime
        << " s");
    REQUIRE(probe.cv > 1e-3);
    REQUIRE(endTime < 0.5);
    const result r = runBed("consolidation", p0, endTime);

    auto at = [&](const scalar time)
    {
        label k = 0;
        while (k + 1 < r.t.size() && r.t[k] < time) ++k;
        return r.meanPe[k];
    };
    // the decay rate between T_v = 0.3 and 0.8 (h = hClear)
    const scalar t1 = 0.3*sqr(hClear)/r.cv, t2 = 0.8*sqr(hClear)/r.cv;
    const scalar m1 = at(t1), m2 = at(t2);
    const scalar rate = std::log(m1/m2)/(t2 - t1);
    const scalar ratePi = sqr(constant::mathematical::pi)/4;
    WARN
    (
        "consolidation: c_v " << r.cv << " (" << r.cvMin << " - " << r.cvMax
     << ") m2/s, mean p_e " << at(0)
     << " -> " << m1 << " (t " << t1 << " s) -> " << m2 << " (t " << t2
     << " s); decay rate " << rate << " 1/s against Terzaghi's "
     << ratePi*r.cv/sqr(hClear) << " (h " << hClear << ") - "
     << ratePi*r.cv/sqr(hFace) << " (h " << hFace << ") at the mean c_v"
    );
    // suction kept negative, decaying
    CHECK(m1 < 0);
    CHECK(m2 < 0);
    CHECK(m1 < m2);
    // Terzaghi's first mode, c_v within the bed's range, the drained
    // boundary between the bed's face and the first clear row, 10 % for
    // the SPH Laplacian's truncation
    REQUIRE(r.cvMax < 1.5*r.cvMin);
    CHECK(rate > ratePi*r.cvMin/sqr(hClear)/1.1);
    CHECK(rate < ratePi*r.cvMax/sqr(hFace)*1.1);

    // The total stress (the momentum's p + P^s) does not see p_e: the
    // same bed without the suction, summed over the particles
    const result zero = runBed("consolidationZero", 0, endTime);
    WARN
    (
        "total stress sum p + P^s: with the suction " << r.sumPs
     << " Pa, without " << zero.sumPs << " Pa, suction sum "
     << p0*r.nBed << " Pa"
    );
    CHECK(mag(r.sumPs - zero.sumPs) < 0.01*mag(p0)*r.nBed);
}


TEST_CASE("dilatancy swellingRatio: a suction that drains unloads the skeleton, which drains it at the swelling line's c_v", "[mixture][physics][dilatancy][consolidation][swelling]")
{
    // The bed and suction of the Terzaghi case above, with swellingRatio
    // r: the suction p_e < 0 is an effective stress above the drained
    // P^s, so the bed is loaded to sigma'_c = P^s - p_e at the start (its
    // preconsolidation) and unloaded as it drains: on the swelling line,
    // whose modulus is 1/r times the compaction curve's at the same
    // sigma' (the curve is linear above the top row's load: one modulus
    // at sigma' and at the drained packing).  Terzaghi's first mode then
    // decays at pi^2 c_v/(4 h^2) with c_v 1/r times the drained case's,
    // measured in the same bed without swellingRatio; sigma' stays below
    // sigma'_c (unloading) in the whole bed.
    struct result
    {
        scalar rate, cv, cvMin, cvMax;
        label nBed, nUnloading;
    };
    const scalar dp = 0.004, alpha = 0.52, bedHeight = 0.04, p0 = -50;
    auto runBed = [&](const word& name, const scalar ratio, const scalar tv2)
    {
        SPHtest::testCase tc("test/cases/sedimentBed", name);
        tc.sphProperties().subDict("sediment").set("d", 3e-3);
        tc.sphProperties().subDict("sediment").set("alphaMax", 0.64);
        dictionary& stress = tc.sphProperties().subDict("sedimentStress");
        stress.set("alphaMinFriction", 0.5);
        stress.set("Fr", 1000.0);
        stress.set("eta", 2.0);
        stress.set("p", 5.0);
        stress.set("maxStressWaveSpeed", 3.0);
        dictionary d;
        d.add("type", word("PailhaPouliquen"));
        d.add("K", 1e-9);
        d.add("porePressure", word("consolidation"));
        if (ratio > 0)
        {
            d.add("swellingRatio", ratio);
        }
        tc.sphProperties().set("dilatancy", d);
        tc.setField("alpha.sediment", [&](const point& c)
        {
            return c.y() < bedHeight ? alpha : 0.0;
        });
        tc.setField("alpha.water", [&](const point& c)
        {
            return c.y() < bedHeight ? 1 - alpha : 1.0;
        });

        autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
        SPH::mixtureCloud& cloud =
            dynamic_cast<SPH::mixtureCloud&>(cloudPtr.ref());
        REQUIRE
        (
            cloud.preconsolidation().size()
         == (ratio > 0 ? cloud.x().size() : 0)
        );
        scalar yTop = 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            if (cloud.alphaS()[i] >= 0.5)
            {
                cloud.poreExcessRef()[i] = p0;
                yTop = max(yTop, cloud.x()[i].y());
            }
        }
        // c_v over the bed after the first step; the mean p_e against t
        DynamicList<scalar> t, pe;
        result r{0, 0, GREAT, 0, 0, 0};
        scalar sumCv = 0;
        label nCv = 0;
        tc.run(cloudPtr.ref(), tv2, [&](const SPH::sphCloud&)
        {
            scalar sum = 0;
            label n = 0;
            for (label i = 0; i < cloud.nFluid(); ++i)
            {
                if (cloud.alphaS()[i] < 0.5) continue;
                sum += cloud.poreExcess()[i];
                ++n;
                if (t.size())
                {
                    const scalar cv = cloud.consolidationCoeff()[i];
                    sumCv += cv;
                    r.cvMin = min(r.cvMin, cv);
                    r.cvMax = max(r.cvMax, cv);
                    ++nCv;
                }
            }
            t.append(tc.runTime().value());
            pe.append(n ? sum/n : 0);
        });
        r.cv = nCv ? sumCv/nCv : 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            if (cloud.alphaS()[i] < 0.5) continue;
            ++r.nBed;
            if (ratio > 0)
            {
                const scalar sigma = cloud.Ps()[i] - cloud.poreExcess()[i];
                if (sigma < cloud.preconsolidation()[i]) ++r.nUnloading;
            }
        }
        // the decay rate of the mean p_e between T_v 0.3 and 0.8 of
        // h = the first clear row (as above)
        const scalar h = yTop + dp;
        auto at = [&](const scalar time)
        {
            label k = 0;
            while (k + 1 < t.size() && t[k] < time) ++k;
            return pe[k];
        };
        const scalar t1 = 0.3*sqr(h)/r.cv, t2 = 0.8*sqr(h)/r.cv;
        REQUIRE(t2 < tv2);
        r.rate = std::log(at(t1)/at(t2))/(t2 - t1);
        WARN
        (
            name << ": c_v " << r.cv << " (" << r.cvMin << " - " << r.cvMax
         << ") m2/s, mean p_e " << at(t1) << " (t " << t1 << " s) -> "
         << at(t2) << " (t " << t2 << " s): decay " << r.rate
         << " 1/s against Terzaghi's " << sqr(constant::mathematical::pi)/4
           *r.cv/sqr(h) << " (h " << h << "); unloading " << r.nUnloading
         << " of " << r.nBed
        );
        return r;
    };

    const scalar ratio = 0.25;
    // the drained case to T_v 1 at its c_v (~0.27 m2/s), the swelling one
    // to T_v 1 at 1/r times it
    const result drained = runBed("swellingDrained", 0, 0.0075);
    const result swelling = runBed("swelling", ratio, 0.0075*ratio);

    // c_v of the swelling line: 1/r times the drained modulus's (one
    // modulus of the continued law), within the bed's spread
    REQUIRE(drained.cv > 1e-3);
    CHECK(swelling.cv == Approx(drained.cv/ratio).epsilon(0.05));
    // Terzaghi's first mode at the swelling c_v: the rate 1/r times the
    // drained one (a factor 4: a swelling modulus not applied fails)
    CHECK(swelling.rate/drained.rate == Approx(1/ratio).epsilon(0.15));
    CHECK(swelling.rate > 0);
    // on the swelling line: the bed below its sigma'_c (without the
    // preconsolidation's memory none would be; a few particles may be
    // reloaded by the bed's acoustic noise)
    CHECK(swelling.nUnloading >= 0.9*swelling.nBed);
}


TEST_CASE("dilatancy swellingRatio: a bed denser than the critical state starts overconsolidated, a looser one normally consolidated", "[mixture][dilatancy][consolidation][swelling]")
{
    // Been & Jefferies (1985): a sand denser than its critical state at
    // the bed's stress is dry of critical, inside its yield surface: its
    // preconsolidation stress is unbounded (GREAT), it loads on the
    // swelling line; a looser one is on its compaction curve (sigma'_c 0,
    // then its first effective stress).  alphaC 0.585: beds at 0.56 and 0.6
    for (const scalar alpha : {0.56, 0.6})
    {
        SPHtest::testCase tc
        (
            "test/cases/sedimentBed", alpha > 0.585 ? "swellingDense" : "swellingLoose"
        );
        tc.sphProperties().subDict("sediment").set("alphaMax", 0.64);
        dictionary& stress = tc.sphProperties().subDict("sedimentStress");
        stress.set("alphaMinFriction", 0.5);
        stress.set("Fr", 1000.0);
        stress.set("eta", 2.0);
        stress.set("p", 5.0);
        dictionary d;
        d.add("type", word("PailhaPouliquen"));
        d.add("alphaC", 0.585);
        d.add("porePressure", word("consolidation"));
        d.add("swellingRatio", 0.2);
        tc.sphProperties().set("dilatancy", d);
        const scalar bedHeight = 0.04;
        tc.setField("alpha.sediment", [&](const point& c)
        {
            return c.y() < bedHeight ? alpha : 0.0;
        });
        tc.setField("alpha.water", [&](const point& c)
        {
            return c.y() < bedHeight ? 1 - alpha : 1.0;
        });
        autoPtr<SPH::sphCloud> cloudPtr = tc.makeCloud();
        const SPH::mixtureCloud& cloud =
            dynamic_cast<const SPH::mixtureCloud&>(cloudPtr());
        label nBed = 0, nOver = 0, nClearZero = 0, nClear = 0;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            if (cloud.packing()[i] > 0.5 + SMALL)
            {
                ++nBed;
                if (cloud.preconsolidation()[i] >= GREAT) ++nOver;
            }
            else
            {
                ++nClear;
                if (cloud.preconsolidation()[i] == 0) ++nClearZero;
            }
        }
        INFO("alpha " << alpha << ": " << nOver << " of " << nBed
            << " bed particles overconsolidated");
        REQUIRE(nBed > 0);
        CHECK(nOver == (alpha > 0.585 ? nBed : 0));
        CHECK(nClearZero == nClear);
    }
}


TEST_CASE("dilatancy swellingRatio: the preconsolidation stress is restarted exactly; a state without it stops the run", "[mixture][dilatancy][consolidation][swelling][restart]")
{
    // A history variable (the largest effective stress carried) must come
    // back from the state as it was written, not be re-initialised
    auto withSwelling = [](SPHtest::testCase& tc, const bool swelling)
    {
        dictionary d;
        d.add("type", word("PailhaPouliquen"));
        d.add("porePressure", word("consolidation"));
        if (swelling)
        {
            d.add("swellingRatio", 0.2);
        }
        tc.sphProperties().set("dilatancy", d);
    };

    SECTION("a state written with swellingRatio")
    {
        SPHtest::testCase tc("test/cases/sedimentBed", "swellingRestart");
        withSwelling(tc, true);
        autoPtr<SPH::sphCloud> first = cloudWithStateAt(tc, 0.004);
        const SPH::mixtureCloud& a =
            dynamic_cast<const SPH::mixtureCloud&>(first());
        const scalarField pc(a.preconsolidation());
        const scalarField pe(a.poreExcess());
        // a history was made: sigma'_c > 0 in the bed
        REQUIRE(max(pc) > 0);
        first.clear();

        autoPtr<SPH::sphCloud> second = tc.makeCloud();
        REQUIRE(second->restarted());
        const SPH::mixtureCloud& b =
            dynamic_cast<const SPH::mixtureCloud&>(second());
        REQUIRE(b.preconsolidation().size() == pc.size());
        CHECK(max(mag(b.preconsolidation() - pc)) == 0);
        CHECK(max(mag(b.poreExcess() - pe)) == 0);
    }

    SECTION("a state written without it")
    {
        SPHtest::testCase tc("test/cases/sedimentBed", "swellingRestartNone");
        withSwelling(tc, false);
        autoPtr<SPH::sphCloud> first = cloudWithStateAt(tc, 0.002);
        first.clear();

        withSwelling(tc, true);
        const std::string msg = SPHtest::errorOf([&]{ tc.makeCloud(); });
        INFO(msg);
        REQUIRE_FALSE(msg.empty());
        CHECK(msg.find("swellingRatio") != std::string::npos);
        CHECK(msg.find("preconsolidation.sediment") != std::string::npos);
        CHECK(msg.find("missing") != std::string::npos);
    }
}
