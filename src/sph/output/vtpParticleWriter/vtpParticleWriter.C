/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "vtpParticleWriter.H"
#include "foamVtkOutputOptions.H"
#include "foamVtkOutput.H"
#include "OSspecific.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"
#include <fstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(vtpParticleWriter, 0);
    addToRunTimeSelectionTable(particleWriter, vtpParticleWriter, dictionary);
}
}

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

template<class Type, class StoredType>
void writeDataArrays
(
    vtk::formatter& format,
    const HashTable<const UList<Type>*>& table,
    const label n
)
{
    constexpr direction nCmpt = pTraits<Type>::nComponents;

    for (const word& name : table.sortedToc())
    {
        // The first n values belong to the particles written
        const UList<Type>& values = *table[name];
        if (values.size() < n)
        {
            FatalErrorInFunction
                << "Field " << name << " has " << values.size()
                << " values for " << n << " particles" << exit(FatalError);
        }
        format.beginDataArray<StoredType, nCmpt>(name);
        format.writeSize(vtk::sizeofData<StoredType, nCmpt>(n));
        vtk::writeList(format, SubList<Type>(values, n));
        format.flush();
        format.endDataArray();
    }
}


void writeVerts(vtk::formatter& format, const label n)
{
    const uint64_t payLoad = vtk::sizeofData<label>(n);

    format.tag(vtk::fileTag::VERTS);

    format.beginDataArray<label>(vtk::dataArrayAttr::CONNECTIVITY);
    format.writeSize(payLoad);
    vtk::writeIdentity(format, n);
    format.flush();
    format.endDataArray();

    format.beginDataArray<label>(vtk::dataArrayAttr::OFFSETS);
    format.writeSize(payLoad);
    vtk::writeIdentity(format, n, 1);
    format.flush();
    format.endDataArray();

    format.endTag(vtk::fileTag::VERTS);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::vtpParticleWriter::vtpParticleWriter
(
    const fvMesh& mesh,
    const word& cloudName,
    const dictionary& dict
)
:
    particleWriter(),
    time_(mesh.time()),
    dir_(mesh.time().path()/"VTK"),
    name_(cloudName),
    series_(),
    parallelSeries_()
{
    // Continue an existing series (restarted run)
    const fileName seriesFile(dir_/name_ + ".vtp.series");
    if (isFile(seriesFile))
    {
        series_.load(seriesFile, true);
    }
    const fileName parallelSeriesFile
    (
        time_.globalPath()/"VTK"/name_ + ".pvtp.series"
    );
    if (Pstream::parRun() && Pstream::master() && isFile(parallelSeriesFile))
    {
        parallelSeries_.load(parallelSeriesFile, true);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::SPH::vtpParticleWriter::write
(
    const UList<point>& points,
    const fields& pointData
)
{
    return write(time_.value(), time_.timeIndex(), points, pointData);
}


void Foam::SPH::vtpParticleWriter::writeWalls(const UList<point>& points)
{
    const fileName file(dir_/"walls.vtp");
    if (time_.timeIndex() == 0 || !isFile(file))
    {
        writeFile(file, time_.value(), points, fields());

        // Parallel: the walls of the whole run (every processor has all)
        if (Pstream::parRun() && Pstream::master())
        {
            mkDir(time_.globalPath()/"VTK");
            Foam::cp(file, time_.globalPath()/"VTK"/"walls.vtp");
        }
    }
}


void Foam::SPH::vtpParticleWriter::writeFile
(
    const fileName& file,
    const scalar t,
    const UList<point>& points,
    const fields& pointData
)
{
    mkDir(file.path());
    const fileName tmpFile(file + ".tmp");
    const label n = points.size();

    {
        std::ofstream os(tmpFile);
        vtk::outputOptions opts(vtk::formatType::INLINE_BASE64);
        autoPtr<vtk::formatter> format = opts.newFormatter(os);

        format()
            .xmlHeader()
            .beginVTKFile<vtk::fileTag::POLY_DATA>();

        format()
            .beginFieldData()
            .writeTimeValue(t)
            .endFieldData();

        format().tag
        (
            vtk::fileTag::PIECE,
            vtk::fileAttr::NUMBER_OF_POINTS, n,
            vtk::fileAttr::NUMBER_OF_VERTS, n
        );

        format().tag(vtk::fileTag::POINTS)
            .beginDataArray<float, 3>(vtk::dataArrayAttr::POINTS);
        format().writeSize(vtk::sizeofData<float, 3>(n));
        vtk::writeList(format(), points);
        format().flush();
        format().endDataArray();
        format().endTag(vtk::fileTag::POINTS);

        writeVerts(format(), n);

        format().beginPointData();
        writeDataArrays<label, label>(format(), pointData.labels, n);
        writeDataArrays<scalar, float>(format(), pointData.scalars, n);
        writeDataArrays<vector, float>(format(), pointData.vectors, n);
        format().endPointData();

        format().endPiece();
        format().endTag(vtk::fileTag::POLY_DATA).endVTKFile();

        if (!os.good())
        {
            FatalErrorInFunction
                << "Failed writing " << tmpFile << exit(FatalError);
        }
    }

    Foam::mv(tmpFile, file);
}


Foam::fileName Foam::SPH::vtpParticleWriter::write
(
    const scalar t,
    const label timeIndex,
    const UList<point>& points,
    const fields& pointData
)
{
    const fileName file(dir_/name_ + "_" + Foam::name(timeIndex) + ".vtp");

    writeFile(file, t, points, pointData);

    // Series entries are relative to the series file
    series_.removeNewer(t);
    series_.append(t, file.name());
    // seriesWriter appends ".series" to the name it is given
    series_.write(dir_/name_ + ".tmp.vtp");
    Foam::mv(dir_/name_ + ".tmp.vtp.series", dir_/name_ + ".vtp.series");

    if (Pstream::parRun())
    {
        writeParallelIndex(t, timeIndex, pointData);
    }

    return file;
}

// ************************************************************************* //
