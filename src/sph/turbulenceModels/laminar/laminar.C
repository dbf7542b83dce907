/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "laminar.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace turbulenceModels
{
    defineTypeNameAndDebug(laminar, 0);
    addToRunTimeSelectionTable(sphTurbulenceModel, laminar, dictionary);
}
}
}


Foam::SPH::turbulenceModels::laminar::laminar
(
    const dictionary& dict,
    const scalar dp
)
{}

// ************************************************************************* //
