/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "ensightParticleWriter.H"
#include "ensightFile.H"
#include "ensightGeoFile.H"
#include "ensightMesh.H"
#include "ensightPTraits.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"
#include "ListListOps.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(ensightParticleWriter, 0);
    addToRunTimeSelectionTable
    (
        particleWriter,
        ensightParticleWriter,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The first n values of every processor, in processor order, on the
//  master (parallel EnSight output is written by the master)
template<class Type>
List<Type> gathered(const UList<Type>& values, const label n)
{
    List<List<Type>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = SubList<Type>(values, n);
    Pstream::gatherList(all);
    return ListListOps::combine<List<Type>>(all, accessOp<List<Type>>());
}


template<class Type>
void gatherTable
(
    const HashTable<const UList<Type>*>& table,
    const label n,
    PtrList<List<Type>>& storage,
    HashTable<const UList<Type>*>& result
)
{
    const wordList names(table.sortedToc());
    storage.setSize(names.size());
    forAll(names, k)
    {
        storage.set(k, new List<Type>(gathered(*table[names[k]], n)));
        result.insert(names[k], &storage[k]);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class Type>
void Foam::SPH::ensightParticleWriter::writeFields
(
    const HashTable<const UList<Type>*>& table,
    const label n
) const
{
    for (const word& fieldName : table.sortedToc())
    {
        const SubList<Type> values(firstValues(fieldName, *table[fieldName], n));

        autoPtr<ensightFile> os =
            case_.newCloudData<Type>(cloudName_, fieldName);

        // As foamToEnsight's cloud fields: components in EnSight's order
        // (newline() only matters to an ASCII file)
        label count = 0;
        for (Type value : values)
        {
            if (mag(value) < 1e-90)
            {
                value = Zero;
            }
            for (direction d = 0; d < pTraits<Type>::nComponents; ++d)
            {
                const direction cmpt = ensightPTraits<Type>::componentOrder[d];
                os().write(scalar(component(value, cmpt)));
                if (++count % 6 == 0)
                {
                    os().newline();
                }
            }
        }
        if (count % 6)
        {
            os().newline();
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::ensightParticleWriter::ensightParticleWriter
(
    const fvMesh& mesh,
    const word& cloudName,
    const dictionary& dict
)
:
    particleWriter(),
    mesh_(mesh),
    cloudName_(cloudName),
    // Parallel: one case in the case root, written by the master
    case_(mesh.time().globalPath()/"EnSight", cloudName, IOstream::BINARY),
    geometryWritten_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::SPH::ensightParticleWriter::write
(
    const UList<point>& points,
    const fields& pointData
)
{
    // Parallel: every processor's particles, gathered on the master
    if (Pstream::parRun())
    {
        const label nLocal = points.size();
        const List<point> allPoints(gathered(points, nLocal));
        PtrList<List<scalar>> s;
        PtrList<List<vector>> v;
        PtrList<List<label>> l;
        fields all;
        gatherTable(pointData.scalars, nLocal, s, all.scalars);
        gatherTable(pointData.vectors, nLocal, v, all.vectors);
        gatherTable(pointData.labels, nLocal, l, all.labels);
        return writeCase(allPoints, all);
    }
    return writeCase(points, pointData);
}


Foam::fileName Foam::SPH::ensightParticleWriter::writeCase
(
    const UList<point>& points,
    const fields& pointData
)
{
    const label n = points.size();

    case_.nextTime(mesh_.time().value());

    if (!geometryWritten_)
    {
        ensightMesh::options opts(case_.format());
        opts.useBoundaryMesh(false);
        const ensightMesh ensMesh(mesh_, opts);

        autoPtr<ensightGeoFile> os = case_.newGeometry(false);
        ensMesh.write(os);
        geometryWritten_ = true;
    }

    // Particle coordinates, as foamToEnsight writes a cloud in binary:
    // the ids 1..n, then the coordinates (parallel: the master)
    if (Pstream::master())
    {
        autoPtr<ensightFile> os = case_.newCloud(cloudName_);
        os().beginParticleCoordinates(n);
        for (label i = 0; i < n; ++i)
        {
            os().write(i + 1);
        }
        for (const point& p : points)
        {
            os().write(p.x());
            os().write(p.y());
            os().write(p.z());
        }
    }

    if (Pstream::master())
    {
        writeFields(pointData.scalars, n);
        writeFields(pointData.vectors, n);
        writeFields(pointData.labels, n);
    }

    case_.write();

    return case_.path()/cloudName_ + ".case";
}

// ************************************************************************* //
