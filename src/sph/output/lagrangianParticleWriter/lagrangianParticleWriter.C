/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "lagrangianParticleWriter.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "IOdictionary.H"
#include "addToRunTimeSelectionTable.H"
#include <cstring>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(lagrangianParticleWriter, 0);
    addToRunTimeSelectionTable
    (
        particleWriter,
        lagrangianParticleWriter,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * Local Classes  * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The "positions" file of a cloud: what IOPosition writes for
//  cloud::geometryType::POSITIONS, for particles given by position and cell
class positionsFile
:
    public regIOobject
{
    const UList<point>& points_;
    const labelUList& kept_;
    const labelUList& cells_;

public:

    positionsFile
    (
        const IOobject& io,
        const UList<point>& points,
        const labelUList& kept,
        const labelUList& cells
    )
    :
        regIOobject(io),
        points_(points),
        kept_(kept),
        cells_(cells)
    {}

    //- The class name Cloud writes into the header
    virtual const word& type() const
    {
        return Cloud<passiveParticle>::typeName;
    }

    //- As IOPosition::writeData with particle::writePosition
    virtual bool writeData(Ostream& os) const
    {
        os  << kept_.size() << nl << token::BEGIN_LIST << nl;

        forAll(kept_, k)
        {
            const point& p = points_[kept_[k]];
            const label celli = cells_[k];

            if (os.format() == IOstream::ASCII)
            {
                os  << p << token::SPACE << celli;
            }
            else
            {
                // particle::positionsCompat1706 up to (excluding) facei:
                // the position followed by the cell, without padding
                char buf[sizeof(point) + sizeof(label)];
                std::memcpy(buf, p.cdata(), sizeof(point));
                std::memcpy(buf + sizeof(point), &celli, sizeof(label));
                os.write(buf, sizeof(buf));
            }
            os  << nl;
        }

        os  << token::END_LIST << endl;

        return os.good();
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class Type>
void Foam::SPH::lagrangianParticleWriter::writeFields
(
    const HashTable<const UList<Type>*>& table,
    const label n,
    const labelUList& kept
) const
{
    const Time& runTime = mesh_.time();

    for (const word& fieldName : table.sortedToc())
    {
        const SubList<Type> values(firstValues(fieldName, *table[fieldName], n));

        IOField<Type> field
        (
            IOobject
            (
                fieldName,
                runTime.timeName(),
                cloud::prefix/cloudName_,
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            UIndirectList<Type>(values, kept)()
        );
        field.write();
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::lagrangianParticleWriter::lagrangianParticleWriter
(
    const fvMesh& mesh,
    const word& cloudName,
    const dictionary& dict
)
:
    particleWriter(),
    mesh_(mesh),
    cloudName_(cloudName)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::SPH::lagrangianParticleWriter::write
(
    const UList<point>& points,
    const fields& pointData
)
{
    if (Pstream::parRun())
    {
        List<point> x;
        PtrList<List<scalar>> s;
        PtrList<List<vector>> v;
        PtrList<List<label>> l;
        fields local;
        toMeshProcessors(points, pointData, x, s, v, l, local);
        return writeLocal(x, local);
    }
    return writeLocal(points, pointData);
}


Foam::fileName Foam::SPH::lagrangianParticleWriter::writeLocal
(
    const UList<point>& points,
    const fields& pointData
)
{
    const Time& runTime = mesh_.time();
    const label n = points.size();

    // The cell of each particle (octree search of the mesh)
    DynamicList<label> kept(n);
    DynamicList<label> cells(n);
    for (label i = 0; i < n; ++i)
    {
        const label celli = mesh_.findCell(points[i]);
        if (celli >= 0)
        {
            kept.append(i);
            cells.append(celli);
        }
    }
    if (kept.size() < n)
    {
        Info<< "    lagrangian: " << n - kept.size()
            << " particles outside every mesh cell left out" << nl;
    }

    // The cloud's uniform properties: read "positions", not "coordinates"
    {
        IOdictionary props
        (
            IOobject
            (
                "cloudProperties",
                runTime.timeName(),
                "uniform"/cloud::prefix/cloudName_,
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        props.add
        (
            "geometry",
            cloud::geometryTypeNames[cloud::geometryType::POSITIONS]
        );
        props.add("processor0", dictionary());
        props.subDict("processor0").add("particleCount", kept.size());
        props.regIOobject::writeObject
        (
            IOstream::ASCII,
            IOstream::currentVersion,
            runTime.writeCompression(),
            true
        );
    }

    positionsFile positions
    (
        IOobject
        (
            "positions",
            runTime.timeName(),
            cloud::prefix/cloudName_,
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        points,
        kept,
        cells
    );
    positions.write();

    writeFields(pointData.scalars, n, kept);
    writeFields(pointData.vectors, n, kept);
    writeFields(pointData.labels, n, kept);

    return positions.objectPath().path();
}

// ************************************************************************* //
