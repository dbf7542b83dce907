/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::sedimentStressModel

Description
    Base class of the sediment stress closures: the sediment normal stress
    P^s (inter-granular contact pressure) and the sediment shear stress
    tau^s = 2 mu^s D (D the sediment strain-rate tensor, deviatoric), given
    by an effective dynamic viscosity mu^s.

    The normal stress of every model that needs one comes from the
    compaction law of twoPhaseEulerFoam's JohnsonJackson frictional stress
    model (one law, shared):
        P^s = Fr (alpha^s - alphaMinFriction)^eta / (alphaMax - alpha^s)^p
    for alpha^s > alphaMinFriction, 0 below; the divergence at alphaMax is
    capped at alphaDeltaMin below alphaMax (twoPhaseEulerFoam's
    alphaDeltaMin) so that P^s stays finite.

    Optional stiffness limit (maxStressWaveSpeed c*, not in
    twoPhaseEulerFoam): the law's modulus dP^s/dalpha^s grows without bound
    towards alphaMax, and with it the stress wave speed
    sqrt(dP^s/dalpha^s / rho^s) that bounds the explicit step (about 100 m/s
    at alpha^s = 0.58 for the default coefficients, ten times the usual
    weakly compressible sound speed of the water).  With c* given, the law
    is continued linearly above the fraction alpha* where its modulus
    reaches rho^s c*^2:
        P^s = P^s(alpha*) + rho^s c*^2 (alpha^s - alpha*),  alpha^s > alpha*
    (P^s and its slope continuous), so the skeleton is never stiffer than a
    wave speed c*, as the water is never stiffer than c0.  A bed at rest
    below alpha* is unchanged; a transient compression above it is softer
    than the law (alpha^s overshoots by dP/(rho^s c*^2)).  Without the
    keyword the law is used as it stands.

    Viscosity regularisation (viscosityRegularisation): the rheologies
    with a yield-type stress (muI, muIv, Schaeffer, JohnsonJacksonSchaeffer,
    DruckerPrager) give a shear stress magnitude tau (mu(I) P^s, P^s sin phi,
    ...) that stays finite as the shear rate |D| -> 0, so mu^s = tau/|D|
    diverges there.  It is made finite in one of three ways:
    - pressureScaled (the default; sedFoam's, Chauchat et al. 2017, GMD 10,
      4367):
          mu^s = tau/sqrt(|D|^2 + Dsmall^2);
      the largest viscosity, tau/Dsmall at rest, scales with the contact
      pressure: it vanishes where P^s does (a free face of the skeleton,
      its surface) and is large deep in a bed.  Below yield a steady shear
      tau_applied = r tau (r < 1, e.g. r = tan(theta)/mus on an infinite
      slope of angle theta) creeps at
          |D| = Dsmall r/sqrt(1 - r^2),
      whatever P^s (independent of the depth: a uniform creep rate);
    - Papanastasiou (Papanastasiou 1987, J. Rheol. 31, 385):
          mu^s = tau (1 - exp(-|D|/Dsmall))/|D|,
      the same largest viscosity tau/Dsmall; below yield
          |D| = -Dsmall ln(1 - r);
    - cap (the form before): mu^s = min(tau/|D|, nuMax rho^s); below yield
      the skeleton creeps at |D| = tau_applied/(rho^s nuMax) however small
      its contact pressure, so a cap large enough to hold a bed holds a
      face that friction would not (and the cap that lets a face fail lets
      a deep bed creep): one value cannot serve both.
    With pressureScaled and Papanastasiou, nuMax is an optional further
    ceiling mu^s <= nuMax rho^s (sedFoam applies one as well; none unless
    given); with cap it is the cap (default 1 m2/s).  Dsmall [1/s] is the
    shear rate below which the skeleton counts as at rest: it sets the creep
    rate of a slope below yield, which must stay far below the rates of the
    flows simulated.  JohnsonJackson's viscosity 0.5 P^s sin phi has no
    1/|D| and is only capped by nuMax.  The sediment shear term is
    integrated implicitly (mixtureCloud), so neither tau/Dsmall nor nuMax
    limits the time step (dragIntegration explicit: dt <= 0.125 h^2/nu^s).
    Simplification: the regularised viscosity is evaluated with the shear
    rate of the start of the step (the implicit step is linear in u^s).

    Dilatancy (the "dilatancy" entry of the sph dictionary, a sibling
    family: dilatancyModel.H): for the models whose friction coefficient
    is a function of the inertial number I (muI) or the viscous number
    I_v (muIv) the friction becomes mu(J) + tan(psi), tan(psi) =
    K (alpha^s - alpha_eq(J)), and the compaction law acts on the elastic
    part of the packing, P_c(alpha^s - alpha_0 + alphaMinFriction), with
    the structural packing alpha_0 that the cloud carries and advances at
    packingRate().  The regularisation is applied to the resulting tau
    (shearViscosity).  With dilatancy none (the default) nothing of it is
    evaluated; with another stress model a dilatancy is an error.

    |D| here is the shear rate magnitude sqrt(2 D:D) (Jop et al. 2006's
    |gamma dot|).

Usage
    In constant/sphProperties:
    \verbatim
    sedimentStress
    {
        type            muI;        // muIv, JohnsonJackson, Schaeffer,
                                    // JohnsonJacksonSchaeffer, DruckerPrager, none
        // compaction pressure (defaults: twoPhaseEulerFoam's tutorial values)
        alphaMinFriction 0.5;       // [0, alphaMax)
        Fr              0.05;       // [Pa], > 0
        eta             2;          // >= 1
        p               5;          // > 0
        alphaDeltaMin   0.01;       // (0, alphaMax)
        maxStressWaveSpeed 10;      // [m/s] optional stiffness limit, > 0
                                    // (absent: no limit)
        // viscosity regularisation
        viscosityRegularisation pressureScaled; // Papanastasiou, cap
        Dsmall          1e-2;       // [1/s], > 0 (pressureScaled,
                                    // Papanastasiou; an error with cap)
        nuMax           1;          // [m2/s], > 0: the cap (cap: default 1)
                                    // or an optional ceiling (default none)
        // model coefficients, e.g. muI:
        mus             0.466;      // tan(25 deg)
        mu2             0.73;
        I0              0.28;
    }
    \endverbatim
    Naming Dsmall with viscosityRegularisation cap is an error (it would be
    ignored).

SourceFiles
    sedimentStressModel.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_sedimentStressModel_H
#define SPH_sedimentStressModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "phase.H"
#include "Enum.H"
#include "dilatancyModel.H"

namespace Foam
{
namespace SPH
{

class sedimentStressModel
{
public:

    //- The regularisation of mu^s = tau/|D| as |D| -> 0
    enum class regularisationType { pressureScaled, Papanastasiou, cap };
    static const Enum<regularisationType> regularisationNames;

    //- Dsmall when none is given [1/s]
    static constexpr scalar DsmallDefault = 1e-2;


protected:

    // Protected Data

        //- Model coefficients (the "sedimentStress" dictionary)
        const dictionary dict_;

        //- The dispersed (sediment) and continuous (water) phases
        const phase& sediment_;
        const phase& water_;

        //- Compaction law coefficients
        const scalar alphaMinFriction_;
        const scalar Fr_;
        const scalar eta_;
        const scalar p_;
        const scalar alphaDeltaMin_;

        //- Stiffness limit: the law is linear above alphaStiff_ with
        //  slope modulusStiff_ = rho^s c*^2 (alphaStiff_ = GREAT: none)
        scalar alphaStiff_;
        scalar modulusStiff_;
        scalar pressureStiff_;

        //- How mu^s = tau/|D| is kept finite as |D| -> 0
        regularisationType regularisation_;

        //- Shear rate of the regularisation [1/s] (0 with cap)
        scalar Dsmall_;

        //- Cap (or ceiling) of the kinematic viscosity mu^s/rho^s [m2/s]
        //  (VGREAT: none)
        scalar nuMax_;

        //- Dilatancy (none unless the sph dictionary names one; set by New)
        autoPtr<dilatancyModel> dilatancy_;

        //- dilatancy_->active(), cached: no call without dilatancy
        bool dilatant_;


    // Protected Member Functions

        //- tan(psi) of the dilatancy at packing alphaS and number J of the
        //  friction law (0 without dilatancy, not evaluated)
        scalar dilatancyFriction(const scalar alphaS, const scalar J) const
        {
            return dilatant_ ? dilatancy_->tanPsi(alphaS, J) : 0;
        }

        //- The dimensionless number (I or I_v) the model's friction law and
        //  a dilatancy refer to; none: no such law
        virtual dilatancyModel::numberType frictionNumberType() const
        {
            return dilatancyModel::numberType::none;
        }

        //- The compaction law as twoPhaseEulerFoam gives it (no limit)
        scalar JohnsonJacksonPressure(const scalar alphaS) const;
        scalar JohnsonJacksonModulus(const scalar alphaS) const;

        //- Set alphaStiff_ (and the continuation) from maxStressWaveSpeed
        void setStiffnessLimit();

        //- mu^s capped at nuMax*rho^s
        scalar capViscosity(const scalar mu) const;

        //- The viscosity tau/magD of a yield-type shear stress magnitude
        //  tau >= 0 at shear rate magD, regularised as selected: finite at
        //  magD = 0, 0 for tau <= 0 (never NaN)
        scalar shearViscosity(const scalar tau, const scalar magD) const;

        //- Read viscosityRegularisation, Dsmall and nuMax
        void readViscosityRegularisation();

        //- As SPH::getBoundedOrDefault, but the default is checked too:
        //  for bounds that depend on other input (alphaMax, mus), which
        //  may exclude the default
        static scalar readBounded
        (
            const dictionary& dict,
            const word& keyword,
            const scalar deflt,
            const scalar minValue,
            const scalar maxValue,
            const bool minInclusive = true,
            const bool maxInclusive = true
        );

        //- The internal friction angle "phi", given in degrees in (0, 90),
        //  returned in radians
        static scalar readFrictionAngle
        (
            const dictionary& dict,
            const scalar defaultDegrees
        );


public:

    //- Runtime type information
    TypeName("sedimentStressModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sedimentStressModel,
            dictionary,
            (
                const dictionary& dict,
                const phase& sediment,
                const phase& water
            ),
            (dict, sediment, water)
        );


    // Constructors

        sedimentStressModel
        (
            const dictionary& dict,
            const phase& sediment,
            const phase& water
        );

        //- No copy construct
        sedimentStressModel(const sedimentStressModel&) = delete;

        //- No copy assignment
        void operator=(const sedimentStressModel&) = delete;


    // Selectors

        //- Select from the "sedimentStress" entry of the sph dictionary
        static autoPtr<sedimentStressModel> New
        (
            const dictionary& sphDict,
            const phase& sediment,
            const phase& water
        );


    //- Destructor
    virtual ~sedimentStressModel() = default;


    // Member Functions

        //- False for "none": no stress term is evaluated
        virtual bool active() const
        {
            return true;
        }

        //- The shared compaction pressure P^s(alpha^s) [Pa]
        scalar compactionPressure(const scalar alphaS) const;

        //- dP^s/dalpha^s of the compaction law (for the stress wave speed)
        scalar compactionModulus(const scalar alphaS) const;

        //- Sediment normal stress P^s [Pa] (default: the compaction law)
        virtual scalar pressure(const scalar alphaS) const
        {
            return compactionPressure(alphaS);
        }

        //- dP^s/dalpha^s of pressure(): the stiffness of the sediment
        //  skeleton, which sets its stress wave speed (time step)
        virtual scalar pressureModulus(const scalar alphaS) const
        {
            return compactionModulus(alphaS);
        }

        //- The packing at which pressure() is P >= 0, near guess (the
        //  inverse of the law, safeguarded Newton; alphaMinFriction at 0)
        scalar packingAtPressure(const scalar P, const scalar guess) const;

        //- porePressure consolidation: dP_c/dalpha^s of the skeleton's
        //  constrained modulus M = alpha^s dP_c/dalpha^s, at the drained
        //  elastic packing e (P^s = pressure(e)), excess pore pressure pe
        //  and preconsolidation stress pc: pressureModulus(e) without
        //  swellingRatio; with it the critical-state rule at the
        //  effective stress (dilatancyModel.H)
        scalar consolidationModulus
        (
            const scalar e,
            const scalar Ps,
            const scalar pe,
            const scalar pc
        ) const;

        //- Effective dynamic viscosity mu^s [Pa s] of tau^s = 2 mu^s D,
        //  at sediment fraction alphaS, normal stress Ps and shear rate
        //  magD = sqrt(2 D:D); capped
        virtual scalar viscosity
        (
            const scalar alphaS,
            const scalar Ps,
            const scalar magD
        ) const = 0;

        //- False where viscosity(alphaS, Ps, magD) is the same for every
        //  magD, so that the cloud need not evaluate the skeleton's shear
        //  rate there (mixtureCloud::updateClosures; the rate is the
        //  largest neighbour pass of the closures): a model whose shear
        //  stress is proportional to P^s returns Ps > 0.  Default true
        //  (always evaluated)
        virtual bool viscosityNeedsShearRate
        (
            const scalar alphaS,
            const scalar Ps
        ) const
        {
            return true;
        }

        //- The dimensionless number of the friction law at contact
        //  pressure Ps and shear rate magD (0 for a model without one)
        virtual scalar frictionNumber
        (
            const scalar Ps,
            const scalar magD
        ) const
        {
            return 0;
        }

        //- True if a dilatancy model is active
        bool dilatant() const noexcept
        {
            return dilatant_;
        }

        //- The dilatancy model (none unless the sph dictionary names one)
        const dilatancyModel& dilatancy() const
        {
            return *dilatancy_;
        }

        //- The packing whose compaction law value is the contact pressure
        //  of a skeleton at alphaS with structural packing alpha0:
        //  alphaS - alpha0 + alphaMinFriction (the elastic part)
        scalar elasticPacking
        (
            const scalar alphaS,
            const scalar alpha0
        ) const noexcept
        {
            return alphaS - alpha0 + alphaMinFriction_;
        }

        //- D alpha_0/Dt = -alpha^s |D| tan(psi) of the structural packing
        //  at alphaS, contact pressure Ps and shear rate magD [1/s]
        //  (dilatant models only)
        scalar packingRate
        (
            const scalar alphaS,
            const scalar Ps,
            const scalar magD
        ) const
        {
            return
                dilatancy_->packingRate
                (
                    alphaS, frictionNumber(Ps, magD), magD
                );
        }

        //- Fraction above which the compaction law is continued linearly
        //  (GREAT: no stiffness limit)
        scalar alphaStiff() const noexcept
        {
            return alphaStiff_;
        }

        //- Fraction below which the compaction pressure is zero
        scalar alphaMinFriction() const noexcept
        {
            return alphaMinFriction_;
        }

        //- Cap or ceiling of the kinematic viscosity mu^s/rho^s [m2/s]
        //  (VGREAT: none)
        scalar nuMax() const noexcept
        {
            return nuMax_;
        }

        //- The selected regularisation of mu^s
        regularisationType regularisation() const noexcept
        {
            return regularisation_;
        }

        //- Its shear rate [1/s] (0 with cap)
        scalar Dsmall() const noexcept
        {
            return Dsmall_;
        }
};


} // End namespace SPH
} // End namespace Foam

#endif
