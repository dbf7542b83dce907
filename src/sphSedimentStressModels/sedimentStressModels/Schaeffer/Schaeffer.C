/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "Schaeffer.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace sedimentStressModels
{
    defineTypeNameAndDebug(Schaeffer, 0);
    addToRunTimeSelectionTable(sedimentStressModel, Schaeffer, dictionary);
}
}
}


Foam::SPH::sedimentStressModels::Schaeffer::Schaeffer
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


Foam::scalar Foam::SPH::sedimentStressModels::Schaeffer::pressure
(
    const scalar alphaS
) const
{
    return 1e24*pow(max(alphaS - alphaMinFriction_, scalar(0)), 10.0);
}


Foam::scalar Foam::SPH::sedimentStressModels::Schaeffer::pressureModulus
(
    const scalar alphaS
) const
{
    return 1e25*pow(max(alphaS - alphaMinFriction_, scalar(0)), 9.0);
}


Foam::scalar Foam::SPH::sedimentStressModels::Schaeffer::viscosity
(
    const scalar alphaS,
    const scalar Ps,
    const scalar magD
) const
{
    if (!(alphaS > alphaMinFriction_))
    {
        return 0;
    }

    // rho^s nu_f, nu_f = 0.5 (P^s/rho^s) sin(phi)/sqrt(I2D), sqrt(I2D) =
    // |D|/2: the yield-type stress P^s sin(phi) over |D|, regularised as
    // selected (the source's + SMALL and maxNut cap: viscosityRegularisation
    // cap)
    return shearViscosity(max(Ps, scalar(0))*sinPhi_, magD);
}

// ************************************************************************* //
