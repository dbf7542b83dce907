/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::densityDiffusionModels::none

Description
    No density diffusion (the reference paper's choice).  Not active: the
    cloud never calls it.

Usage
    \verbatim
    densityDiffusion none;
    \endverbatim

SourceFiles
    none.C

\*---------------------------------------------------------------------------*/

#ifndef sph_densityDiffusionModels_none_H
#define sph_densityDiffusionModels_none_H

#include "densityDiffusionModel.H"

namespace Foam
{
namespace SPH
{
namespace densityDiffusionModels
{

class none final
:
    public densityDiffusionModel
{

public:

    //- Runtime type information
    TypeName("none");

    // Constructors

        none(const dictionary& dict, const scalar h);

    //- Destructor
    virtual ~none() = default;

    // Member Functions

        virtual bool active() const
        {
            return false;
        }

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

#include "noneI.H"

#endif
