// Dilatancy (dilatancy PailhaPouliquen, with sedimentStress muI or muIv)
// against the published expressions, written out here:
// - tan(psi) = K (alpha^s - alpha_eq), Pailha & Pouliquen (2009), with
//   alpha_eq(I) = alphaC/(1 + b I) (inertial, sedFoam's MuIdila form) and
//   alpha_eq(I_v) = alphaC/(1 + b I_v^(1/2)) (Boyer, Guazzelli & Pouliquen
//   2011), bounded by maxTanPsi;
// - the friction mu(J) + tan(psi) (>= 0) in the regularised viscosity;
// - the structural packing's rate -alpha^s |D| tan(psi) (the flow rule
//   div u^s = |D| tan(psi));
// - the critical state: at the shear-induced pressure of the dense regime
//   (the alpha_eq law solved for P^s) the packing does not move;
// - bad input stops with FatalIOError.

#include "sedimentStressTestCase.H"
#include "PailhaPouliquen.H"
#include "sphTestDictionaries.H"

using namespace Foam;
using namespace sedimentStressTest;

namespace
{

//- The model "stress" with the coefficients given and the dilatancy
//  entry given (none: no dilatancy entry)
autoPtr<SPH::sedimentStressModel> withDilatancy
(
    const phases& ph,
    const word& stress,
    const dictionary& dilatancy,
    const dictionary& coeffs = dictionary()
)
{
    dictionary sphDict(SPHtest::modelEntry("sedimentStress", stress, coeffs));
    if (dilatancy.found("type"))
    {
        sphDict.add("dilatancy", dilatancy);
    }
    return SPH::sedimentStressModel::New(sphDict, ph.sediment, ph.water);
}

dictionary PailhaPouliquen(const dictionary& coeffs = dictionary())
{
    dictionary d(coeffs);
    d.set("type", word("PailhaPouliquen"));
    return d;
}

//- Loose to dense, low to high pressure and shear rate
const statePoint points[] =
{
    {0.55, 400, 2.0},
    {0.59, 1e4, 0.5},
    {0.595, 100, 50},
    {0.52, 1, 1e3},
    {0.57, 2.5e3, 1e-3},
    {0.6, 5e6, 10},
    {0.585, 30, 0.2},
    {0.58, 0, 1}
};

scalar muOfI(const scalar mus, const scalar mu2, const scalar I0, const scalar I)
{
    return mus + (mu2 - mus)/(I0/I + 1);
}

scalar clip(const scalar x, const scalar bound)
{
    return std::min(std::max(x, -bound), bound);
}

} // End anonymous namespace


TEST_CASE("dilatancy PailhaPouliquen with muI: Pailha & Pouliquen (2009), alpha_eq(I)", "[sedimentStress][dilatancy]")
{
    const phases ph;
    const scalar mus = std::tan(degToRadian(25)), mu2 = 0.73, I0 = 0.28;
    const scalar Dsmall = 1e-2, PsSmall = 1e-15;

    SECTION("default coefficients: K 4.09, alphaC 0.585, b 0.31, maxTanPsi 0.5")
    {
        const auto model = withDilatancy(ph, "muI", PailhaPouliquen());
        REQUIRE(model->dilatant());
        const scalar K = 4.09, alphaC = 0.585, b = 0.31;
        int clipped = 0, negative = 0, positive = 0;
        for (const statePoint& s : points)
        {
            INFO("alpha " << s.alpha << " Ps " << s.Ps << " magD " << s.magD);
            const scalar I = s.magD*dS/std::sqrt(std::max(s.Ps, PsSmall)/rhoS);
            const scalar alphaEq = alphaC/(1 + b*I);
            const scalar raw = K*(s.alpha - alphaEq);
            const scalar tanPsi = clip(raw, 0.5);
            if (tanPsi != raw) ++clipped;
            (tanPsi < 0 ? negative : positive) += 1;

            const scalar mu = std::max(muOfI(mus, mu2, I0, I) + tanPsi, 0.0);
            const scalar expected = mu*s.Ps/std::sqrt(sqr(s.magD) + sqr(Dsmall));
            CHECK(model->viscosity(s.alpha, s.Ps, s.magD) == Approx(expected).epsilon(1e-10));
            CHECK(model->frictionNumber(s.Ps, s.magD) == Approx(I).epsilon(1e-12));
            CHECK(model->dilatancy().alphaEq(I) == Approx(alphaEq).epsilon(1e-12));
            CHECK
            (
                model->packingRate(s.alpha, s.Ps, s.magD)
             == Approx(-s.alpha*s.magD*tanPsi).epsilon(1e-10).margin(1e-300)
            );
        }
        // the points cover contraction, dilation and the bound
        CHECK(negative >= 2);
        CHECK(positive >= 2);
        CHECK(clipped >= 1);
    }

    SECTION("given coefficients")
    {
        dictionary d;
        d.add("K", 2.0);
        d.add("alphaC", 0.57);
        d.add("b", 0.8);
        d.add("maxTanPsi", 0.2);
        const auto model = withDilatancy(ph, "muI", PailhaPouliquen(d));
        for (const statePoint& s : points)
        {
            INFO("alpha " << s.alpha << " Ps " << s.Ps << " magD " << s.magD);
            const scalar I = s.magD*dS/std::sqrt(std::max(s.Ps, PsSmall)/rhoS);
            const scalar tanPsi = clip(2.0*(s.alpha - 0.57/(1 + 0.8*I)), 0.2);
            const scalar mu = std::max(muOfI(mus, mu2, I0, I) + tanPsi, 0.0);
            CHECK
            (
                model->viscosity(s.alpha, s.Ps, s.magD)
             == Approx(mu*s.Ps/std::sqrt(sqr(s.magD) + sqr(Dsmall))).epsilon(1e-10)
            );
        }
    }
}


TEST_CASE("dilatancy PailhaPouliquen with muIv: alpha_eq(I_v) of Boyer et al. (2011)", "[sedimentStress][dilatancy]")
{
    const phases ph;
    const scalar muf = rhoW*nuW, Dsmall = 1e-2, PsSmall = 1e-15;
    const auto model = withDilatancy(ph, "muIv", PailhaPouliquen());
    REQUIRE(model->dilatant());
    for (const statePoint& s : points)
    {
        INFO("alpha " << s.alpha << " Ps " << s.Ps << " magD " << s.magD);
        const scalar Iv = muf*s.magD/std::max(s.Ps, PsSmall);
        // Boyer et al.: phi = phi_c/(1 + I_v^(1/2)), b = 1 by default
        const scalar alphaEq = 0.585/(1 + std::sqrt(Iv));
        const scalar tanPsi = clip(4.09*(s.alpha - alphaEq), 0.5);
        const scalar mu = std::max(muOfI(0.32, 0.7, 0.005, Iv) + tanPsi, 0.0);
        CHECK(model->dilatancy().alphaEq(Iv) == Approx(alphaEq).epsilon(1e-12));
        CHECK
        (
            model->viscosity(s.alpha, s.Ps, s.magD)
         == Approx(mu*s.Ps/std::sqrt(sqr(s.magD) + sqr(Dsmall))).epsilon(1e-10)
        );
        CHECK
        (
            model->packingRate(s.alpha, s.Ps, s.magD)
         == Approx(-s.alpha*s.magD*tanPsi).epsilon(1e-10).margin(1e-300)
        );
    }
}


TEST_CASE("dilatancy: dense skeletons dilate, loose ones contract, the critical state stays", "[sedimentStress][dilatancy][physics]")
{
    const phases ph;
    const scalar alphaC = 0.585, b = 0.31, magD = 2;

    SECTION("muI: the shear-induced pressure of the dense regime is the critical state")
    {
        const auto model = withDilatancy(ph, "muI", PailhaPouliquen());
        for (const scalar alpha : {0.52, 0.55, 0.57, 0.58})
        {
            // alpha = alphaC/(1 + b I) solved for P^s with I = |D| d/sqrt(P/rho^s):
            // P = rho^s d^2 |D|^2 (b alpha/(alphaC - alpha))^2
            const scalar Pc = rhoS*sqr(dS*magD)*sqr(b*alpha/(alphaC - alpha));
            INFO("alpha " << alpha << " P_I " << Pc);
            const scalar rate = model->packingRate(alpha, Pc, magD);
            CHECK(std::abs(rate) < 1e-12*alpha*magD);
            // more confined (smaller I, alpha_eq above alpha): contraction,
            // alpha_0 rises; less confined: dilation, alpha_0 falls
            CHECK(model->packingRate(alpha, 2*Pc, magD) > 0);
            CHECK(model->packingRate(alpha, 0.5*Pc, magD) < 0);
        }
    }

    SECTION("muIv: P = mu^f |D| (b alpha/(alphaC - alpha))^2, b = 1")
    {
        const auto model = withDilatancy(ph, "muIv", PailhaPouliquen());
        const scalar muf = rhoW*nuW;
        for (const scalar alpha : {0.52, 0.55, 0.57, 0.58})
        {
            const scalar Pc = muf*magD*sqr(alpha/(alphaC - alpha));
            INFO("alpha " << alpha << " P_Iv " << Pc);
            CHECK(std::abs(model->packingRate(alpha, Pc, magD)) < 1e-12*alpha*magD);
        }
    }

    SECTION("quasi-static (I -> 0): friction mus + K (alpha - alphaC)")
    {
        const auto model = withDilatancy(ph, "muI", PailhaPouliquen());
        const auto plain = ph.model("muI");
        const scalar P = 1e4, slow = 1e-6;     // I ~ 1.5e-10
        const scalar dense = 0.60, loose = 0.55;
        const scalar ratioDense =
            model->viscosity(dense, P, slow)/plain->viscosity(dense, P, slow);
        const scalar ratioLoose =
            model->viscosity(loose, P, slow)/plain->viscosity(loose, P, slow);
        const scalar mus = std::tan(degToRadian(25));
        CHECK(ratioDense == Approx((mus + 4.09*(dense - alphaC))/mus).epsilon(1e-6));
        CHECK(ratioLoose == Approx((mus + 4.09*(loose - alphaC))/mus).epsilon(1e-6));
        // dense: stronger, and dilating (alpha_0 falls); loose: the opposite
        CHECK(ratioDense > 1);
        CHECK(ratioLoose < 1);
        CHECK(model->packingRate(dense, P, 1) < 0);
        CHECK(model->packingRate(loose, P, 1) > 0);
        // at rest the packing does not move
        CHECK(model->packingRate(dense, P, 0) == 0);
    }
}


TEST_CASE("dilatancy: drained shear relaxes the packing to alpha_eq(I) as the analytic solution", "[sedimentStress][dilatancy][physics]")
{
    // Drained simple shear at a fixed contact pressure P and shear rate |D|
    // (I, and so alpha_eq, fixed): the elastic part of the packing stays,
    // so alpha^s moves with alpha_0, D alpha/Dt = -alpha |D| tan(psi)
    // = -c alpha (alpha - alpha_eq), c = K |D| (while |tan(psi)| is below
    // maxTanPsi).  With u = 1/alpha: du/dt = c (1 - alpha_eq u), so
    //     alpha(t) = 1/(1/alpha_eq + (1/alpha(0) - 1/alpha_eq) e^(-c alpha_eq t)):
    // both a dense and a loose start relax to alpha_eq at the rate
    // c alpha_eq.  The model's packingRate integrated by RK4 (10^4 steps
    // over 5 relaxation times: truncation ~1e-14) must follow it to 1e-9;
    // a wrong sign diverges, a wrong factor in the rate misses by > 1e-2.
    const phases ph;
    const auto model = withDilatancy(ph, "muI", PailhaPouliquen());
    const scalar K = 4.09, alphaC = 0.585, b = 0.31;
    const scalar P = 20, magD = 20;        // I = 0.067
    const scalar I = magD*dS/std::sqrt(P/rhoS);
    const scalar alphaEq = alphaC/(1 + b*I);
    INFO("I " << I << " alpha_eq " << alphaEq);
    REQUIRE(alphaEq < alphaC - 5e-3);      // rate-dependent: 0.573
    const scalar rate = K*magD*alphaEq;
    const scalar tEnd = 5/rate;
    const label nSteps = 10000;
    const scalar dt = tEnd/nSteps;

    for (const scalar start : {0.595, 0.53})
    {
        INFO("alpha(0) " << start);
        REQUIRE(K*std::abs(start - alphaEq) < 0.5);
        auto f = [&](const scalar a) { return model->packingRate(a, P, magD); };
        scalar a = start, maxError = 0;
        for (label k = 1; k <= nSteps; ++k)
        {
            const scalar k1 = f(a), k2 = f(a + 0.5*dt*k1);
            const scalar k3 = f(a + 0.5*dt*k2), k4 = f(a + dt*k3);
            a += dt*(k1 + 2*k2 + 2*k3 + k4)/6;
            const scalar t = k*dt;
            const scalar exact =
                1/(1/alphaEq + (1/start - 1/alphaEq)*std::exp(-rate*t));
            maxError = std::max(maxError, std::abs(a - exact));
        }
        CHECK(maxError < 1e-9);
        // after 5 relaxation times: alpha - alpha_eq = (alpha/alpha(0))
        // (alpha(0) - alpha_eq) e^-5
        CHECK
        (
            std::abs(a - alphaEq)
          < 1.001*(a/start)*std::exp(-5.0)*std::abs(start - alphaEq)
        );
        // and monotonically from the side it started on
        CHECK((a - alphaEq)*(start - alphaEq) > 0);
    }
}


TEST_CASE("dilatancy none (the default): not active, the model unchanged", "[sedimentStress][dilatancy]")
{
    const phases ph;
    dictionary none;
    none.add("type", word("none"));
    for (const word& name : allModels())
    {
        INFO(name);
        const auto plain = ph.model(name);
        const auto explicitNone = withDilatancy(ph, name, none);
        CHECK_FALSE(plain->dilatant());
        CHECK_FALSE(explicitNone->dilatant());
        if (!plain->active()) continue;
        for (const statePoint& s : points)
        {
            CHECK(explicitNone->viscosity(s.alpha, s.Ps, s.magD) == plain->viscosity(s.alpha, s.Ps, s.magD));
        }
    }
}


TEST_CASE("bad dilatancy input stops with FatalIOError", "[sedimentStress][dilatancy][selection]")
{
    const phases ph;
    auto errorOf = [&](const word& stress, const dictionary& dilatancy)
    {
        return ioErrorOf([&]{ withDilatancy(ph, stress, dilatancy); });
    };
    auto contains = [](const std::string& msg, const wordList& words)
    {
        INFO(msg);
        REQUIRE_FALSE(msg.empty());
        for (const word& w : words)
        {
            INFO(w);
            CHECK(msg.find(w) != std::string::npos);
        }
    };

    dictionary unknown;
    unknown.add("type", word("Reynolds"));
    contains(errorOf("muI", unknown), {"dilatancy", "Reynolds", "PailhaPouliquen", "none", "sphProperties"});

    // a stress model without a friction law of I or I_v
    for (const word& name : wordList({"none", "JohnsonJackson", "Schaeffer", "JohnsonJacksonSchaeffer", "DruckerPrager"}))
    {
        contains(errorOf(name, PailhaPouliquen()), {"dilatancy", "PailhaPouliquen", name, "muI", "muIv", "sphProperties"});
    }

    for (const word& key : wordList({"K", "b", "maxTanPsi"}))
    {
        for (const scalar bad : {0.0, -1.0})
        {
            dictionary d;
            d.add(key, bad);
            contains(errorOf("muI", PailhaPouliquen(d)), {"'" + key + "'", "sphProperties"});
        }
    }

    // alphaC in (alphaMinFriction, alphaMax) = (0.5, 0.6) here
    for (const scalar bad : {0.5, 0.45, 0.6, 0.7})
    {
        dictionary d;
        d.add("alphaC", bad);
        contains(errorOf("muI", PailhaPouliquen(d)), {"'alphaC'", "sphProperties"});
        contains(errorOf("muIv", PailhaPouliquen(d)), {"'alphaC'", "sphProperties"});
    }

    CHECK_NOTHROW(withDilatancy(ph, "muI", PailhaPouliquen()));
    CHECK_NOTHROW(withDilatancy(ph, "muIv", PailhaPouliquen()));
}


TEST_CASE("dilatancy porePressure consolidation: the undrained suction is the contact form's rise of P^s; c_v = M k/eta", "[sedimentStress][dilatancy][consolidation]")
{
    // With porePressure consolidation the plastic volume change loads the
    // pore water instead of the contact network.  Undrained (no flow), the
    // suction generated over a small plastic step must equal, with the
    // opposite sign, the rise of P^s that the contact form gives at the
    // same alpha^s (the total stress the same in both), to first order.
    const phases ph;
    dictionary c;
    c.add("porePressure", word("consolidation"));
    const auto contact = withDilatancy(ph, "muI", PailhaPouliquen());
    const auto consolidation = withDilatancy(ph, "muI", PailhaPouliquen(c));
    CHECK_FALSE(contact->dilatancy().consolidation());
    CHECK(consolidation->dilatancy().consolidation());

    label nChecked = 0;
    for (const statePoint& s : points)
    {
        if (s.alpha < 0.55) continue;           // elastic packing below onset
        INFO("alpha " << s.alpha << " Ps " << s.Ps << " |D| " << s.magD);
        // a structural packing a little below alpha^s: an elastic strain
        const scalar alpha0 = s.alpha - 0.02;
        const scalar e = contact->elasticPacking(s.alpha, alpha0);
        const scalar rate = contact->packingRate(s.alpha, s.Ps, s.magD);
        CHECK(consolidation->packingRate(s.alpha, s.Ps, s.magD) == rate);
        const scalar dt = 1e-7/max(mag(rate), SMALL);
        const scalar dPsContact =
            contact->pressure(contact->elasticPacking(s.alpha, alpha0 + dt*rate))
          - contact->pressure(e);
        const scalar dpe =
            dt*SPH::dilatancyModel::undrainedPoreRate
            (
                contact->pressureModulus(e), rate
            );
        // suction where the skeleton dilates (rate < 0), excess pressure
        // where it contracts
        CHECK(dpe*rate >= 0);
        CHECK(dpe == Approx(-dPsContact).epsilon(1e-4));
        ++nChecked;
    }
    CHECK(nChecked >= 4);

    // c_v = M k/eta, M = alpha^s dP/dalpha^s (the constrained modulus of
    // the skeleton, dP/d(volumetric strain)), k/eta = (1 - alpha^s)^2/beta
    // of the water's momentum (1 - alpha^s) grad p = beta (u^s - u^f) and
    // the flux q = (1 - alpha^s)(u^f - u^s)
    const scalar alpha = 0.56, modulus = 2.3e4, beta0 = 1.7e6;
    const scalar kOverEta = sqr(1 - alpha)/beta0;
    CHECK
    (
        SPH::dilatancyModel::consolidationCoefficient(alpha, modulus, beta0)
     == Approx(alpha*modulus*kOverEta).epsilon(1e-14)
    );
    CHECK(SPH::dilatancyModel::consolidationCoefficient(alpha, modulus, 0) == 0);
}


TEST_CASE("bad porePressure input stops with FatalIOError", "[sedimentStress][dilatancy][consolidation][selection]")
{
    const phases ph;
    dictionary bad;
    bad.add("porePressure", word("undrained"));
    const std::string msg =
        ioErrorOf([&]{ withDilatancy(ph, "muI", PailhaPouliquen(bad)); });
    INFO(msg);
    REQUIRE_FALSE(msg.empty());
    for (const word& w : wordList({"porePressure", "undrained", "contact", "consolidation"}))
    {
        INFO(w);
        CHECK(msg.find(w) != std::string::npos);
    }

    dictionary none;
    none.add("type", word("none"));
    none.add("porePressure", word("consolidation"));
    const std::string msgNone =
        ioErrorOf([&]{ withDilatancy(ph, "muI", none); });
    INFO(msgNone);
    CHECK(msgNone.find("porePressure consolidation") != std::string::npos);
    CHECK(msgNone.find("PailhaPouliquen") != std::string::npos);
}


TEST_CASE("dilatancy swellingRatio: the inverse of the compaction law; loading on the compaction curve, unloading and reloading on the swelling line", "[sedimentStress][dilatancy][consolidation][swelling]")
{
    // Critical-state soil mechanics (Roscoe & Burland 1968; Wood 1990,
    // ch. 3-6): a skeleton loaded beyond the largest effective stress it
    // has carried (sigma'_c) compacts on its compaction curve (lambda);
    // unloaded and reloaded below sigma'_c it follows a swelling line
    // kappa/lambda times as compliant, elastic (reversible).  Here the
    // compaction curve is the stress model's law P_c (the stiff law of
    // the dilatant tutorials, continued linearly above 10 m/s), and the
    // swelling line's tangent 1/r times the curve's at the same sigma'.
    // Integrating de = d sigma'/M_t along a load path, the packing must
    // follow, analytically,
    //   loading  sigma0 -> sigma1:  e = P_c^-1(sigma')
    //   unloading sigma1 -> sigma2: e = e1 - r (P_c^-1(sigma1) - P_c^-1(sigma'))
    //   reloading sigma2 -> sigma1: back to e1 exactly (a closed loop)
    //   loading  sigma1 -> sigma3:  e = P_c^-1(sigma') again
    const phases ph;
    dictionary coeffs;
    coeffs.add("alphaMinFriction", 0.5);
    coeffs.add("Fr", 1000.0);
    coeffs.add("eta", 2.0);
    coeffs.add("p", 5.0);
    coeffs.add("maxStressWaveSpeed", 10.0);
    const scalar r = 0.2;
    dictionary c;
    c.add("porePressure", word("consolidation"));
    c.add("swellingRatio", r);
    const auto model = withDilatancy(ph, "muI", PailhaPouliquen(c), coeffs);
    REQUIRE(model->dilatancy().swelling());
    CHECK(model->dilatancy().swellingRatio() == r);

    // the inverse, across the law and its linear continuation
    CHECK(model->packingAtPressure(0, 0.55) == model->alphaMinFriction());
    for (const scalar P : {1e-3, 0.5, 13.0, 480.0, 2.4e3, 5e4, 3e6})
    {
        for (const scalar guess : {0.5, 0.58, 0.63})
        {
            INFO("P " << P << " guess " << guess);
            const scalar a = model->packingAtPressure(P, guess);
            CHECK(model->pressure(a) == Approx(P).epsilon(1e-8));
        }
    }

    // the load path, with sigma'_c carried as the cloud does (the largest
    // effective stress after each step); drained packing e0 at sigma0, the
    // effective stress set by the excess pore pressure pe = Ps - sigma'
    const scalar sigma0 = 50, sigma1 = 2e3, sigma2 = 20, sigma3 = 4e3;
    const scalar e0 = model->packingAtPressure(sigma0, 0.55);
    const scalar Ps = sigma0;
    scalar e = e0, sigma = sigma0, pc = 0;
    auto walk = [&](const scalar target)
    {
        const label nSteps = 20000;
        const scalar ratio = std::pow(target/sigma, 1.0/nSteps);
        for (label k = 0; k < nSteps; ++k)
        {
            // midpoint rule in log sigma'
            const scalar next = sigma*ratio;
            const scalar mid = std::sqrt(sigma*next);
            const scalar M =
                model->consolidationModulus(e0, Ps, Ps - mid, pc);
            e += (next - sigma)/M;
            sigma = next;
            pc = max(pc, sigma);
        }
    };
    auto eCurve = [&](const scalar s) { return model->packingAtPressure(s, e0); };

    walk(sigma1);
    const scalar e1 = e;
    INFO("loading: e " << e1 << " curve " << eCurve(sigma1));
    CHECK(e1 == Approx(eCurve(sigma1)).epsilon(1e-6));

    walk(sigma2);
    const scalar e2 = e;
    const scalar e2Swelling = e1 - r*(eCurve(sigma1) - eCurve(sigma2));
    INFO("unloading: e " << e2 << " swelling line " << e2Swelling
        << " compaction curve " << eCurve(sigma2));
    CHECK(e2 == Approx(e2Swelling).epsilon(1e-6));
    // distinguishable from unloading on the curve (factor 1/r in strain)
    CHECK(mag(e1 - e2) < 0.5*mag(eCurve(sigma1) - eCurve(sigma2)));

    walk(sigma1);
    INFO("reloading to sigma'_c: e " << e << " against e1 " << e1);
    CHECK(e == Approx(e1).epsilon(1e-6));
    CHECK(pc == Approx(sigma1).epsilon(1e-9));

    walk(sigma3);
    INFO("beyond sigma'_c: e - e1 " << e - e1 << " curve "
        << eCurve(sigma3) - eCurve(sigma1));
    CHECK((e - e1) == Approx(eCurve(sigma3) - eCurve(sigma1)).epsilon(1e-4));

    // without swellingRatio: the drained modulus, whatever p_e and sigma'_c
    dictionary plain;
    plain.add("porePressure", word("consolidation"));
    const auto drained =
        withDilatancy(ph, "muI", PailhaPouliquen(plain), coeffs);
    CHECK_FALSE(drained->dilatancy().swelling());
    for (const scalar pe : {-2e3, 0.0, 30.0})
    {
        CHECK
        (
            drained->consolidationModulus(e0, Ps, pe, 1e4)
         == drained->pressureModulus(e0)
        );
    }
}


TEST_CASE("bad swellingRatio input stops with FatalIOError", "[sedimentStress][dilatancy][consolidation][swelling][selection]")
{
    const phases ph;
    for (const scalar bad : {0.0, -0.2, 1.5})
    {
        dictionary c;
        c.add("porePressure", word("consolidation"));
        c.add("swellingRatio", bad);
        const std::string msg =
            ioErrorOf([&]{ withDilatancy(ph, "muI", PailhaPouliquen(c)); });
        INFO(msg);
        REQUIRE_FALSE(msg.empty());
        CHECK(msg.find("swellingRatio") != std::string::npos);
        CHECK(msg.find("(0, 1]") != std::string::npos);
        CHECK(msg.find("dilatancy") != std::string::npos);  // the dictionary
    }

    dictionary contact;
    contact.add("swellingRatio", 0.2);
    const std::string msg =
        ioErrorOf([&]{ withDilatancy(ph, "muI", PailhaPouliquen(contact)); });
    INFO(msg);
    REQUIRE_FALSE(msg.empty());
    CHECK(msg.find("swellingRatio") != std::string::npos);
    CHECK(msg.find("porePressure consolidation") != std::string::npos);
}
