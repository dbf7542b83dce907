/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "noTurbulentDispersion.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace turbulentDispersionModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(turbulentDispersionModel, none, dictionary);
}
}
}


Foam::SPH::turbulentDispersionModels::none::none(const dictionary& dict)
{}

// ************************************************************************* //
