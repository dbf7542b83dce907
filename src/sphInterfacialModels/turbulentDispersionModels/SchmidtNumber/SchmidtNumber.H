/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::turbulentDispersionModels::SchmidtNumber

Description
    The reference paper's turbulent dispersion with a constant turbulent
    Schmidt number sigma_c (S_US = 1/sigma_c; the paper uses sigma_c
    0.2-1.0):
        D_t = nu_t/sigma_c
    (see turbulentDispersionModel for how the cloud applies it).

Usage
    \verbatim
    turbulentDispersion
    {
        type    SchmidtNumber;
        sigmaC  0.5;        // required, (0, 10]
    }
    \endverbatim

SourceFiles
    SchmidtNumber.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_turbulentDispersionModels_SchmidtNumber_H
#define SPH_turbulentDispersionModels_SchmidtNumber_H

#include "turbulentDispersionModel.H"

namespace Foam
{
namespace SPH
{
namespace turbulentDispersionModels
{

class SchmidtNumber
:
    public turbulentDispersionModel
{
    // Private Data

        //- Turbulent Schmidt number sigma_c
        const scalar sigmaC_;


public:

    //- Runtime type information
    TypeName("SchmidtNumber");

    // Constructors

        explicit SchmidtNumber(const dictionary& dict);

    //- Destructor
    virtual ~SchmidtNumber() = default;

    // Member Functions

        virtual scalar diffusivity(const scalar nut) const
        {
            return nut/sigmaC_;
        }
};

} // End namespace turbulentDispersionModels
} // End namespace SPH
} // End namespace Foam

#endif
