/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::turbulenceModels::constantEddyViscosity

Description
    A uniform, constant eddy viscosity nu_t (the simplest closure of
    sediment-transport models, and the one with analytic solutions: a
    sediment step disperses as an error function with D_t = nu_t/sigma_c,
    which the tests use).

Usage
    \verbatim
    turbulence
    {
        type    constantEddyViscosity;
        nut     1e-4;       // [m2/s], required, > 0
    }
    \endverbatim

SourceFiles
    constantEddyViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef sph_turbulenceModels_constantEddyViscosity_H
#define sph_turbulenceModels_constantEddyViscosity_H

#include "sphTurbulenceModel.H"

namespace Foam
{
namespace SPH
{
namespace turbulenceModels
{

class constantEddyViscosity
:
    public sphTurbulenceModel
{
    // Private Data

        const scalar nut_;


public:

    //- Runtime type information
    TypeName("constantEddyViscosity");

    // Constructors

        constantEddyViscosity(const dictionary& dict, const scalar dp);

    //- Destructor
    virtual ~constantEddyViscosity() = default;

    // Member Functions

        virtual scalar nut(const symmTensor&) const
        {
            return nut_;
        }
};

} // End namespace turbulenceModels
} // End namespace SPH
} // End namespace Foam

#endif
