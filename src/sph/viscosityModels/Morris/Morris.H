/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::viscosityModels::Morris

Description
    Laminar viscosity of Morris, Fox & Zhu (1997), reference paper eq. 6:
        Theta_a = sum_b m_b 4 nu (r_ab . grad_a W_ab) u_ab
                  / ((rho_a + rho_b)(|r_ab|^2 + 0.01 h^2))

Usage
    \verbatim
    viscosity       { type Morris; }
    \endverbatim

SourceFiles
    Morris.C

\*---------------------------------------------------------------------------*/

#ifndef sph_viscosityModels_Morris_H
#define sph_viscosityModels_Morris_H

#include "viscosityModel.H"

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

class Morris final
:
    public viscosityModel
{
public:

    //- Runtime type information
    TypeName("Morris");

    // Constructors

        Morris(const dictionary& dict, const scalar nu, const scalar h);

    //- Destructor
    virtual ~Morris() = default;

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

#include "MorrisI.H"

#endif
