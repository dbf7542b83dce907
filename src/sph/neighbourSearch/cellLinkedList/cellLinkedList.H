/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::cellLinkedList

Description
    O(N) neighbour search with a Verlet list: particles are binned (counting
    sort) into a uniform grid of cells no smaller than the list radius
    radius + skin, and the candidates of a particle are looked for in its
    own and the adjacent cells only (3, 9 or 27 cells in 1, 2, 3
    dimensions).  The result is a compressed list (offsets + indices) of
    every particle's candidates: the particles closer than radius + skin
    at the last build.

    The list is kept while no particle has moved more than skin/2 since
    the build (update()): two particles then cannot have closed from
    beyond radius + skin to within radius, so every pair within radius is
    a listed candidate.  A pair loop skips the candidates at r >= radius
    (the kernel is zero there: the sums are the same as with an exact
    list).  With skin 0 the list is rebuilt at every update, the exact
    neighbour list.

    Each particle's candidates are listed in ascending index order, whatever
    the cells, the thread count or the time of the build: the pair sums of
    a particle then add the same terms in the same order whether the list
    was built now or steps ago, so that a run continued from a written
    state (which builds afresh) repeats the uninterrupted run bitwise.  In
    the cloud's storage (fluid particles before walls) the fluid candidates
    come first.

    build() and update() run on the threads of an enclosing parallel region
    (called by every thread of the team, sphOpenMP.H), or open their own
    region when called outside one.

    Directions that are not solved for (OpenFOAM's empty direction of a 2D
    mesh) get a single layer of cells.

    binOrder() gives the particles sorted by cell, used by the cloud to
    reorder its storage so that neighbours lie close in memory.

SourceFiles
    cellLinkedList.C

\*---------------------------------------------------------------------------*/

#ifndef sph_cellLinkedList_H
#define sph_cellLinkedList_H

#include "pointField.H"
#include "labelList.H"
#include "Vector.H"
#include "DynamicList.H"
#include "sphOpenMP.H"

namespace Foam
{
namespace SPH
{

class cellLinkedList
{
    // Private Data

        //- Interaction radius (the kernel support)
        scalar radius_;

        //- Verlet skin: the list holds the candidates within radius_ + skin_
        scalar skin_;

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

        //- Cell of each particle (build)
        labelList particleCell_;

        //- Start of each particle's candidates in neighbours_ (size n+1)
        labelList neighbourStart_;

        //- Candidate indices (within radius + skin at the build, self
        //  excluded, ascending for each particle)
        labelList neighbours_;

        //- Positions at the last build
        pointField xBuild_;

        //- False until built, and after invalidate()
        bool valid_;

        //- Particles [nFluid_, n) list fluid candidates only (-1: all)
        label nFluid_;

        //- Builds since construction
        label nBuilds_;

        //- Smallest particle count for which build and update open a
        //  parallel region of their own
        label minParallel_;

        //- Candidates of each chunk of particles (build, one pass)
        List<DynamicList<label>> chunkLists_;

        //- Team reductions (largest displacement)
        teamReduction<scalar> maxReduction_;


    // Private Member Functions

        //- Cell index of each direction for point p
        inline Vector<label> cellIJK(const point& p) const;

        //- Linear cell index
        inline label cellIndex(const Vector<label>& ijk) const;

        //- Bin the particles into the cells (serial)
        void binParticles(const UList<point>& x);

        //- Visit the candidate neighbours of point p: f(b) for each
        template<class Visitor>
        inline void forCandidates(const point& p, const Visitor& f) const;

        //- build() on the threads of the current team
        void buildTeam(const UList<point>& x, const label nFluid);

        //- update() on the threads of the current team
        bool updateTeam(const UList<point>& x, const label nFluid);


public:

    // Constructors

        //- Construct for a search radius, the mesh's solution directions
        //  and a Verlet skin (0: exact list, rebuilt at every update)
        cellLinkedList
        (
            const scalar radius,
            const Vector<label>& solutionD,
            const scalar skin = 0
        );


    // Member Functions

        //- Rebuild the grid and the candidate list of all particles x; the
        //  particles from index nFluid on (walls) list only the candidates
        //  below nFluid (default -1: every particle lists all)
        void build(const UList<point>& x, const label nFluid = -1);

        //- Rebuild if the list is invalid, the particle count or nFluid
        //  changed or a particle moved more than skin/2 since the build;
        //  true if rebuilt
        bool update(const UList<point>& x, const label nFluid = -1);

        //- build and update called outside a parallel region open one for
        //  n >= minParallel particles (default 0: always)
        void setMinParallel(const label n) noexcept
        {
            minParallel_ = n;
        }

        //- Prepare the team reduction of update() for a region of n
        //  threads opened by the caller (outside it, before each region)
        void setThreads(const label n)
        {
            maxReduction_.setThreads(n);
        }

        //- Force a rebuild at the next update (the particles were
        //  renumbered: reordered, removed, a halo inserted)
        void invalidate() noexcept
        {
            valid_ = false;
        }

        //- Interaction radius
        scalar radius() const noexcept
        {
            return radius_;
        }

        //- Verlet skin
        scalar skin() const noexcept
        {
            return skin_;
        }

        //- Radius of the listed candidates at the build: radius + skin
        scalar listRadius() const noexcept
        {
            return radius_ + skin_;
        }

        //- Candidate list offsets (size n+1)
        const labelList& neighbourStart() const noexcept
        {
            return neighbourStart_;
        }

        //- Candidate indices: the particles within radius are among them,
        //  pair loops skip the others (r >= radius)
        const labelList& neighbours() const noexcept
        {
            return neighbours_;
        }

        //- Number of candidates of particle i
        label nCandidates(const label i) const
        {
            return neighbourStart_[i + 1] - neighbourStart_[i];
        }

        //- Number of neighbours of particle i within radius at positions x
        label nNeighbours(const label i, const UList<point>& x) const;

        //- Particle indices in cell order of the last build
        const labelList& cellOrder() const noexcept
        {
            return cellParticles_;
        }

        //- Particle indices in cell order of positions x, binned now (the
        //  order depends on the current positions only, not on when the
        //  list was built); the list must be built before its next use
        const labelList& binOrder(const UList<point>& x);

        //- Number of grid cells of the last build
        label nGridCells() const;

        //- Builds since construction
        label nBuilds() const noexcept
        {
            return nBuilds_;
        }
};


} // End namespace SPH
} // End namespace Foam

#endif
