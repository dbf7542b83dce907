// Every model family: each registered type is selected by its name from a
// dictionary, and an unknown name stops with a FatalIOError listing the
// valid types.  Equations of state against their formulas.

#include "sphTestDictionaries.H"
#include "catch.hpp"
#include "equationOfState.H"
#include "viscosityModel.H"
#include "densityDiffusionModel.H"
#include "wallBoundary.H"
#include "timeScheme.H"
#include "sphTurbulenceModel.H"
#include "sphTestErrors.H"

using namespace Foam;
using Foam::SPHtest::ioErrorOf;

using Foam::SPHtest::modelEntry;

namespace
{


void checkListsAll(const std::string& msg, const wordList& valid)
{
    REQUIRE_FALSE(msg.empty());
    for (const word& name : valid)
    {
        CHECK(msg.find(name) != std::string::npos);
    }
    CHECK(msg.find("sphProperties") != std::string::npos);
}

} // End anonymous namespace


TEST_CASE("equations of state", "[equationOfState]")
{
    dictionary coeffs;
    coeffs.add("gamma", 7);
    coeffs.add("c0Coeff", 10);
    autoPtr<SPH::equationOfState> tait =
        SPH::equationOfState::New(modelEntry("equationOfState", "Tait", coeffs), 1000);
    CHECK(tait->type() == "Tait");

    // c0 = 10 sqrt(g H0), doc/model.md §3.3
    tait->setC0FromDepth(9.81, 0.1);
    CHECK(tait->c0() == Approx(10*std::sqrt(0.981)).epsilon(1e-12));

    // P = B[(rho/rho0)^7 - 1], B = c0^2 rho0/7
    const scalar B = sqr(tait->c0())*1000/7;
    CHECK(tait->p(1010) == Approx(B*(std::pow(1.01, 7) - 1)).epsilon(1e-12));
    CHECK(tait->rho(tait->p(1003.7)) == Approx(1003.7).epsilon(1e-12));

    autoPtr<SPH::equationOfState> lin =
        SPH::equationOfState::New(modelEntry("equationOfState", "linear"), 1000);
    lin->setC0(20);
    CHECK(lin->p(1001) == Approx(400).epsilon(1e-12));
    CHECK(lin->rho(800) == Approx(1002).epsilon(1e-12));

    // An explicit c0 wins over the depth rule
    dictionary given;
    given.add("c0", 33.0);
    autoPtr<SPH::equationOfState> fixed =
        SPH::equationOfState::New(modelEntry("equationOfState", "Tait", given), 1000);
    fixed->setC0FromDepth(9.81, 0.1);
    CHECK(fixed->c0() == 33.0);
}


TEST_CASE("each family selects its models by name", "[selection]")
{
    dictionary artificialCoeffs;
    artificialCoeffs.add("alpha", 0.01);
    for (const word name : {"Morris", "artificial"})
    {
        CHECK(SPH::viscosityModel::New(modelEntry("viscosity", name, artificialCoeffs), 1e-6, 0.01)->type() == name);
    }
    for (const word name : {"none", "MolteniColagrossi", "Fourtakas"})
    {
        CHECK(SPH::densityDiffusionModel::New(modelEntry("densityDiffusion", name), 0.01)->type() == name);
    }
    for (const word name : {"dummyParticles", "dynamic"})
    {
        CHECK(SPH::wallBoundary::New(modelEntry("wallBoundary", name))->type() == name);
    }
    for (const word name : {"Euler", "symplectic", "leapfrog", "Verlet"})
    {
        dictionary d;
        d.add("timeScheme", name);
        CHECK(SPH::timeScheme::New(d)->type() == name);
    }

    // Only the "none" model of density diffusion is inactive
    CHECK_FALSE(SPH::densityDiffusionModel::New(modelEntry("densityDiffusion", "none"), 0.01)->active());

    dictionary nutCoeffs;
    nutCoeffs.add("nut", 1e-4);
    for (const word name : {"laminar", "Smagorinsky", "constantEddyViscosity"})
    {
        CHECK(SPH::sphTurbulenceModel::New(modelEntry("turbulence", name, nutCoeffs), 0.01)->type() == name);
    }
    CHECK_FALSE(SPH::sphTurbulenceModel::New(modelEntry("turbulence", "laminar"), 0.01)->active());
}


TEST_CASE("Smagorinsky eddy viscosity of a simple shear", "[selection][turbulence]")
{
    // u = (gamma y, 0, 0): D_xy = gamma/2, sqrt(2 D:D) = gamma, so
    // nu_t = (Cs delta dp)^2 gamma
    const scalar gamma = 7.5, dp = 0.004, Cs = 0.15, delta = 1.5;
    dictionary coeffs;
    coeffs.add("Cs", Cs);
    coeffs.add("delta", delta);
    autoPtr<SPH::sphTurbulenceModel> model =
        SPH::sphTurbulenceModel::New(modelEntry("turbulence", "Smagorinsky", coeffs), dp);
    const symmTensor D(0, 0.5*gamma, 0, 0, 0, 0);
    CHECK(model->nut(D) == Approx(sqr(Cs*delta*dp)*gamma).epsilon(1e-12));
    // A pure rotation has no strain: no eddy viscosity
    CHECK(model->nut(symmTensor::zero) == 0);
}


TEST_CASE("unknown model names list the valid ones", "[selection][input]")
{
    checkListsAll
    (
        ioErrorOf([]{ SPH::equationOfState::New(modelEntry("equationOfState", "vanDerWaals"), 1000); }),
        {"equationOfState", "vanDerWaals", "Tait", "linear"}
    );
    checkListsAll
    (
        ioErrorOf([]{ SPH::viscosityModel::New(modelEntry("viscosity", "Bingham"), 1e-6, 0.01); }),
        {"viscosity", "Bingham", "Morris", "artificial"}
    );
    checkListsAll
    (
        ioErrorOf([]{ SPH::densityDiffusionModel::New(modelEntry("densityDiffusion", "Antuono"), 0.01); }),
        {"densityDiffusion", "Antuono", "none", "MolteniColagrossi", "Fourtakas"}
    );
    checkListsAll
    (
        ioErrorOf([]{ SPH::wallBoundary::New(modelEntry("wallBoundary", "mDBC")); }),
        {"wallBoundary", "mDBC", "dummyParticles", "dynamic"}
    );
    checkListsAll
    (
        ioErrorOf([]{ dictionary d; d.name() = "constant/sphProperties"; d.add("timeScheme", "RK4"); SPH::timeScheme::New(d); }),
        {"timeScheme", "RK4", "Euler", "symplectic", "leapfrog", "Verlet"}
    );

    // A bad enumeration value lists the valid ones too
    dictionary slip;
    slip.add("slip", "partialSlip");
    checkListsAll
    (
        ioErrorOf([&]{ SPH::wallBoundary::New(modelEntry("wallBoundary", "dummyParticles", slip)); }),
        {"partialSlip", "noSlip", "freeSlip"}
    );

    // Coefficients out of range name the keyword and the allowed range
    dictionary badAlpha;
    badAlpha.add("alpha", -1);
    const std::string msg =
        ioErrorOf([&]{ SPH::viscosityModel::New(modelEntry("viscosity", "artificial", badAlpha), 1e-6, 0.01); });
    checkListsAll(msg, {"alpha", "-1", "allowed range"});

    // A missing coefficient names the keyword
    checkListsAll
    (
        ioErrorOf([]{ SPH::viscosityModel::New(modelEntry("viscosity", "artificial"), 1e-6, 0.01); }),
        {"alpha"}
    );
}
