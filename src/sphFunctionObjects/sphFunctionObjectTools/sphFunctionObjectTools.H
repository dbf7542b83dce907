/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Namespace
    Foam::functionObjects::sphTools

Description
    What the SPH function objects share: finding the cloud in the mesh
    registry, the thickness that turns a 2D (1D) particle volume into a
    volume, and a scalar particle field looked up by the name the cloud
    writes it under.

SourceFiles
    sphFunctionObjectTools.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphFunctionObjectTools_H
#define functionObjects_sphFunctionObjectTools_H

#include "fvMesh.H"
#include "scalarField.H"
#include "tmp.H"

namespace Foam
{
namespace SPH
{
    class sphCloud;
    class mixtureCloud;
}

namespace functionObjects
{
namespace sphTools
{

//- The SPH cloud of this name in the mesh registry; FatalError listing the
//  clouds there if absent
const SPH::sphCloud& lookupCloud(const fvMesh& mesh, const word& cloudName);

//- The cloud as a mixture cloud with a sediment phase, or nullptr
const SPH::mixtureCloud* sedimentCloud(const SPH::sphCloud& cloud);

//- Thickness of the mesh in its empty directions (1 for a 3D mesh): the
//  factor from a particle's volume per unit thickness (dp^nDim) to a volume
scalar emptyThickness(const fvMesh& mesh);

//- The values at the fluid particles of the particle field fieldName as
//  the cloud writes it (sphCloud::outputFields); a vector field gives its
//  magnitude.  Unknown name: FatalIOError on dict (entry keyword) listing
//  the valid names.
tmp<scalarField> particleField
(
    const SPH::sphCloud& cloud,
    const word& fieldName,
    const dictionary& dict,
    const word& keyword
);

} // End namespace sphTools
} // End namespace functionObjects
} // End namespace Foam

#endif
