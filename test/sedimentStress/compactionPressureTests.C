// The shared compaction law P^s(alpha) of twoPhaseEulerFoam's JohnsonJackson
// frictional stress model and its slope, against the formulas of the v1912
// source written out here.

#include "sedimentStressTestCase.H"

using namespace Foam;
using namespace sedimentStressTest;

namespace
{

//- The JohnsonJackson coefficients
struct compactionLaw
{
    scalar alphaMinFriction, Fr, eta, p, alphaDeltaMin;

    //- frictionalPressure
    scalar P(const scalar alpha) const
    {
        return
            Fr*std::pow(std::max(alpha - alphaMinFriction, 0.0), eta)
           /std::pow(std::max(alphaMax - alpha, alphaDeltaMin), p);
    }

    //- frictionalPressurePrime
    scalar dPdAlpha(const scalar alpha) const
    {
        const scalar excess = std::max(alpha - alphaMinFriction, 0.0);
        return
            Fr*(eta*std::pow(excess, eta - 1)*(alphaMax - alpha) + p*std::pow(excess, eta))
           /std::pow(std::max(alphaMax - alpha, alphaDeltaMin), p + 1);
    }
};

const scalar alphas[] = {0.4, 0.5, 0.52, 0.55, 0.58, 0.595, 0.6, 0.65};

} // End anonymous namespace


TEST_CASE("compaction pressure: JohnsonJackson law, default coefficients", "[sedimentStress][compaction]")
{
    const phases ph;
    const autoPtr<SPH::sedimentStressModel> model = ph.model("muI");

    // twoPhaseEulerFoam's tutorial values, the documented defaults
    const compactionLaw law{0.5, 0.05, 2, 5, 0.01};

    for (const scalar alpha : alphas)
    {
        INFO("alpha = " << alpha);
        CHECK(model->compactionPressure(alpha) == Approx(law.P(alpha)).epsilon(1e-12));
        CHECK(std::isfinite(model->compactionPressure(alpha)));
    }

    // By hand: 0.05*0.05^2/0.05^5 = 400 Pa; at alphaMax the denominator is
    // alphaDeltaMin^p = 1e-10: 0.05*0.1^2/1e-10 = 5e6 Pa; beyond, only the
    // numerator grows: 0.05*0.15^2/1e-10 = 1.125e7 Pa
    CHECK(model->compactionPressure(0.55) == Approx(400).epsilon(1e-12));
    CHECK(model->compactionPressure(0.6) == Approx(5e6).epsilon(1e-12));
    CHECK(model->compactionPressure(0.65) == Approx(1.125e7).epsilon(1e-12));

    // Zero up to alphaMinFriction
    CHECK(model->compactionPressure(0.4) == 0);
    CHECK(model->compactionPressure(0.5) == 0);
    CHECK(model->compactionPressure(0) == 0);

    // The cap: constant denominator from alphaMax - alphaDeltaMin on
    const scalar a1 = 0.59, a2 = 0.62;
    CHECK
    (
        model->compactionPressure(a2)/model->compactionPressure(a1)
     == Approx(std::pow((a2 - 0.5)/(a1 - 0.5), 2)).epsilon(1e-12)
    );

    // Non-decreasing in alpha
    for (int i = 1; i < 8; ++i)
    {
        CHECK(model->compactionPressure(alphas[i]) >= model->compactionPressure(alphas[i-1]));
    }
}


TEST_CASE("compaction pressure: coefficients are read", "[sedimentStress][compaction]")
{
    const phases ph;
    dictionary coeffs;
    coeffs.add("alphaMinFriction", 0.45);
    coeffs.add("Fr", 0.1);
    coeffs.add("eta", 3);
    coeffs.add("p", 4);
    coeffs.add("alphaDeltaMin", 0.02);
    const autoPtr<SPH::sedimentStressModel> model = ph.model("JohnsonJackson", coeffs);

    const compactionLaw law{0.45, 0.1, 3, 4, 0.02};

    for (const scalar alpha : alphas)
    {
        INFO("alpha = " << alpha);
        CHECK(model->compactionPressure(alpha) == Approx(law.P(alpha)).epsilon(1e-12));
        CHECK(model->compactionModulus(alpha) == Approx(law.dPdAlpha(alpha)).epsilon(1e-12));
    }
    CHECK(model->compactionPressure(0.4) == 0);
    CHECK(model->compactionPressure(0.5) > 0);
}


TEST_CASE("compaction modulus: the derivative of the pressure", "[sedimentStress][compaction]")
{
    const phases ph;
    const autoPtr<SPH::sedimentStressModel> model = ph.model("JohnsonJackson");
    const compactionLaw law{0.5, 0.05, 2, 5, 0.01};

    // Below alphaMax - alphaDeltaMin: a central difference of P
    const scalar h = 1e-7;
    for (const scalar alpha : {0.51, 0.52, 0.55, 0.58, 0.585})
    {
        INFO("alpha = " << alpha);
        const scalar fd =
            (model->compactionPressure(alpha + h) - model->compactionPressure(alpha - h))/(2*h);
        CHECK(model->compactionModulus(alpha) == Approx(fd).epsilon(1e-6));
        CHECK(model->compactionModulus(alpha) > 0);
    }

    // Zero below alphaMinFriction
    CHECK(model->compactionModulus(0.4) == 0);
    CHECK(model->compactionModulus(0.5) == 0);
    CHECK(model->compactionModulus(0) == 0);

    // In the capped range the source's frictionalPressurePrime: finite,
    // positive, as written out
    for (const scalar alpha : {0.595, 0.6, 0.65, 1.0})
    {
        INFO("alpha = " << alpha);
        CHECK(model->compactionModulus(alpha) == Approx(law.dPdAlpha(alpha)).epsilon(1e-12));
        CHECK(std::isfinite(model->compactionModulus(alpha)));
        CHECK(model->compactionModulus(alpha) > 0);
    }
}


TEST_CASE("pressure of each model", "[sedimentStress][compaction]")
{
    const phases ph;
    const compactionLaw law{0.5, 0.05, 2, 5, 0.01};

    for (const word& name : wordList({"muI", "muIv", "JohnsonJackson", "JohnsonJacksonSchaeffer", "DruckerPrager"}))
    {
        const autoPtr<SPH::sedimentStressModel> model = ph.model(name);
        for (const scalar alpha : alphas)
        {
            INFO(name << " alpha = " << alpha);
            CHECK(model->pressure(alpha) == Approx(law.P(alpha)).epsilon(1e-12));
        }
    }

    // Schaeffer's own frictional pressure 1e24 (alpha - alphaMinFriction)^10
    const autoPtr<SPH::sedimentStressModel> schaeffer = ph.model("Schaeffer");
    for (const scalar alpha : alphas)
    {
        INFO("Schaeffer alpha = " << alpha);
        CHECK
        (
            schaeffer->pressure(alpha)
         == Approx(1e24*std::pow(std::max(alpha - 0.5, 0.0), 10)).epsilon(1e-12)
        );
    }
    // By hand: 1e24*0.1^10 = 1e14 Pa at alpha = 0.6
    CHECK(schaeffer->pressure(0.6) == Approx(1e14).epsilon(1e-12));

    const autoPtr<SPH::sedimentStressModel> none = ph.model("none");
    for (const scalar alpha : alphas)
    {
        CHECK(none->pressure(alpha) == 0);
    }
}


TEST_CASE("pressure modulus of each model is the slope of its own pressure", "[sedimentStress][compaction]")
{
    // The mixture cloud's stress wave speed uses pressureModulus(): it must
    // be the derivative of the pressure() the same model applies, also for
    // Schaeffer, whose pressure is not the compaction law
    const phases ph;
    const scalar h = 1e-7;
    for
    (
        const word& name
      : wordList({"muI", "muIv", "JohnsonJackson", "Schaeffer",
                  "JohnsonJacksonSchaeffer", "DruckerPrager"})
    )
    {
        const autoPtr<SPH::sedimentStressModel> model = ph.model(name);
        for (const scalar alpha : {0.51, 0.53, 0.55, 0.58})
        {
            INFO(name << " alpha = " << alpha);
            const scalar fd =
                (model->pressure(alpha + h) - model->pressure(alpha - h))/(2*h);
            CHECK(model->pressureModulus(alpha) == Approx(fd).epsilon(1e-5));
        }
    }
}


TEST_CASE("compaction law: maxStressWaveSpeed continues it linearly", "[sedimentStress][compaction]")
{
    const phases ph;
    const scalar c = 10;                    // [m/s]
    dictionary coeffs;
    coeffs.add("maxStressWaveSpeed", c);
    const autoPtr<SPH::sedimentStressModel> limited = ph.model("muI", coeffs);
    const autoPtr<SPH::sedimentStressModel> plain = ph.model("muI");
    const compactionLaw law{0.5, 0.05, 2, 5, 0.01};
    const scalar modulus = rhoS*c*c;

    // alpha* is where the law's own slope reaches rho^s c^2 (bisection of
    // the formula written out here)
    scalar lo = 0.5, hi = alphaMax - 0.01;
    for (int i = 0; i < 200; ++i)
    {
        const scalar mid = 0.5*(lo + hi);
        (law.dPdAlpha(mid) < modulus ? lo : hi) = mid;
    }
    const scalar alphaStar = 0.5*(lo + hi);
    INFO("alpha* = " << alphaStar);
    CHECK(limited->alphaStiff() == Approx(alphaStar).epsilon(1e-10));
    CHECK(plain->alphaStiff() > 1);

    // Below alpha*: the law itself (a bed at rest is unchanged)
    for (const scalar alpha : {0.4, 0.52, 0.55, alphaStar - 1e-6})
    {
        INFO("alpha = " << alpha);
        CHECK(limited->compactionPressure(alpha) == Approx(law.P(alpha)).epsilon(1e-12));
        CHECK(limited->compactionModulus(alpha) == Approx(law.dPdAlpha(alpha)).epsilon(1e-12));
    }

    // Above: the tangent line at alpha*, softer than the law
    for (const scalar alpha : {alphaStar + 1e-6, 0.58, 0.6, 0.65})
    {
        INFO("alpha = " << alpha);
        const scalar line = law.P(alphaStar) + modulus*(alpha - alphaStar);
        CHECK(limited->compactionPressure(alpha) == Approx(line).epsilon(1e-8));
        CHECK(limited->compactionModulus(alpha) == Approx(modulus).epsilon(1e-12));
        CHECK(limited->compactionPressure(alpha) < plain->compactionPressure(alpha));
    }

    // The stress wave speed never exceeds c
    for (scalar alpha = 0.5; alpha <= 0.7; alpha += 0.001)
    {
        CHECK(std::sqrt(limited->pressureModulus(alpha)/rhoS) <= c*(1 + 1e-12));
    }

    // Continuous at alpha*
    CHECK
    (
        limited->compactionPressure(alphaStar + 1e-9)
     == Approx(limited->compactionPressure(alphaStar - 1e-9)).epsilon(1e-6)
    );
}


TEST_CASE("compaction law: maxStressWaveSpeed must be positive", "[sedimentStress][compaction]")
{
    const phases ph;
    dictionary coeffs;
    coeffs.add("maxStressWaveSpeed", -1);
    const std::string message = ioErrorOf([&]{ ph.model("muI", coeffs); });
    REQUIRE_FALSE(message.empty());
    CHECK(message.find("'maxStressWaveSpeed'") != std::string::npos);
    CHECK(message.find("sphProperties") != std::string::npos);
}
