/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "JohnsonJackson.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace sedimentStressModels
{
    defineTypeNameAndDebug(JohnsonJackson, 0);
    addToRunTimeSelectionTable(sedimentStressModel, JohnsonJackson, dictionary);
}
}
}


Foam::SPH::sedimentStressModels::JohnsonJackson::JohnsonJackson
(
    const dictionary& dict,
    const phase& sediment,
    const phase& water
)
:
    sedimentStressModel(dict, sediment, water),
    phi_(readFrictionAngle(dict, 28.5)),
    sinPhi_(sin(phi_))
{}


Foam::scalar Foam::SPH::sedimentStressModels::JohnsonJackson::viscosity
(
    const scalar alphaS,
    const scalar Ps,
    const scalar magD
) const
{
    // rho^s nu_f, nu_f = 0.5 [s] (P^s/rho^s) sin(phi)
    return capViscosity(0.5*max(Ps, scalar(0))*sinPhi_);
}

// ************************************************************************* //
