/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::cellLinkedList

Description
    O(N) neighbour search: particles are binned (counting sort) into a
    uniform grid of cells no smaller than the search radius, and the
    neighbours of a particle are looked for in its own and the adjacent
    cells only (3, 9 or 27 cells in 1, 2, 3 dimensions).  The result is a
    compressed neighbour list (offsets + indices), built in parallel with
    OpenMP, that every pair loop of a step reuses.

    Directions that are not solved for (OpenFOAM's empty direction of a 2D
    mesh) get a single layer of cells.

    cellOrder() gives the particles sorted by cell, used by the cloud to
    reorder its storage so that neighbours lie close in memory.

SourceFiles
    cellLinkedList.C

\*---------------------------------------------------------------------------*/

#ifndef sph_cellLinkedList_H
#define sph_cellLinkedList_H

#include "pointField.H"
#include "labelList.H"
#include "Vector.H"

namespace Foam
{
namespace SPH
{

class cellLinkedList
{
    // Private Data

        //- Search radius
        scalar radius_;

        //- Solved directions (1) and empty ones (-1), as polyMesh::solutionD
        Vector<label> solutionD_;

        //- Lower corner of the grid
        point origin_;

        //- Number of cells in each direction
        Vector<label> nCells_;

        //- Start of each cell's particles in cellParticles_ (size nCells+1)
        labelList cellStart_;

        //- Particle indices sorted by cell
        labelList cellParticles_;

        //- Start of each particle's neighbours in neighbours_ (size n+1)
        labelList neighbourStart_;

        //- Neighbour indices (within radius, self excluded)
        labelList neighbours_;


    // Private Member Functions

        //- Cell index of each direction for point p
        Vector<label> cellIJK(const point& p) const;

        //- Linear cell index
        label cellIndex(const Vector<label>& ijk) const;

        //- Bin the particles into the cells
        void binParticles(const UList<point>& x);

        //- Visit the candidate neighbours of point p: f(b) for each
        template<class Visitor>
        void forCandidates(const point& p, const Visitor& f) const;


public:

    // Constructors

        //- Construct for a search radius and the mesh's solution directions
        cellLinkedList(const scalar radius, const Vector<label>& solutionD);


    // Member Functions

        //- Rebuild the grid and the neighbour list of all particles x
        void build(const UList<point>& x);

        //- Search radius
        scalar radius() const noexcept
        {
            return radius_;
        }

        //- Neighbour list offsets (size n+1)
        const labelList& neighbourStart() const noexcept
        {
            return neighbourStart_;
        }

        //- Neighbour indices
        const labelList& neighbours() const noexcept
        {
            return neighbours_;
        }

        //- Number of neighbours of particle i
        label nNeighbours(const label i) const
        {
            return neighbourStart_[i + 1] - neighbourStart_[i];
        }

        //- Particle indices in cell order of the last build
        const labelList& cellOrder() const noexcept
        {
            return cellParticles_;
        }

        //- Number of grid cells of the last build
        label nGridCells() const;
};


} // End namespace SPH
} // End namespace Foam

#endif
