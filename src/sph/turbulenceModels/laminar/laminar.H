/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::turbulenceModels::laminar

Description
    No turbulence closure: the water's viscous term is the laminar one of
    the selected viscosity model only.  Not active: no eddy-viscosity field
    is allocated and no strain rate computed.

Usage
    \verbatim
    turbulence laminar;
    \endverbatim

SourceFiles
    laminar.C

\*---------------------------------------------------------------------------*/

#ifndef sph_turbulenceModels_laminar_H
#define sph_turbulenceModels_laminar_H

#include "sphTurbulenceModel.H"

namespace Foam
{
namespace SPH
{
namespace turbulenceModels
{

class laminar
:
    public sphTurbulenceModel
{
public:

    //- Runtime type information
    TypeName("laminar");

    // Constructors

        laminar(const dictionary& dict, const scalar dp);

    //- Destructor
    virtual ~laminar() = default;

    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual scalar nut(const symmTensor&) const
        {
            return 0;
        }
};

} // End namespace turbulenceModels
} // End namespace SPH
} // End namespace Foam

#endif
