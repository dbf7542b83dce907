// The per-pair functions of the pair loop's planar pass (singlePhaseCloud,
// sumWaterTermsWith<true, ...>): for a pair in the x-y plane (r_ab and u_ab
// with exact-zero z components, g without z component) each model's XY
// function gives the same doubles as its full function, the z components
// left out (the full ones are +-0 there).  The pair loop's planar pass is
// bitwise equal to the full pass only if this holds for every pair.

#include "sphTestDictionaries.H"
#include "catch.hpp"
#include "viscosityModel.H"
#include "densityDiffusionModel.H"
#include "Morris.H"
#include "artificial.H"
#include "none.H"
#include "MolteniColagrossi.H"
#include "Fourtakas.H"
#include "typeInfo.H"
#include <random>

using namespace Foam;

using Foam::SPHtest::modelEntry;

namespace
{


//- In-plane pairs within the support 2h: random, with exact zeros of r_ab
//  and u_ab components and u_ab.r_ab of both signs
List<SPH::sphPair> planarPairs(const scalar h, const label n)
{
    std::mt19937 gen(19);
    std::uniform_real_distribution<double> unit(-1, 1);
    List<SPH::sphPair> pairs(n);
    for (label i = 0; i < n; ++i)
    {
        SPH::sphPair& p = pairs[i];
        const scalar rMax = 2*h/Foam::sqrt(scalar(2));
        scalar rx = rMax*unit(gen), ry = rMax*unit(gen);
        scalar ux = unit(gen), uy = unit(gen);
        if (i % 7 == 1) rx = 0;
        if (i % 7 == 2) ry = 0;
        if (i % 11 == 3) { ux = 0; uy = 0; }
        if (i % 13 == 4) uy = -0.0;
        p.rab = vector(rx, ry, 0);
        p.uab = vector(ux, uy, 0);
        p.r2 = rx*rx + ry*ry;
        p.F = -(1 + unit(gen)*unit(gen))/(h*h*h);
        p.rhoA = 1000*(1 + 0.01*unit(gen));
        p.rhoB = i % 5 == 0 ? p.rhoA : 1000*(1 + 0.01*unit(gen));
        p.mB = 1e-4*(1 + 0.1*unit(gen));
    }
    return pairs;
}

} // End anonymous namespace


TEST_CASE("planar viscosity: the same doubles as the full acceleration", "[planar]")
{
    const scalar h = 0.01, c0 = 20;
    dictionary coeffs;
    coeffs.add("alpha", 0.02);
    auto artificialPtr = SPH::viscosityModel::New(modelEntry("viscosity", "artificial", coeffs), 1e-6, h);
    auto MorrisPtr = SPH::viscosityModel::New(modelEntry("viscosity", "Morris"), 1e-6, h);
    const auto& art = refCast<const SPH::viscosityModels::artificial>(*artificialPtr);
    const auto& mor = refCast<const SPH::viscosityModels::Morris>(*MorrisPtr);

    label nonZero = 0, mismatches = 0;
    for (const SPH::sphPair& p : planarPairs(h, 2000))
    {
        for (const int model : {0, 1})
        {
            const vector full = model ? mor.acceleration(p, c0) : art.acceleration(p, c0);
            const vector xy = model ? mor.accelerationXY(p, c0) : art.accelerationXY(p, c0);
            if (!(full.x() == xy.x() && full.y() == xy.y() && full.z() == 0 && xy.z() == 0))
            {
                ++mismatches;
            }
            if (full.x() != 0) ++nonZero;
        }
    }
    CHECK(mismatches == 0);
    // Both branches of the artificial viscosity were taken
    CHECK(nonZero > 2000);
    CHECK(nonZero < 4000);
}


TEST_CASE("planar density diffusion: the same doubles as the full rate", "[planar]")
{
    const scalar h = 0.01, c0 = 20, rho0 = 1000;
    const vector g(0, -9.81, 0);
    label mismatches = 0, nonZero = 0;
    for (const word name : {"none", "MolteniColagrossi", "Fourtakas"})
    {
        auto ptr = SPH::densityDiffusionModel::New(modelEntry("densityDiffusion", name), h);
        for (const SPH::sphPair& p : planarPairs(h, 2000))
        {
            scalar full = 0, xy = 0;
            if (name == "none")
            {
                const auto& m = refCast<const SPH::densityDiffusionModels::none>(*ptr);
                full = m.rate(p, rho0, c0, g); xy = m.rateXY(p, rho0, c0, g);
            }
            else if (name == "MolteniColagrossi")
            {
                const auto& m = refCast<const SPH::densityDiffusionModels::MolteniColagrossi>(*ptr);
                full = m.rate(p, rho0, c0, g); xy = m.rateXY(p, rho0, c0, g);
            }
            else
            {
                const auto& m = refCast<const SPH::densityDiffusionModels::Fourtakas>(*ptr);
                full = m.rate(p, rho0, c0, g); xy = m.rateXY(p, rho0, c0, g);
            }
            // Equal (a zero of either sign adds the same to a sum started
            // at +0)
            if (!(full == xy))
            {
                ++mismatches;
            }
            if (full != 0) ++nonZero;
        }
    }
    CHECK(mismatches == 0);
    CHECK(nonZero > 2000);
}
