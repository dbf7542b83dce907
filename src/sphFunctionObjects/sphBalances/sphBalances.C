/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphBalances.H"
#include "sphCloud.H"
#include "mixtureCloud.H"
#include "sphFunctionObjectTools.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphBalances, 0);
    addToRunTimeSelectionTable(functionObject, sphBalances, dictionary);
}
}

const Foam::FixedList
<
    Foam::word,
    Foam::functionObjects::sphBalances::nQuantities
>
Foam::functionObjects::sphBalances::quantityNames
({
    "waterVolume", "waterMass", "sedimentVolume", "sedimentMass",
    "kineticWater", "kineticSediment", "potential", "total"
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::sphBalances::writeFileHeader(Ostream& os)
{
    writeHeader
    (
        os,
        "SPH balances: volumes [m^3], masses [kg], energies [J];"
        " potential energy from height 0 at " + Foam::name(referencePoint_)
    );
    writeCommented(os, "Time");
    for (const word& column : quantityNames)
    {
        writeTabbed(os, column);
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphBalances::sphBalances
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    cloudName_("sphCloud"),
    referencePoint_(Zero)
{
    read(dict);
    writeFileHeader(file());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::FixedList
<
    Foam::scalar,
    Foam::functionObjects::sphBalances::nQuantities
>
Foam::functionObjects::sphBalances::balances() const
{
    const SPH::sphCloud& cloud = sphTools::lookupCloud(mesh_, cloudName_);
    const SPH::mixtureCloud* mixture = sphTools::sedimentCloud(cloud);
    const scalar thickness = sphTools::emptyThickness(mesh_);
    const scalar rhoS = mixture ? mixture->sediment().rho() : 0;
    const vector& g = cloud.g();

    FixedList<scalar, nQuantities> v(Zero);
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        const scalar dV = cloud.particleVolume(i)*thickness;
        const scalar a = mixture ? mixture->alphaS()[i] : 0;
        const scalar mWater = (1 - a)*cloud.rho()[i]*dV;
        const scalar mSediment = rhoS*a*dV;

        v[waterVolume] += (1 - a)*dV;
        v[kineticWater] += 0.5*mWater*magSqr(cloud.u()[i]);
        if (mixture)
        {
            v[kineticSediment] += 0.5*mSediment*magSqr(mixture->Us()[i]);
        }
        // m g z = -m g.(x - x_ref)
        v[potential] -=
            (mWater + mSediment)*(g & (cloud.x()[i] - referencePoint_));
    }

    // The cloud's own totals of the conserved amounts
    v[waterMass] =
        thickness*(mixture ? mixture->waterMass() : cloud.totalMass());
    v[sedimentVolume] = mixture ? thickness*mixture->sedimentVolume() : 0;

    // Parallel: the sums over every processor's particles
    for (scalar& value : v)
    {
        reduce(value, sumOp<scalar>());
    }
    v[sedimentMass] = rhoS*v[sedimentVolume];
    v[total] = v[kineticWater] + v[kineticSediment] + v[potential];

    return v;
}


bool Foam::functionObjects::sphBalances::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    cloudName_ = dict.getOrDefault<word>("cloud", "sphCloud");
    referencePoint_ = dict.getOrDefault<point>("referencePoint", Zero);

    return true;
}


bool Foam::functionObjects::sphBalances::execute()
{
    return true;
}


bool Foam::functionObjects::sphBalances::write()
{
    const FixedList<scalar, nQuantities> v(balances());

    writeCurrentTime(file());
    for (const scalar value : v)
    {
        file() << tab << value;
    }
    file() << endl;

    return true;
}

// ************************************************************************* //
