/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::densityDiffusionModels::MolteniColagrossi

Description
    Density diffusion of Molteni & Colagrossi (2009):
        D_a = delta h c0 sum_b V_b 2 (rho_a - rho_b) (r_ab.grad_a W_ab)
              / (|r_ab|^2 + 0.01 h^2),
    i.e. delta h c0 times the SPH Laplacian of the density.  It also diffuses
    the hydrostatic density gradient, which makes it slightly dissipative
    near walls under gravity (see Fourtakas).

Usage
    \verbatim
    densityDiffusion { type MolteniColagrossi; delta 0.1; }  // [0, 1]
    \endverbatim

SourceFiles
    MolteniColagrossi.C

\*---------------------------------------------------------------------------*/

#ifndef sph_densityDiffusionModels_MolteniColagrossi_H
#define sph_densityDiffusionModels_MolteniColagrossi_H

#include "densityDiffusionModel.H"

namespace Foam
{
namespace SPH
{
namespace densityDiffusionModels
{

class MolteniColagrossi final
:
    public densityDiffusionModel
{
    // Private Data

        //- Coefficient delta
        const scalar delta_;


public:

    //- Runtime type information
    TypeName("MolteniColagrossi");

    // Constructors

        MolteniColagrossi(const dictionary& dict, const scalar h);

    //- Destructor
    virtual ~MolteniColagrossi() = default;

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

#include "MolteniColagrossiI.H"

#endif
