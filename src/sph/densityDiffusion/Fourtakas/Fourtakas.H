/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::densityDiffusionModels::Fourtakas

Description
    Density diffusion of Fourtakas et al. (2019): Molteni-Colagrossi applied
    to the dynamic part of the density only, so that the hydrostatic density
    gradient is not diffused:
        rho_a - rho_b  ->  rho_a - rho_b - rho0 (g.r_ab)/c0^2
    (the hydrostatic difference, linearised in P/(rho0 c0^2) ~ 1 %).

Usage
    \verbatim
    densityDiffusion { type Fourtakas; delta 0.1; }   // delta in [0, 1]
    \endverbatim

SourceFiles
    Fourtakas.C

\*---------------------------------------------------------------------------*/

#ifndef sph_densityDiffusionModels_Fourtakas_H
#define sph_densityDiffusionModels_Fourtakas_H

#include "densityDiffusionModel.H"

namespace Foam
{
namespace SPH
{
namespace densityDiffusionModels
{

class Fourtakas final
:
    public densityDiffusionModel
{
    // Private Data

        //- Coefficient delta
        const scalar delta_;


public:

    //- Runtime type information
    TypeName("Fourtakas");

    // Constructors

        Fourtakas(const dictionary& dict, const scalar h);

    //- Destructor
    virtual ~Fourtakas() = default;

    // Member Functions

        virtual scalar rate
        (
            const sphPair& pair,
            const scalar rho0,
            const scalar c0,
            const vector& g
        ) const;

        //- The same rate for a pair in the x-y plane (r_ab with an
        //  exact-zero z component; the pair loop's planar pass,
        //  singlePhaseCloud)
        inline scalar rateXY
        (
            const sphPair& pair,
            const scalar rho0,
            const scalar c0,
            const vector& g
        ) const;
};

} // End namespace densityDiffusionModels
} // End namespace SPH
} // End namespace Foam

#include "FourtakasI.H"

#endif
