/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::sedimentStressModels::Schaeffer

Description
    The frictional stress of Schaeffer (1987), J. Differential Equations
    66, 19-50, as OpenFOAM v1912's twoPhaseEulerFoam implements it
    (kineticTheoryModels::frictionalStressModels::Schaeffer), with its own
    frictional pressure (not the compaction law):
        P^s  = 1e24 [Pa] max(alpha - alphaMinFriction, 0)^10
        nu_f = 0.5 (P^s/rho^s) sin(phi)/(sqrt(I2D) + SMALL)
               for alpha > alphaMinFriction, 0 otherwise,
        I2D  = tr(D)^2/3 - II(D) = (1/2) dev(D):dev(D) = |D|^2/4
        mu^s = min(rho^s nu_f, nuMax rho^s)
             = min(0.5 P^s sin(phi)/(|D|/2 + SMALL), nuMax rho^s)
    (mu^s = rho^s nu_f as in JohnsonJackson; |D| = sqrt(2 D:D) of the
    deviatoric D, so sqrt(I2D) = |D|/2.)  That is the yield-type stress
    P^s sin(phi) over |D|, and it is regularised as every such model
    (sedimentStressModel, viscosityRegularisation): the default
    pressureScaled gives P^s sin(phi)/sqrt(|D|^2 + Dsmall^2) (sedFoam's
    frictional viscosity); viscosityRegularisation cap gives the source's
    form above (its SMALL = 1e-15 1/s left out: a relative difference
    below 1e-12 at any |D| >= 1e-3 1/s).  The source's wall-patch value
    P^s sin(phi)/|snGrad U| has no SPH counterpart and is not reproduced.

    The pressure's slope 1e25 (alpha - alphaMinFriction)^9 (the source's
    frictionalPressurePrime) is the exact derivative of this P^s and is what
    pressureModulus() returns.

Usage
    \verbatim
    sedimentStress
    {
        type            Schaeffer;
        phi             28.5;       // [deg] internal friction angle, (0, 90)
        alphaMinFriction 0.5;
        viscosityRegularisation pressureScaled;    // or cap (twoPhaseEulerFoam)
        Dsmall          1e-2;       // [1/s]
    }
    \endverbatim

SourceFiles
    Schaeffer.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_sedimentStressModels_Schaeffer_H
#define SPH_sedimentStressModels_Schaeffer_H

#include "sedimentStressModel.H"

namespace Foam
{
namespace SPH
{
namespace sedimentStressModels
{

class Schaeffer
:
    public sedimentStressModel
{
    // Private Data

        //- Internal friction angle [rad]
        const scalar phi_;

        //- sin(phi), once (not per particle evaluation: the same double)
        const scalar sinPhi_;


public:

    //- Runtime type information
    TypeName("Schaeffer");

    // Constructors

        Schaeffer
        (
            const dictionary& dict,
            const phase& sediment,
            const phase& water
        );

    //- Destructor
    virtual ~Schaeffer() = default;

    // Member Functions

        //- Schaeffer's frictional pressure
        virtual scalar pressure(const scalar alphaS) const;

        //- Its slope 1e25 max(alpha - alphaMinFriction, 0)^9
        virtual scalar pressureModulus(const scalar alphaS) const;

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
