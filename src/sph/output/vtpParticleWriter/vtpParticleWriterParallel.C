/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    The reconstructed view of a parallel run's vtp output.  Every processor
    writes its own particles to processorN/VTK/<cloud>_<timeIndex>.vtp (and
    its series); the master adds

        <case>/VTK/<cloud>_<timeIndex>.pvtp   VTK's parallel PolyData file:
                                              the processors' files of the
                                              time as pieces of one dataset
        <case>/VTK/<cloud>.pvtp.series        the series of those files
        <case>/VTK/walls.vtp                  the wall particles (the same
                                              on every processor)

    so that ParaView opens the whole run as one time series, without a
    reconstruction step.

\*---------------------------------------------------------------------------*/

#include "vtpParticleWriter.H"
#include "OFstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

template<class Type>
void declareArrays
(
    Ostream& os,
    const HashTable<const UList<Type>*>& table,
    const char* vtkType
)
{
    // The order of the pieces' arrays (writeDataArrays: sorted names)
    for (const word& name : table.sortedToc())
    {
        os  << "      <PDataArray type=\"" << vtkType << "\" Name=\"" << name
            << "\" NumberOfComponents=\"" << label(pTraits<Type>::nComponents)
            << "\"/>" << nl;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::SPH::vtpParticleWriter::writeParallelIndex
(
    const scalar t,
    const label timeIndex,
    const fields& pointData
)
{
    if (!Pstream::master())
    {
        return;
    }

    const fileName rootDir(time_.globalPath()/"VTK");
    mkDir(rootDir);
    const word base(name_ + "_" + Foam::name(timeIndex));
    const fileName file(rootDir/base + ".pvtp");

    {
        OFstream os(file + ".tmp");
        os  << "<?xml version=\"1.0\"?>" << nl
            << "<VTKFile type=\"PPolyData\" version=\"1.0\""
            << " byte_order=\"LittleEndian\" header_type=\"UInt64\">" << nl
            << "  <PPolyData GhostLevel=\"0\">" << nl
            << "    <PPointData>" << nl;
        declareArrays(os, pointData.labels, sizeof(label) == 8 ? "Int64" : "Int32");
        declareArrays(os, pointData.scalars, "Float32");
        declareArrays(os, pointData.vectors, "Float32");
        os  << "    </PPointData>" << nl
            << "    <PPoints>" << nl
            << "      <PDataArray type=\"Float32\" NumberOfComponents=\"3\"/>"
            << nl
            << "    </PPoints>" << nl;
        for (label proci = 0; proci < Pstream::nProcs(); ++proci)
        {
            os  << "    <Piece Source=\"../processor" << proci << "/VTK/"
                << base << ".vtp\"/>" << nl;
        }
        os  << "  </PPolyData>" << nl
            << "</VTKFile>" << nl;
    }
    Foam::mv(file + ".tmp", file);

    parallelSeries_.removeNewer(t);
    parallelSeries_.append(t, file.name());
    parallelSeries_.write(rootDir/name_ + ".tmp.pvtp");
    Foam::mv(rootDir/name_ + ".tmp.pvtp.series", rootDir/name_ + ".pvtp.series");
}

// ************************************************************************* //
