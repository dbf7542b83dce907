/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphFunctionObjectTools.H"
#include "sphCloud.H"
#include "mixtureCloud.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::SPH::sphCloud& Foam::functionObjects::sphTools::lookupCloud
(
    const fvMesh& mesh,
    const word& cloudName
)
{
    const auto* cloudPtr = mesh.cfindObject<SPH::sphCloud>(cloudName);
    if (!cloudPtr)
    {
        FatalErrorInFunction
            << "No SPH cloud " << cloudName << " in the mesh registry;"
            << " available: " << mesh.sortedNames<SPH::sphCloud>()
            << exit(FatalError);
    }
    return *cloudPtr;
}


const Foam::SPH::mixtureCloud* Foam::functionObjects::sphTools::sedimentCloud
(
    const SPH::sphCloud& cloud
)
{
    const auto* mixture = dynamic_cast<const SPH::mixtureCloud*>(&cloud);
    return mixture && mixture->hasSediment() ? mixture : nullptr;
}


Foam::scalar Foam::functionObjects::sphTools::emptyThickness
(
    const fvMesh& mesh
)
{
    scalar thickness = 1;
    const Vector<label>& solD = mesh.solutionD();
    const vector span(mesh.bounds().span());
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] < 0) thickness *= span[d];
    }
    return thickness;
}


Foam::tmp<Foam::scalarField> Foam::functionObjects::sphTools::particleField
(
    const SPH::sphCloud& cloud,
    const word& fieldName,
    const dictionary& dict,
    const word& keyword
)
{
    const SPH::particleWriter::fields f(cloud.outputFields());
    const label n = cloud.nFluid();

    if (f.scalars.found(fieldName))
    {
        return tmp<scalarField>::New(SubList<scalar>(*f.scalars[fieldName], n));
    }
    if (f.vectors.found(fieldName))
    {
        return mag(vectorField(SubList<vector>(*f.vectors[fieldName], n)));
    }

    wordList valid(f.scalars.sortedToc());
    valid.append(f.vectors.sortedToc());
    FatalIOErrorInFunction(dict)
        << "Unknown particle field " << fieldName << " (entry '" << keyword
        << "' in dictionary " << dict.name() << ") for the cloud "
        << cloud.name() << nl << "    Valid fields: " << valid
        << exit(FatalIOError);
    return nullptr;
}

// ************************************************************************* //
