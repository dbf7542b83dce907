/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::lagrangianParticleWriter

Description
    Writes the fluid particles as an OpenFOAM lagrangian cloud, in the files
    that OpenFOAM v1912's Cloud<passiveParticle> reads, so that foamToVTK,
    foamToEnsight, ParaView's OpenFOAM reader and the lagrangian function
    objects see an ordinary cloud.  At each write time:

    - <time>/lagrangian/<cloudName>/positions: the particles in the
      Cartesian "positions" form, one "(x y z) celli" per particle (ASCII;
      the same bytes as particle::writePosition in binary), the file class
      Cloud<passiveParticle>;
    - <time>/uniform/lagrangian/<cloudName>/cloudProperties with
      "geometry positions;", which tells Cloud to read "positions" (without
      it v1912 reads the barycentric "coordinates" file, which would need
      the tet decomposition of each particle's cell);
    - <time>/lagrangian/<cloudName>/<field>: one IOField per field of the
      cloud's output table (U, rho, p, mass, id, and for the mixture
      alpha.<sediment>, U.<sediment>, U.water, p.<sediment>).

    Files are written with OpenFOAM's IOobject/IOField classes in the
    case's writeFormat and writeCompression.  A particle outside every mesh
    cell (none while the cloud removes particles leaving the mesh's
    bounding box from a box mesh) is left out of all files and counted in
    the log.

Usage
    In constant/sphProperties:
    \verbatim
    writeFormats    (vtp lagrangian);
    \endverbatim

SourceFiles
    lagrangianParticleWriter.C
    lagrangianParticleWriterParallel.C

\*---------------------------------------------------------------------------*/

#ifndef sph_lagrangianParticleWriter_H
#define sph_lagrangianParticleWriter_H

#include "particleWriter.H"

namespace Foam
{
namespace SPH
{

class lagrangianParticleWriter
:
    public particleWriter
{
    // Private Data

        //- The mesh the particles are located in
        const fvMesh& mesh_;

        //- Name of the cloud (folder lagrangian/<cloudName>)
        const word cloudName_;


    // Private Member Functions

        //- Write one IOField per entry of table, subset to the particles kept
        template<class Type>
        void writeFields
        (
            const HashTable<const UList<Type>*>& table,
            const label n,
            const labelUList& kept
        ) const;

        //- Write the given particles (those in this mesh's cells)
        fileName writeLocal
        (
            const UList<point>& points,
            const fields& pointData
        );

        //- Parallel: send every particle with its fields to the processor
        //  one of whose cells holds it (lagrangianParticleWriterParallel.C),
        //  so that each processorN/<time>/lagrangian holds the particles of
        //  its cells and reconstructPar reassembles the cloud
        void toMeshProcessors
        (
            const UList<point>& points,
            const fields& pointData,
            List<point>& x,
            PtrList<List<scalar>>& scalars,
            PtrList<List<vector>>& vectors,
            PtrList<List<label>>& labels,
            fields& result
        ) const;


public:

    //- Runtime type information
    TypeName("lagrangian");


    // Constructors

        lagrangianParticleWriter
        (
            const fvMesh& mesh,
            const word& cloudName,
            const dictionary& dict
        );


    //- Destructor
    virtual ~lagrangianParticleWriter() = default;


    // Member Functions

        //- Write positions, cloudProperties and the fields of the current
        //  time; returns the cloud folder
        virtual fileName write
        (
            const UList<point>& points,
            const fields& pointData
        );
};


} // End namespace SPH
} // End namespace Foam

#endif
