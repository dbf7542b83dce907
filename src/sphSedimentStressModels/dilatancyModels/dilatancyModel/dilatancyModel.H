/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::dilatancyModel

Description
    Base class of the dilatancy closures of the grain skeleton (not in the
    reference paper): a packing denser than the steady-shear (critical)
    packing alpha_eq must dilate to shear, a looser one contracts (Reynolds
    1885; Roux & Radjai 1998).  With the dilatancy angle psi,
        tan(psi) = K (alpha^s - alpha_eq(J)),
    J the dimensionless number of the friction law (the inertial number I
    of muI or the viscous number I_v of muIv), the skeleton's plastic
    volume change follows the flow rule of Pailha & Pouliquen (2009),
        div u^s_plastic = |D| tan(psi),
    and the friction coefficient becomes mu(J) + tan(psi).  The packing
    relaxes to alpha_eq(J) as the skeleton shears, at the rate |D| K.

    The volume change is carried by the contact pressure (an elasto-plastic
    normal stress, as Montella et al. 2021 do for sedFoam): each particle
    keeps the structural packing alpha_0 of its contact network, the
    packing at which the network carries no load, which moves with the
    plastic strain,
        D alpha_0/Dt = -alpha^s |D| tan(psi),
    and the compaction law of the stress model acts on the elastic part
    of the packing only,
        P^s = P_c(alpha^s - alpha_0 + alphaMinFriction)
    (alpha_0 = alphaMinFriction without dilatancy: the law as it stands).
    Under shear at a fixed volume (undrained) the contact pressure of a
    dense skeleton therefore rises at the rate P_c' alpha^s |D| tan(psi):
    the load the pore-pressure deficit of the dilating skeleton puts on
    the grains; where the water can flow in the skeleton dilates at
    |D| tan(psi) instead.  A loose skeleton loses its contact pressure
    the same way and its load goes onto the water.  See
    PailhaPouliquen.H for the law, and mixtureCloud for how alpha_0 is
    carried.

    Pore pressure of the volume change (porePressure, opt-in): with
    porePressure contact (the default) the plastic volume change loads the
    contact network as above.  With porePressure consolidation the plastic
    volume change is a source of an excess pore pressure p_e carried by
    each particle instead, drained by Darcy flow through the drag (the
    consolidation equation of Terzaghi and Biot, with the dilatancy source
    of Iverson 2000 / 2005 and Pailha & Pouliquen 2009):
        D p_e/Dt = -M |D| tan(psi) + div(c_v grad p_e),
        M = alpha^s P_c'(e)              (the skeleton's constrained modulus,
                                          e the elastic packing),
        c_v = M k/eta = M (1 - alpha^s)^2/beta(alpha^s, 0)
                                         (k/eta of Darcy's law from the drag
                                          coefficient beta at zero slip),
    p_e = 0 where the grains do not touch (clear water: a drained face),
    no flux through walls, and the effective-stress principle (Terzaghi):
    the friction law (mu P^s and the number J) acts on the effective
    normal stress P^s - p_e >= 0, while the total stress of the momentum
    equations, p + P^s, is that of the drained skeleton: alpha_0 keeps its
    initial value and P^s = P_c(alpha^s - alpha_0 + alphaMinFriction)
    follows the packing of the grains, without the elastic jump of the
    contact form.  A dilating skeleton sheared where its water cannot
    follow gains strength by its suction, but its face, drained within
    dp^2/c_v, carries the same total stress as the water beside it; a
    contracting one loses its friction until its excess pore pressure has
    drained (the consolidation time h^2/c_v).  p_e is bounded above by P^s
    (a liquefied skeleton carries nothing).  Simplifications: the water
    drawn in or driven out by p_e is not moved in the mixture (the
    drainage's volume change, ~|tan(psi)| times the shear strain, is left
    out of alpha^s); p_e does not act on the momentum (the total stress
    does not change, only its split); no cavitation bound on the suction.

    Swelling stiffness (swellingRatio, opt-in, porePressure consolidation
    only): without it M is the tangent of the compaction law at the
    drained elastic packing, for loading and unloading alike.  With
    swellingRatio r = kappa/lambda (the swelling index over the
    compression index of critical-state soil mechanics: Roscoe & Burland
    1968; Wood 1990, ch. 3-6; ~0.1-0.3, sands' unloading-reloading modulus
    3-5 times the loading one) the modulus is that of the elastic rule of
    Cam-clay: a function of the effective stress sigma' = P^s - p_e that
    the grains carry, not of the drained packing, and stiffer below the
    largest effective stress the particle's skeleton has carried (its
    preconsolidation stress sigma'_c, output preconsolidation.<sediment>):
        M = alpha^s P_c'(P_c^-1(sigma'))        sigma' >= sigma'_c (loading
                                                 on the compaction curve),
        M = alpha^s P_c'(P_c^-1(sigma'))/r      sigma' <  sigma'_c (swelling
                                                 and reloading),
    sigma'_c = max(sigma'_c, sigma') after each step, 0 where the grains do
    not touch (a new contact network is normally consolidated).  At the
    start a skeleton looser than the critical state (alpha_0 <= alpha_eq(0)
    = alphaC) is normally consolidated (sigma'_c = 0: on its compaction
    curve at rest); a denser one is overconsolidated (dry of critical, the
    state parameter of Been & Jefferies 1985 negative: a dense sand's
    normal compression line lies at MPa, far above a bed's stresses), so
    sigma'_c is unbounded: it loads and unloads on the swelling line.
    sigma'_c stays with the particle under particle shifting.  For Cam-clay's
    log-linear lines this is K = v p'/lambda and v p'/kappa; for the
    compaction law of the stress model the ratio of the two tangents at
    the same sigma' is kept at 1/r (the generalisation; a simplification
    named).  A suction that drains unloads the skeleton: c_v rises by 1/r.

    The family is runtime-selected from the "dilatancy" entry of the sph
    dictionary; none (the default) is not active: nothing is allocated or
    evaluated.  A dilatancy model needs a friction coefficient of I or I_v
    (sedimentStress muI or muIv); with any other stress model it is an
    error.

Usage
    In constant/sphProperties, next to sedimentStress:
    \verbatim
    dilatancy
    {
        type        PailhaPouliquen;    // or none (the default)
        K           4.09;
        alphaC      0.585;
        porePressure contact;           // or consolidation (see above)
        swellingRatio 0.2;              // optional, consolidation only:
                                        // kappa/lambda in (0, 1] (absent:
                                        // the drained modulus, no swelling)
    }
    \endverbatim

SourceFiles
    dilatancyModel.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_dilatancyModel_H
#define SPH_dilatancyModel_H

#include "dictionary.H"
#include "Enum.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "phase.H"

namespace Foam
{
namespace SPH
{

class dilatancyModel
{
public:

    //- The dimensionless number of the friction law that sets alpha_eq
    enum class numberType { none, inertial, viscous };

    //- What the plastic volume change loads: the contact network or the
    //  pore water (Description)
    enum class porePressureType { contact, consolidation };
    static const Enum<porePressureType> porePressureNames;


protected:

    // Protected Data

        //- Model coefficients (the "dilatancy" dictionary)
        const dictionary dict_;

        //- I (muI) or I_v (muIv)
        const numberType number_;

        //- porePressure consolidation: the volume change is a pore
        //  pressure source (Description)
        const bool consolidation_;

        //- swellingRatio kappa/lambda (0: not given, the drained modulus)
        const scalar swellingRatio_;


    // Protected Member Functions

        //- The porePressure entry (contact when absent; FatalIOError
        //  naming the keyword, the word and the valid ones otherwise)
        static porePressureType readPorePressure(const dictionary& dict);

        //- The swellingRatio entry: 0 when absent; in (0, 1] and only with
        //  porePressure consolidation (FatalIOError naming the keyword,
        //  value and range otherwise)
        static scalar readSwellingRatio
        (
            const dictionary& dict,
            const bool consolidation
        );


public:

    //- Runtime type information
    TypeName("dilatancyModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dilatancyModel,
            dictionary,
            (
                const dictionary& dict,
                const phase& sediment,
                const numberType number,
                const scalar alphaMinFriction
            ),
            (dict, sediment, number, alphaMinFriction)
        );


    // Constructors

        dilatancyModel(const dictionary& dict, const numberType number);

        //- No copy construct
        dilatancyModel(const dilatancyModel&) = delete;

        //- No copy assignment
        void operator=(const dilatancyModel&) = delete;


    // Selectors

        //- Select from the "dilatancy" entry of the sph dictionary (none
        //  when absent) for the sediment stress model stressType, whose
        //  friction law is a function of the number given (none: the
        //  model has no such law, and any dilatancy but none is an error)
        static autoPtr<dilatancyModel> New
        (
            const dictionary& sphDict,
            const phase& sediment,
            const word& stressType,
            const numberType number,
            const scalar alphaMinFriction
        );


    //- Destructor
    virtual ~dilatancyModel() = default;


    // Member Functions

        //- False for "none": nothing is evaluated
        virtual bool active() const
        {
            return true;
        }

        //- The number of the friction law the packing is referred to
        numberType number() const noexcept
        {
            return number_;
        }

        //- porePressure consolidation (Description)
        bool consolidation() const noexcept
        {
            return consolidation_;
        }

        //- swellingRatio given: the critical-state modulus (Description)
        bool swelling() const noexcept
        {
            return swellingRatio_ > 0;
        }

        //- kappa/lambda (0: not given)
        scalar swellingRatio() const noexcept
        {
            return swellingRatio_;
        }

        //- The modulus of the elastic rule at effective stress sigma'
        //  (Description): the compaction curve's tangent loadingModulus
        //  at sigma' while sigma' >= preconsolidation sigma'_c, that
        //  over ratio r = kappa/lambda below it (swelling, reloading)
        static scalar swellingModulus
        (
            const scalar loadingModulus,
            const scalar sigma,
            const scalar preconsolidation,
            const scalar ratio
        )
        {
            return
                sigma < preconsolidation
              ? loadingModulus/ratio
              : loadingModulus;
        }

        //- The undrained rate of the excess pore pressure, -M |D|
        //  tan(psi) = P_c'(e) D alpha_0/Dt [Pa/s], from the modulus
        //  dP_c/dalpha^s at the elastic packing and the packing rate of
        //  the flow rule (packingRate): the negative of the contact
        //  pressure's rate of the contact form at a fixed alpha^s
        static scalar undrainedPoreRate
        (
            const scalar modulus,
            const scalar packingRate
        )
        {
            return modulus*packingRate;
        }

        //- The consolidation coefficient c_v = M k/eta [m2/s] of a skeleton
        //  at alphaS with compaction modulus dP_c/dalpha^s and the drag
        //  coefficient beta0 = beta(alpha^s, 0) [kg/m3/s]:
        //  alpha^s modulus (1 - alpha^s)^2/beta0
        static scalar consolidationCoefficient
        (
            const scalar alphaS,
            const scalar modulus,
            const scalar beta0
        )
        {
            return
                beta0 > VSMALL ? alphaS*modulus*sqr(1 - alphaS)/beta0 : 0;
        }

        //- The packing of steady shear at dimensionless number J >= 0
        virtual scalar alphaEq(const scalar J) const = 0;

        //- tan(psi) of the dilatancy angle at packing alphaS and number J
        virtual scalar tanPsi(const scalar alphaS, const scalar J) const = 0;

        //- The rate of the structural packing, D alpha_0/Dt =
        //  -alpha^s |D| tan(psi) [1/s], at shear rate magD = |D|
        scalar packingRate
        (
            const scalar alphaS,
            const scalar J,
            const scalar magD
        ) const
        {
            return -alphaS*magD*tanPsi(alphaS, J);
        }
};


} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
