/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphPair.H"
#include "cubicSpline.H"
#include "WendlandC2.H"
#include "quinticSpline.H"
#include "Morris.H"
#include "artificial.H"
#include "none.H"
#include "MolteniColagrossi.H"
#include "Fourtakas.H"
#include <type_traits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace planarPairs
{

// The pair loop's operations, full or over x and y only (Planar: every z
// component of the operands is an exact zero, singlePhaseCloud::
// updateVolumesPlanar)

inline vector difference(const vector& a, const vector& b, std::false_type)
{
    return a - b;
}

inline vector difference(const vector& a, const vector& b, std::true_type)
{
    return vector(a.x() - b.x(), a.y() - b.y(), 0);
}

inline scalar dot(const vector& a, const vector& b, std::false_type)
{
    return a & b;
}

inline scalar dot(const vector& a, const vector& b, std::true_type)
{
    return a.x()*b.x() + a.y()*b.y();
}

inline scalar magSqr(const vector& a, std::false_type)
{
    return Foam::magSqr(a);
}

inline scalar magSqr(const vector& a, std::true_type)
{
    return a.x()*a.x() + a.y()*a.y();
}

inline vector scaled(const scalar s, const vector& a, std::false_type)
{
    return s*a;
}

inline vector scaled(const scalar s, const vector& a, std::true_type)
{
    return vector(s*a.x(), s*a.y(), 0);
}

//- sum += v (Planar: sum's z left as it is)
inline void add(vector& sum, const vector& v, std::false_type)
{
    sum += v;
}

inline void add(vector& sum, const vector& v, std::true_type)
{
    sum.x() += v.x();
    sum.y() += v.y();
}

//- sum -= s*v (Planar: sum's z left as it is)
inline void subtractScaled
(
    vector& sum,
    const scalar s,
    const vector& v,
    std::false_type
)
{
    sum -= s*v;
}

inline void subtractScaled
(
    vector& sum,
    const scalar s,
    const vector& v,
    std::true_type
)
{
    sum.x() -= s*v.x();
    sum.y() -= s*v.y();
}

template<class Viscosity>
inline vector viscous
(
    const Viscosity& viscosity,
    const sphPair& pair,
    const scalar c0,
    std::false_type
)
{
    return viscosity.acceleration(pair, c0);
}

template<class Viscosity>
inline vector viscous
(
    const Viscosity& viscosity,
    const sphPair& pair,
    const scalar c0,
    std::true_type
)
{
    return viscosity.accelerationXY(pair, c0);
}

template<class Diffusion>
inline scalar diffusion
(
    const Diffusion& model,
    const sphPair& pair,
    const scalar rho0,
    const scalar c0,
    const vector& g,
    std::false_type
)
{
    return model.rate(pair, rho0, c0, g);
}

template<class Diffusion>
inline scalar diffusion
(
    const Diffusion& model,
    const sphPair& pair,
    const scalar rho0,
    const scalar c0,
    const vector& g,
    std::true_type
)
{
    return model.rateXY(pair, rho0, c0, g);
}

} // End namespace planarPairs
} // End namespace SPH
} // End namespace Foam


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class Volume>
void Foam::SPH::singlePhaseCloud::updateEddyViscosity(const Volume& volumeOf)
{
    if (nut_.empty()) return;

    const Vector<label>& solD = mesh_.solutionD();
    scalar maxNut = 0;
    const label nOwned = nOwnedFluid();
    const label n = x_.size();
    kernelPairs& pairs = kernelScratch();

    // Inside the evaluation's parallel region: the particles shared out
    #pragma omp for schedule(dynamic, sphChunk) nowait
    for (label a = 0; a < nFluid_; ++a)
    {
        // G_ij = sum_b V_b (gradW)_i (u_b - u_a)_j; wall neighbours with
        // the wall boundary's velocity
        gatherKernelPairs(a, n, true, pairs);
        tensor G(Zero);
        for (label k = 0; k < pairs.size(); ++k)
        {
            const label b = pairs.b[k];
            const vector ub = b >= nFluid_ ? uWall_[b] : u_[b];
            G += volumeOf(b)*((pairs.f[k]*pairs.rab[k])*(ub - u_[a]));
        }
        symmTensor D(symm(G));
        // The empty direction of a 2D case carries no strain
        if (solD.x() < 0) { D.xx() = 0; D.xy() = 0; D.xz() = 0; }
        if (solD.y() < 0) { D.xy() = 0; D.yy() = 0; D.yz() = 0; }
        if (solD.z() < 0) { D.xz() = 0; D.yz() = 0; D.zz() = 0; }
        nut_[a] = turbulence_->nut(D);
        // Owned particles only (the halo's outer edge lacks neighbours)
        if (a < nOwned) maxNut = max(maxNut, nut_[a]);
    }

    // The team's largest value (a barrier: every nut_ is set after it)
    maxNut = maxReduction_.reduce(maxNut, maxOp<scalar>());
    countEvaluations(termName("turbulence", turbulence_->type()), nFluid_);
    #pragma omp master
    maxNut_ = maxNut;
}


template
<
    bool Planar,
    class Kernel,
    class Viscosity,
    class Diffusion,
    class Volume,
    class ExtraTerms
>
inline Foam::SPH::singlePhaseCloud::waterSums
Foam::SPH::singlePhaseCloud::sumWaterTermsWith
(
    const Kernel& W,
    const Viscosity& viscosity,
    const Diffusion& diffusion,
    const label a,
    const Volume& volumeOf,
    const ExtraTerms& extra
) const
{
    const labelList& start = search_.neighbourStart();
    const labelList& nbr = search_.neighbours();
    const scalar r2Max = sqr(search_.radius());
    const scalar norm = W.norm();
    const scalar invH = W.invH();
    const scalar c0 = eos_->c0();
    const scalar rho0 = eos_->rho0();
    const bool wallViscosity = wallBoundary_->noSlip();
    const bool diffuse = diffusion.active();
    const bool turbulent = nut_.size() > 0;
    const scalar eta2 = 0.01*h_*h_;
    const scalar rContact = wallBoundary_->contactDistance()*dp_;
    const scalar rContact2 = sqr(rContact);
    const scalar pContact = rho0*sqr(c0);

    const point& xa = x_[a];
    const vector& ua = u_[a];
    const scalar pa = p_[a];

    waterSums s;
    sphPair pair;
    pair.rhoA = rho_[a];
    label nPairs = 0;

    const std::integral_constant<bool, Planar> xy{};

    for (label k = start[a]; k < start[a + 1]; ++k)
    {
        const label b = nbr[k];
        pair.rab = planarPairs::difference(xa, x_[b], xy);
        pair.r2 = planarPairs::magSqr(pair.rab, xy);

        // A candidate of the Verlet list beyond the support: no pair
        if (pair.r2 >= r2Max) continue;
        ++nPairs;

        const bool bIsWall = b >= nFluid_;
        const scalar Vb = volumeOf(b);

        // The kernel gradient factor F(r) (kernel::F, inlined)
        const scalar r = sqrt(pair.r2);
        pair.F = r > VSMALL ? norm*W.dwdq(r*invH)*invH/r : 0;
        pair.rhoB = rho_[b];
        pair.mB = Vb*rho_[b];

        const vector gradW = planarPairs::scaled(pair.F, pair.rab, xy);

        // Walls are at rest in the continuity equation
        if (bIsWall)
        {
            s.continuity += Vb*planarPairs::dot(ua, gradW, xy);
            scalar pWall = p_[b];
            if (pair.r2 < rContact2)
            {
                pWall += pContact*(1 - r/rContact);
            }
            planarPairs::subtractScaled
            (
                s.pressureWall, Vb*(pa + pWall), gradW, xy
            );
        }
        else
        {
            s.continuity +=
                Vb*planarPairs::dot(planarPairs::difference(ua, u_[b], xy), gradW, xy);
            planarPairs::subtractScaled
            (
                s.pressureFluid, Vb*(pa + p_[b]), gradW, xy
            );
        }

        if (!bIsWall || wallViscosity)
        {
            pair.uab =
                planarPairs::difference(ua, bIsWall ? uWall_[b] : u_[b], xy);
            vector viscous = planarPairs::viscous(viscosity, pair, c0, xy);
            if (turbulent)
            {
                const scalar nutB = bIsWall ? nut_[a] : nut_[b];
                const scalar nutAB = 0.5*(nut_[a] + nutB);
                planarPairs::add
                (
                    viscous,
                    planarPairs::scaled
                    (
                        4*pair.mB*nutAB*pair.F*pair.r2
                       /((pair.rhoA + pair.rhoB)*(pair.r2 + eta2)),
                        pair.uab,
                        xy
                    ),
                    xy
                );
            }
            planarPairs::add
            (
                bIsWall ? s.viscousWall : s.viscousFluid, viscous, xy
            );
        }

        if (diffuse && !bIsWall)
        {
            s.diffusion +=
                planarPairs::diffusion(diffusion, pair, rho0, c0, g_, xy);
        }

        extra(b, bIsWall, pair, Vb, gradW);
    }

    if (a < pairCount_.size()) pairCount_[a] = nPairs;
    return s;
}


template<bool Planar, class Volume, class ExtraTerms>
inline Foam::SPH::singlePhaseCloud::waterSums
Foam::SPH::singlePhaseCloud::sumWaterTerms
(
    const label a,
    const Volume& volumeOf,
    const ExtraTerms& extra
) const
{
    // The pair loop compiled for the case's kernel, viscosity and density
    // diffusion (pairModels_, set at construction), their per-pair
    // functions inlined; other models through their virtual functions
    // (the full pass only: their XY functions are not virtual)
    #define sphWaterTermsCase(k, Kernel, v, Viscosity, d, Diffusion)          \
        case pairModelsCode(k, v, d):                                         \
            return sumWaterTermsWith<Planar>                                  \
            (                                                                 \
                static_cast<const kernels::Kernel&>(*kernel_),                \
                static_cast<const viscosityModels::Viscosity&>(*viscosity_),  \
                static_cast<const densityDiffusionModels::Diffusion&>         \
                (                                                             \
                    *densityDiffusion_                                        \
                ),                                                            \
                a, volumeOf, extra                                            \
            );
    #define sphWaterTermsCases(k, Kernel, v, Viscosity)                       \
        sphWaterTermsCase(k, Kernel, v, Viscosity, 0, none)                   \
        sphWaterTermsCase(k, Kernel, v, Viscosity, 1, MolteniColagrossi)      \
        sphWaterTermsCase(k, Kernel, v, Viscosity, 2, Fourtakas)
    #define sphWaterTermsKernel(k, Kernel)                                    \
        sphWaterTermsCases(k, Kernel, 0, Morris)                              \
        sphWaterTermsCases(k, Kernel, 1, artificial)

    switch (pairModels_)
    {
        sphWaterTermsKernel(0, cubicSpline)
        sphWaterTermsKernel(1, WendlandC2)
        sphWaterTermsKernel(2, quinticSpline)
        default:
            return sumWaterTermsWith<false>
            (
                *kernel_, *viscosity_, *densityDiffusion_, a, volumeOf, extra
            );
    }

    #undef sphWaterTermsKernel
    #undef sphWaterTermsCases
    #undef sphWaterTermsCase
}

// ************************************************************************* //
