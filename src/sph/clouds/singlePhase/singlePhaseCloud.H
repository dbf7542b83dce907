/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::singlePhaseCloud

Description
    Weakly compressible single-phase (water) SPH cloud: the reference
    paper's eqs. (16)-(17) with alpha^s = 0,
        drho_a/dt = rho_a sum_b V_b (u_a - u_b) . grad_a W_ab + D_a
        du_a/dt   = -1/rho_a sum_b V_b (P_a + P_b) grad_a W_ab + Theta_a + g
    with V_b = m_b/rho_b, D_a the selected density diffusion (between fluid
    particles) and Theta_a the selected viscous term.  Wall particles take
    part with the state set by the wall boundary model; in the continuity
    equation they move with the wall (at rest).

    With a turbulence model (turbulence Smagorinsky) the eddy viscosity
    nu_t of each fluid particle, from the SPH strain rate of the water
    velocity at the start of the evaluation, adds Morris's term with the
    pair mean (nu_t,a + nu_t,b)/2 (nu_t,a for a wall neighbour):
        4 m_b nu_t,ab (r_ab.gradW) u_ab / ((rho_a + rho_b)(r_ab^2 + 0.01 h^2))
    to the selected viscous term, and bounds the step by
    0.125 h^2/max(nu_t).  The field nut is written with the particles.

Usage
    \verbatim
    cloudType       singlePhase;
    \endverbatim
    and the keywords of sphCloud.

SourceFiles
    singlePhaseCloud.C
    singlePhaseCloudI.H
    singlePhaseCloudDiagnosis.C

\*---------------------------------------------------------------------------*/

#ifndef sph_singlePhaseCloud_H
#define sph_singlePhaseCloud_H

#include "sphCloud.H"
#include "sphTurbulenceModel.H"

namespace Foam
{
namespace SPH
{

class singlePhaseCloud
:
    public sphCloud
{
protected:

    // Protected Data Types

        //- The water terms of one fluid particle, summed over its neighbours
        struct waterSums
        {
            //- sum V_b (u_a - u_b).gradW (walls at rest)
            scalar continuity = 0;
            //- Density diffusion rate (fluid neighbours)
            scalar diffusion = 0;
            //- -sum V_b (P_a + P_b) gradW from fluid and from wall neighbours
            vector pressureFluid = Zero;
            vector pressureWall = Zero;
            //- Viscous acceleration from fluid and from wall neighbours
            vector viscousFluid = Zero;
            vector viscousWall = Zero;
        };


    // Protected Data

        //- Sub-particle turbulence of the water (laminar: inactive)
        autoPtr<sphTurbulenceModel> turbulence_;

        //- Eddy viscosity of the fluid particles, 0 on walls (allocated
        //  only with an active turbulence model; recomputed at every
        //  evaluation, so it is not carried through reordering)
        scalarField nut_;

        //- Largest nut_ of the last evaluation
        scalar maxNut_;

        //- Volume m/rho of every particle at the evaluation
        scalarField volume_;

        //- pairModelsCode of the kernel and pair models (-1: other types)
        const label pairModels_;


    // Protected Member Functions

        //- nut_ from the water strain rate, V_b = volumeOf(b)
        template<class Volume>
        void updateEddyViscosity(const Volume& volumeOf);

        //- The code of a kernel (0 cubicSpline, 1 WendlandC2, 2
        //  quinticSpline), viscosity (0 Morris, 1 artificial) and density
        //  diffusion (0 none, 1 MolteniColagrossi, 2 Fourtakas)
        static constexpr label pairModelsCode
        (
            const label k,
            const label v,
            const label d
        )
        {
            return 6*k + 3*v + d;
        }

        //- pairModelsCode of this cloud's models, -1 if one of them is of
        //  another type
        label pairModels() const;

        //- sumWaterTerms with the given kernel and models: their per-pair
        //  functions are inlined when the types are the final model
        //  classes (the base classes: virtual calls).  Planar: every pair
        //  in the x-y plane (planarXY), r_ab, gradW, u_ab and the vector
        //  sums taken over x and y only, with the models' XY functions
        //  (final model classes only); the z components of the sums stay
        //  +0, as the full sums of exact +-0 terms do
        template
        <
            bool Planar,
            class Kernel,
            class Viscosity,
            class Diffusion,
            class Volume,
            class ExtraTerms
        >
        inline waterSums sumWaterTermsWith
        (
            const Kernel& W,
            const Viscosity& viscosity,
            const Diffusion& diffusion,
            const label a,
            const Volume& volumeOf,
            const ExtraTerms& extra
        ) const;

        //- The water terms of fluid particle a: the one pair loop of every
        //  cloud type.  volumeOf(b) gives V_b; extra(b, bIsWall, pair, Vb,
        //  gradW) adds a derived cloud's own terms in the same loop.  The
        //  loop is compiled for each combination of kernel, viscosity and
        //  density diffusion (sumWaterTermsWith, chosen by pairModels_);
        //  the sums add the pairs in the order of the neighbour list
        //  (ascending neighbour index) and skip its candidates beyond the
        //  support.
        template<bool Planar = false, class Volume, class ExtraTerms>
        inline waterSums sumWaterTerms
        (
            const label a,
            const Volume& volumeOf,
            const ExtraTerms& extra
        ) const;

        //- Rates of fluid particle a (Planar: sumWaterTerms' planar pass)
        template<bool Planar>
        void fluidRates(const label a);

        //- Inside the evaluation's team: the particle volumes V = m/rho
        //  (volume_) and whether the pairs lie in the x-y plane, exactly:
        //  every particle at the first one's z, no z component of gravity,
        //  of the fluid's velocity or of the walls' (uWall_); NaN counts as
        //  off the plane.  Then the z terms of every pair sum are products
        //  with an exact +-0: a sum started at +0 stays +0 whatever their
        //  sign (in round-to-nearest a sum is -0 only if both terms are),
        //  and the dot products differ at most in the sign of a zero, which
        //  none of their uses (the sums, the >= 0 test of the artificial
        //  viscosity) can tell: the planar pass gives the same doubles.
        //  One barrier (the count's reduction) after the loop.
        bool updateVolumesPlanar();

        //- Count one evaluation per fluid particle of the water terms
        //  (pressure, viscosity, density diffusion) of a pass of the rates
        void countWaterTerms();

        //- Continuity rate of wall particle w (walls that evolve density)
        void wallContinuity(const label w);

        //- drhodt of the wall particles: continuity for walls that evolve
        //  their density, zero for the others (work-shared, no barrier)
        void wallRates();

        //- All pair interactions (on the evaluation's team, sphCloud)
        virtual void computeRates();

        //- Adds nut (parallel exchanges)
        virtual void particleFields(particleFieldRefs& f);

        //- Add nut to the written fields when turbulence is active
        virtual void collectOutputFields(particleWriter::fields& f) const;

        //- The terms of fluidRates' acceleration of particle a, for the
        //  blow-up diagnosis (singlePhaseCloudDiagnosis.C)
        virtual void accelerationTerms
        (
            const label a,
            wordList& names,
            List<vector>& terms
        ) const;


public:

    //- Runtime type information
    TypeName("singlePhase");


    // Constructors

        singlePhaseCloud
        (
            const word& cloudName,
            const fvMesh& mesh,
            const dictionary& dict
        );


    //- Destructor
    virtual ~singlePhaseCloud() = default;


    // Member Functions

        //- The sphCloud step bounded by the eddy viscosity
        virtual scalar deltaT(const scalar maxDeltaT);

        //- The terms this scene evaluates (printed by the solver at start)
        virtual wordList activeTerms() const;

        //- Eddy viscosity (empty unless turbulence is active)
        const scalarField& nut() const noexcept { return nut_; }
};


} // End namespace SPH
} // End namespace Foam

#include "singlePhaseCloudI.H"

#endif
