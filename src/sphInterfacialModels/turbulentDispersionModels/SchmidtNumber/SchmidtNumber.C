/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "SchmidtNumber.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace turbulentDispersionModels
{
    defineTypeNameAndDebug(SchmidtNumber, 0);
    addToRunTimeSelectionTable
    (
        turbulentDispersionModel, SchmidtNumber, dictionary
    );
}
}
}


Foam::SPH::turbulentDispersionModels::SchmidtNumber::SchmidtNumber
(
    const dictionary& dict
)
:
    sigmaC_(getBounded(dict, "sigmaC", 0, 10, false, true))
{}

// ************************************************************************* //
