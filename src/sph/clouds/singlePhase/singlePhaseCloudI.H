/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphPair.H"

// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class Volume>
void Foam::SPH::singlePhaseCloud::updateEddyViscosity(const Volume& volumeOf)
{
    if (nut_.empty()) return;

    const labelList& start = search_.neighbourStart();
    const labelList& nbr = search_.neighbours();
    const kernel& W = *kernel_;
    const Vector<label>& solD = mesh_.solutionD();
    scalar maxNut = 0;
    const label nOwned = nOwnedFluid();

    #pragma omp parallel for schedule(static) reduction(max:maxNut)
    for (label a = 0; a < nFluid_; ++a)
    {
        // G_ij = sum_b V_b (gradW)_i (u_b - u_a)_j; wall neighbours with
        // the wall boundary's velocity
        tensor G(Zero);
        for (label k = start[a]; k < start[a + 1]; ++k)
        {
            const label b = nbr[k];
            const vector rab = x_[a] - x_[b];
            const vector ub = b >= nFluid_ ? uWall_[b] : u_[b];
            G += volumeOf(b)*((W.F(mag(rab))*rab)*(ub - u_[a]));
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
    countEvaluations(termName("turbulence", turbulence_->type()), nFluid_);
    maxNut_ = maxNut;
}


template<class Volume, class ExtraTerms>
inline Foam::SPH::singlePhaseCloud::waterSums
Foam::SPH::singlePhaseCloud::sumWaterTerms
(
    const label a,
    const Volume& volumeOf,
    const ExtraTerms& extra
) const
{
    const labelList& start = search_.neighbourStart();
    const labelList& nbr = search_.neighbours();
    const kernel& W = *kernel_;
    const scalar c0 = eos_->c0();
    const scalar rho0 = eos_->rho0();
    const bool wallViscosity = wallBoundary_->noSlip();
    const bool diffuse = densityDiffusion_->active();
    const bool turbulent = nut_.size() > 0;
    const scalar eta2 = 0.01*h_*h_;
    const scalar rContact = wallBoundary_->contactDistance()*dp_;
    const scalar rContact2 = sqr(rContact);
    const scalar pContact = rho0*sqr(c0);

    waterSums s;
    sphPair pair;
    pair.rhoA = rho_[a];

    for (label k = start[a]; k < start[a + 1]; ++k)
    {
        const label b = nbr[k];
        const bool bIsWall = b >= nFluid_;
        const scalar Vb = volumeOf(b);

        pair.rab = x_[a] - x_[b];
        pair.r2 = magSqr(pair.rab);
        pair.F = W.F(sqrt(pair.r2));
        pair.rhoB = rho_[b];
        pair.mB = Vb*rho_[b];

        const vector gradW = pair.F*pair.rab;

        // Walls are at rest in the continuity equation
        const vector ub = bIsWall ? vector::zero : u_[b];
        s.continuity += Vb*((u_[a] - ub) & gradW);
        if (bIsWall)
        {
            scalar pWall = p_[b];
            if (pair.r2 < rContact2)
            {
                pWall += pContact*(1 - sqrt(pair.r2)/rContact);
            }
            s.pressureWall -= (Vb*(p_[a] + pWall))*gradW;
        }
        else
        {
            s.pressureFluid -= (Vb*(p_[a] + p_[b]))*gradW;
        }

        if (!bIsWall || wallViscosity)
        {
            pair.uab = u_[a] - (bIsWall ? uWall_[b] : u_[b]);
            vector viscous = viscosity_->acceleration(pair, c0);
            if (turbulent)
            {
                const scalar nutB = bIsWall ? nut_[a] : nut_[b];
                const scalar nutAB = 0.5*(nut_[a] + nutB);
                viscous +=
                    (4*pair.mB*nutAB*pair.F*pair.r2
                   /((pair.rhoA + pair.rhoB)*(pair.r2 + eta2)))*pair.uab;
            }
            (bIsWall ? s.viscousWall : s.viscousFluid) += viscous;
        }

        if (diffuse && !bIsWall)
        {
            s.diffusion += densityDiffusion_->rate(pair, rho0, c0, g_);
        }

        extra(b, bIsWall, pair, Vb, gradW);
    }

    return s;
}

// ************************************************************************* //
