/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::turbulentDispersionModels::none

Description
    No turbulent dispersion of the sediment (the default): not active, no
    term evaluated.

Usage
    \verbatim
    turbulentDispersion none;
    \endverbatim

SourceFiles
    noTurbulentDispersion.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_turbulentDispersionModels_none_H
#define SPH_turbulentDispersionModels_none_H

#include "turbulentDispersionModel.H"

namespace Foam
{
namespace SPH
{
namespace turbulentDispersionModels
{

class none
:
    public turbulentDispersionModel
{
public:

    //- Runtime type information
    TypeName("none");

    // Constructors

        explicit none(const dictionary& dict);

    //- Destructor
    virtual ~none() = default;

    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual scalar diffusivity(const scalar) const
        {
            return 0;
        }
};

} // End namespace turbulentDispersionModels
} // End namespace SPH
} // End namespace Foam

#endif
