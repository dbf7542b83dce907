/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::sedimentStressModels::JohnsonJackson

Description
    The frictional stress of Johnson & Jackson (1987), J. Fluid Mech. 176,
    67-93, as OpenFOAM v1912's twoPhaseEulerFoam implements it
    (kineticTheoryModels::frictionalStressModels::JohnsonJackson):
        P^s   = Fr (alpha - alphaMinFriction)^eta
               /max(alphaMax - alpha, alphaDeltaMin)^p    (the compaction law)
        nu_f  = 0.5 (P^s/rho^s) sin(phi)  [0.5 in seconds]
        mu^s  = min(rho^s nu_f, nuMax rho^s) = min(0.5 P^s sin(phi), nuMax rho^s)

    The source's nu() returns dimensionedScalar("0.5", dimTime, 0.5)*pf*sin(phi)
    with pf the kinematic frictional pressure P^s/rho^s; kineticTheoryModel
    builds the phase stress from rho^s nut (alpha already inside nut, no
    extra alpha factor), hence mu^s = rho^s nu_f.  The strain rate does not
    enter: the 0.5 s stands for 1/(2 sqrt(I2D)) of Johnson & Jackson's
    P^s sin(phi)/(2 sqrt(I2D)) at sqrt(I2D) = 1 1/s.  As kineticTheoryModel
    caps nut at maxNut, mu^s is capped at nuMax rho^s where nuMax is given
    (or viscosityRegularisation cap, default 1 m2/s; the regularisation
    itself does not apply: this viscosity has no 1/|D|).

Usage
    \verbatim
    sedimentStress
    {
        type            JohnsonJackson;
        phi             28.5;       // [deg] internal friction angle, (0, 90)
        // compaction law: alphaMinFriction Fr eta p alphaDeltaMin; nuMax
    }
    \endverbatim

SourceFiles
    JohnsonJackson.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_sedimentStressModels_JohnsonJackson_H
#define SPH_sedimentStressModels_JohnsonJackson_H

#include "sedimentStressModel.H"

namespace Foam
{
namespace SPH
{
namespace sedimentStressModels
{

class JohnsonJackson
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
    TypeName("JohnsonJackson");

    // Constructors

        JohnsonJackson
        (
            const dictionary& dict,
            const phase& sediment,
            const phase& water
        );

    //- Destructor
    virtual ~JohnsonJackson() = default;

    // Member Functions

        virtual scalar viscosity
        (
            const scalar alphaS,
            const scalar Ps,
            const scalar magD
        ) const;

        //- 0.5 P^s sin(phi): no shear rate in it
        virtual bool viscosityNeedsShearRate
        (
            const scalar alphaS,
            const scalar Ps
        ) const
        {
            return false;
        }
};

} // End namespace sedimentStressModels
} // End namespace SPH
} // End namespace Foam

#endif
