/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "DruckerPrager.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace sedimentStressModels
{
    defineTypeNameAndDebug(DruckerPrager, 0);
    addToRunTimeSelectionTable(sedimentStressModel, DruckerPrager, dictionary);
}
}
}


Foam::SPH::sedimentStressModels::DruckerPrager::DruckerPrager
(
    const dictionary& dict,
    const phase& sediment,
    const phase& water
)
:
    sedimentStressModel(dict, sediment, water),
    phi_(readFrictionAngle(dict, 28.5)),
    sinPhi_(sin(phi_)),
    cosPhi_(cos(phi_)),
    c_(getNonNegativeOrDefault(dict, "c", 0))
{}


Foam::scalar Foam::SPH::sedimentStressModels::DruckerPrager::yieldStress
(
    const scalar alphaS,
    const scalar Ps
) const
{
    const scalar cohesion = alphaS > alphaMinFriction_ ? c_*cosPhi_ : 0;
    return cohesion + max(Ps, scalar(0))*sinPhi_;
}


Foam::scalar Foam::SPH::sedimentStressModels::DruckerPrager::viscosity
(
    const scalar alphaS,
    const scalar Ps,
    const scalar magD
) const
{
    return shearViscosity(yieldStress(alphaS, Ps), magD);
}

// ************************************************************************* //
