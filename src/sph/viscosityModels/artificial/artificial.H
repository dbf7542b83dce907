/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::viscosityModels::artificial

Description
    Artificial viscosity of Monaghan (1992), acting on approaching pairs:
        Pi_ab = -alpha c0 mu_ab/rho_ab,  mu_ab = h u_ab.r_ab/(r^2 + 0.01 h^2),
        a_a  -= sum_b m_b Pi_ab grad_a W_ab      (u_ab.r_ab < 0 only)
    with rho_ab the mean density.  The acoustic time-step limit already
    bounds its stiffness, so the viscous limit uses the water's nu.

Usage
    \verbatim
    viscosity       { type artificial; alpha 0.01; }  // alpha required, [0, 10]
    \endverbatim

SourceFiles
    artificial.C

\*---------------------------------------------------------------------------*/

#ifndef sph_viscosityModels_artificial_H
#define sph_viscosityModels_artificial_H

#include "viscosityModel.H"

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

class artificial final
:
    public viscosityModel
{
    // Private Data

        //- Coefficient alpha
        const scalar alpha_;


public:

    //- Runtime type information
    TypeName("artificial");

    // Constructors

        artificial(const dictionary& dict, const scalar nu, const scalar h);

    //- Destructor
    virtual ~artificial() = default;

    // Member Functions

        virtual vector acceleration(const sphPair& pair, const scalar c0) const;

        //- The same acceleration for a pair in the x-y plane (r_ab and
        //  u_ab with exact-zero z components): the x-y sums only, z = 0
        //  (the pair loop's planar pass, singlePhaseCloud)
        inline vector accelerationXY
        (
            const sphPair& pair,
            const scalar c0
        ) const;
};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#include "artificialI.H"

#endif
