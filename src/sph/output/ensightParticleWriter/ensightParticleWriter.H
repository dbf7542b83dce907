/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::ensightParticleWriter

Description
    Writes the fluid particles as EnSight Gold measured (particle) data with
    OpenFOAM's own ensight classes (ensightCase, ensightFile, ensightGeoFile
    of libfileFormats; ensightMesh of libconversion), laid out as
    foamToEnsight lays out a cloud, in binary:

    - <case>/EnSight/<cloudName>.case, rewritten at each write time with
      all the times so far (time set 1);
    - <case>/EnSight/geometry: the internal mesh, once (an EnSight case
      needs a "model" geometry; the particles are measured data over it);
    - <case>/EnSight/data/<index>/lagrangian/<cloudName>/positions: the
      particle coordinates (ids 1..N);
    - <case>/EnSight/data/<index>/lagrangian/<cloudName>/<field>: one
      "per measured node" variable per field of the cloud's output table.

    As in foamToEnsight, EnSight names lose the characters EnSight does not
    allow ('.' among them): the file of alpha.sediment is "alphasediment"
    and the case file names the variable "c0alphasediment" (prefix c<cloud
    number>).  An existing EnSight folder is reused, not cleared; the case
    file lists the times written by the current run (a restarted run starts
    its own time series there, numbered from 0).

Usage
    In constant/sphProperties:
    \verbatim
    writeFormats    (vtp ensight);
    \endverbatim

SourceFiles
    ensightParticleWriter.C

\*---------------------------------------------------------------------------*/

#ifndef sph_ensightParticleWriter_H
#define sph_ensightParticleWriter_H

#include "particleWriter.H"
#include "ensightCase.H"

namespace Foam
{
namespace SPH
{

class ensightParticleWriter
:
    public particleWriter
{
    // Private Data

        //- The mesh (geometry part and time)
        const fvMesh& mesh_;

        //- Name of the cloud
        const word cloudName_;

        //- The EnSight case: case file, times, variables
        ensightCase case_;

        //- True once the geometry file is written
        bool geometryWritten_;


    // Private Member Functions

        //- Write one measured variable per entry of table
        template<class Type>
        void writeFields
        (
            const HashTable<const UList<Type>*>& table,
            const label n
        ) const;


public:

    //- Runtime type information
    TypeName("ensight");


    // Constructors

        ensightParticleWriter
        (
            const fvMesh& mesh,
            const word& cloudName,
            const dictionary& dict
        );


    //- Destructor
    virtual ~ensightParticleWriter() = default;


    // Member Functions

        //- Write the particles and their fields for the current time and
        //  rewrite the case file; returns the case file
        virtual fileName write
        (
            const UList<point>& points,
            const fields& pointData
        );

        //- Write the given particles as the next time of the case (the
        //  master's files in a parallel run)
        fileName writeCase
        (
            const UList<point>& points,
            const fields& pointData
        );
};


} // End namespace SPH
} // End namespace Foam

#endif
