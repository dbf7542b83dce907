/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::sedimentStressModels::DruckerPrager

Description
    Regularised Drucker-Prager yield: a visco-plastic (Bingham-type) sediment
    that flows at the yield stress, with a limiting viscosity below it (the
    regularisation used by GPUSPH's granular rheology):
        sqrt(J2) = tau_y,   tau_y = c cos(phi) + P^s sin(phi),
        mu^s     = tau_y/|D|, regularised as selected
    (sedimentStressModel, viscosityRegularisation: the default
    tau_y/sqrt(|D|^2 + Dsmall^2); cap: min(tau_y/|D|, nuMax rho^s), GPUSPH's
    form), where sqrt(J2) = sqrt(tau:tau/2) = mu^s |D| for tau = 2 mu^s D.
    With a cohesion c > 0 the largest viscosity tau_y/Dsmall stays finite
    where P^s = 0.

    Matching to Mohr-Coulomb: the plane-strain (2D) matching at zero
    dilatancy.  In the plane of flow the Mohr circle has centre
    P = (sigma1 + sigma3)/2 and radius (sigma1 - sigma3)/2 = sqrt(J2) of the
    in-plane deviatoric stress, and Mohr-Coulomb
        (sigma1 - sigma3)/2 = c cos(phi) + (sigma1 + sigma3)/2 sin(phi)
    is exactly sqrt(J2) = c cos(phi) + P sin(phi): phi is the Mohr-Coulomb
    friction angle and c the cohesion.  (Not the 3D circumscribed/inscribed
    cone matchings with 6 sin(phi)/(sqrt(3)(3 -+ sin(phi))).)

    The cohesion acts only in contact, alpha^s > alphaMinFriction, so that
    suspended grains carry no yield stress.

Usage
    \verbatim
    sedimentStress
    {
        type            DruckerPrager;
        phi             28.5;       // [deg] friction angle, (0, 90)
        c               0;          // [Pa] cohesion, >= 0
        viscosityRegularisation pressureScaled; // Papanastasiou, cap
        Dsmall          1e-2;       // [1/s] (cap: nuMax [m2/s] instead)
    }
    \endverbatim

SourceFiles
    DruckerPrager.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_sedimentStressModels_DruckerPrager_H
#define SPH_sedimentStressModels_DruckerPrager_H

#include "sedimentStressModel.H"

namespace Foam
{
namespace SPH
{
namespace sedimentStressModels
{

class DruckerPrager
:
    public sedimentStressModel
{
    // Private Data

        //- Friction angle [rad]
        const scalar phi_;

        //- sin(phi), once (not per particle evaluation: the same double)
        const scalar sinPhi_;

        //- cos(phi), once
        const scalar cosPhi_;

        //- Cohesion [Pa]
        const scalar c_;


public:

    //- Runtime type information
    TypeName("DruckerPrager");

    // Constructors

        DruckerPrager
        (
            const dictionary& dict,
            const phase& sediment,
            const phase& water
        );

    //- Destructor
    virtual ~DruckerPrager() = default;

    // Member Functions

        //- Yield stress tau_y [Pa] at alphaS and P^s
        scalar yieldStress(const scalar alphaS, const scalar Ps) const;

        virtual scalar viscosity
        (
            const scalar alphaS,
            const scalar Ps,
            const scalar magD
        ) const;
};

} // End namespace sedimentStressModels
} // End namespace SPH
} // End namespace Foam

#endif
