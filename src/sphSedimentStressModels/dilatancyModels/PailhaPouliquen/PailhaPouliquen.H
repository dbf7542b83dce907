/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::dilatancyModels::PailhaPouliquen

Description
    Dilatancy of a sheared grain skeleton relaxing to a rate-dependent
    packing (Roux & Radjai 1998; Pailha & Pouliquen 2009):
        tan(psi) = K (alpha^s - alpha_eq(J)),
    J the dimensionless number of the sediment stress model's friction law,
    with the steady-shear packing
        alpha_eq(I)   = alphaC/(1 + b I)          (muI, inertial number;
                                                   b = 0.31 as sedFoam's
                                                   MuIdila and the GDR MiDi's
                                                   linear law alpha_max -
                                                   Delta alpha I to first order)
        alpha_eq(I_v) = alphaC/(1 + b sqrt(I_v))  (muIv, viscous number;
                                                   b = 1: Boyer, Guazzelli &
                                                   Pouliquen 2011's
                                                   phi_c/(1 + I_v^(1/2)))
    alphaC the packing of steady shear at J -> 0 (the critical state).
    tan(psi) enters
    - the friction coefficient: mu = mu(J) + tan(psi), bounded below by 0
      (Pailha & Pouliquen 2009, eq. 2.9), and
    - the plastic volume change, the flow rule div u^s = |D| tan(psi)
      (Pailha & Pouliquen 2009, eq. 2.8; Roux & Radjai 1998), carried by
      the structural packing alpha_0 of the contact network, whose
      compaction law gives the contact pressure
          P^s = P_c(alpha^s - alpha_0 + alphaMinFriction),
          D alpha_0/Dt = -alpha^s |D| tan(psi)
      (the elasto-plastic form of Montella et al. 2021; dilatancyModel.H).

    The pore-pressure feedback (Iverson 2000; Pailha et al. 2008; Rondon,
    Pouliquen & Aussillous 2011) is not a term of this model: it comes from
    the mixture's continuity.  A dense skeleton (alpha^s > alpha_eq)
    sheared at a fixed volume gains contact pressure at
    P_c' alpha^s |D| tan(psi), which pushes its grains apart; the sediment
    leaving a particle leaves its water a larger volume (rho^f falls: a
    negative excess pore pressure), whose gradient and the drag of the
    water drawn in hold the grains: the skeleton dilates only as fast as
    the water can flow in through it, and meanwhile its raised contact
    pressure raises its friction.  A loose skeleton contracts, loses its
    contact pressure and its weight goes onto the water (positive excess
    pore pressure): it flows at once.

    Shear-induced pressure: in steady shear alpha_0 moves until alpha^s =
    alpha_eq(J(P^s, |D|)), which is the shear-induced pressure of the
    dense regime written the other way round (for muI:
    P^s = rho^s d^2 |D|^2 (b alpha^s/(alphaC - alpha^s))^2; for muIv:
    P^s = mu^f |D| (b alpha^s/(alphaC - alpha^s))^2, the Boyer et al.
    law that sedFoam's PPressure models add to the contact pressure).  It
    is therefore not added here: the elasto-plastic contact pressure
    carries that load already (adding it would count it twice), and
    below the network's structural packing, where P_c = 0, alpha_0 follows
    alpha^s down until the contacts carry the load again.

    Simplifications (all of them):
    - alpha_0 is carried by the particle (which moves with the water), not
      with the grains' drift relative to the water (small in a dense
      skeleton, Darcy-limited); sediment settling into a particle takes
      its alpha_0;
    - tan(psi) is bounded to [-maxTanPsi, maxTanPsi] (sedFoam's bound,
      0.5): where P^s -> 0 the number J is unbounded (P^s is bounded below
      by SMALL in J, as in the stress model) and alpha_eq -> 0;
    - mu(J) + tan(psi) >= 0;
    - the flow rule uses the skeleton's whole shear rate |D| (the
      rheology has no elastic shear strain to split off);
    - alpha_0 is bounded to [0, alphaMax] and not evolved where alpha^s <
      alphaMinFriction (no contact network).

    Defaults: K = 4.09 (Pailha & Pouliquen 2009's fit to Pailha et al.
    2008), alphaC = 0.585 (Boyer et al. 2011; sedFoam's alpha_c), b as
    above, maxTanPsi = 0.5.  alphaC must lie in (alphaMinFriction,
    alphaMax).

    References:
    - Pailha, M. & Pouliquen, O. 2009 A two-phase flow description of the
      initiation of underwater granular avalanches. J. Fluid Mech. 633,
      115-135.
    - Pailha, M., Nicolas, M. & Pouliquen, O. 2008 Initiation of underwater
      granular avalanches: influence of the initial volume fraction. Phys.
      Fluids 20, 111701.
    - Roux, S. & Radjai, F. 1998 Texture-dependent rigid-plastic behaviour.
      In Physics of Dry Granular Media (NATO ASI E 350), 229-236.
    - Boyer, F., Guazzelli, E. & Pouliquen, O. 2011 Unifying suspension and
      granular rheology. Phys. Rev. Lett. 107, 188301.
    - Rondon, L., Pouliquen, O. & Aussillous, P. 2011 Granular collapse in
      a fluid: role of the initial volume fraction. Phys. Fluids 23,
      073301.
    - Iverson, R. M. et al. 2000 Acute sensitivity of landslide rates to
      initial soil porosity. Science 290, 513-516.
    - Montella, E. P., Chauchat, J., Chareyre, B., Bonamy, C. & Hsu, T.-J.
      2021 A two-fluid model for immersed granular avalanches with
      dilatancy effects. J. Fluid Mech. 925, A13.

Usage
    In constant/sphProperties (with sedimentStress muI or muIv):
    \verbatim
    dilatancy
    {
        type        PailhaPouliquen;
        K           4.09;       // > 0
        alphaC      0.585;      // (alphaMinFriction, alphaMax)
        b           0.31;       // > 0 (default 0.31 with muI, 1 with muIv)
        maxTanPsi   0.5;        // > 0
        porePressure contact;   // or consolidation: the volume change as
                                // an excess pore pressure drained by
                                // Darcy flow (dilatancyModel.H)
        swellingRatio 0.2;      // optional, with consolidation: kappa/lambda
                                // in (0, 1], the modulus of the effective
                                // stress, 1/r stiffer below sigma'_c
                                // (dilatancyModel.H); absent: the drained
                                // modulus for loading and unloading
    }
    \endverbatim
    The initial alpha.<sediment> is the packing of the grains: alpha_0 is
    set to it (alphaMinFriction where it is lower), and with
    sedimentInitialisation lithostatic the elastic compaction that carries
    the weight is added to it.  The compaction law should then be stiff
    (its elastic strain under the weight small against alphaC - alpha^s;
    bounded by maxStressWaveSpeed) and alphaMax above the densest packing
    plus that strain.

SourceFiles
    PailhaPouliquen.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_dilatancyModels_PailhaPouliquen_H
#define SPH_dilatancyModels_PailhaPouliquen_H

#include "dilatancyModel.H"

namespace Foam
{
namespace SPH
{
namespace dilatancyModels
{

class PailhaPouliquen
:
    public dilatancyModel
{
    // Private Data

        //- Dilatancy coefficient K of tan(psi) = K (alpha - alpha_eq)
        const scalar K_;

        //- Packing of steady shear at J -> 0
        const scalar alphaC_;

        //- Coefficient of J in alpha_eq
        const scalar b_;

        //- Bound of |tan(psi)|
        const scalar maxTanPsi_;


public:

    //- Runtime type information
    TypeName("PailhaPouliquen");

    // Constructors

        PailhaPouliquen
        (
            const dictionary& dict,
            const phase& sediment,
            const numberType number,
            const scalar alphaMinFriction
        );

    //- Destructor
    virtual ~PailhaPouliquen() = default;

    // Member Functions

        //- alphaC/(1 + b J) (inertial) or alphaC/(1 + b sqrt(J)) (viscous)
        virtual scalar alphaEq(const scalar J) const;

        //- K (alphaS - alpha_eq(J)), bounded by maxTanPsi
        virtual scalar tanPsi(const scalar alphaS, const scalar J) const;

        scalar K() const noexcept { return K_; }
        scalar alphaC() const noexcept { return alphaC_; }
        scalar b() const noexcept { return b_; }
        scalar maxTanPsi() const noexcept { return maxTanPsi_; }
};

} // End namespace dilatancyModels
} // End namespace SPH
} // End namespace Foam

#endif
