/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::sphMeshFields

Group
    grpSphFunctionObjects

Description
    Projects the fluid particles of an SPH cloud onto the cells of the
    case's mesh and writes ordinary volFields with twoPhaseEulerFoam's
    names, so that OpenFOAM's and ParaView's tools (foamToVTK, the other
    function objects, a twoPhaseEulerFoam case side by side) read them:

    - alpha.water, alpha.<sediment> (mixture cloud with a sediment phase),
    - U.water, U.<sediment> (mixture with sediment), p,
    - sphParticleCount: the number of particles projected on the cell (0:
      no particle contributes to the cell; alpha, U and p are 0 there).

    Method (keyword projection).  Each fluid particle i carries its volume
    DeltaV_i (the mixture's eq. 12 volume, m/rho for a single-phase cloud)
    times the mesh's thickness in the empty directions of a 2D (1D) mesh
    (DeltaV is per unit thickness there, dp^2), and its sediment fraction
    alpha^s_i (0 without sediment).  It hands its volume to the cells c
    with weights w_ic that sum to 1 over c:

    - binning (default): w_ic = 1 for the cell containing the particle;
    - kernel: w_ic = W(|x_i - x_c|, hp) V_c / sum_c' W(|x_i - x_c'|, hp) V_c',
      over the cell centres x_c within the kernel's support qMax hp (the
      cloud's kernel shape; distances in the solved directions only), with
      hp = smoothingLength (default max(h, cell size), the cell size
      (mean cell volume / thickness)^(1/nDim)).  Near a side of the mesh's
      bounding box, W also sums over the particle's mirror images across
      the sides within the support (the part of the kernel beyond the side
      is folded back inside), so that particles filling a box-shaped domain
      give uniform fields up to its walls (without it the cells at a wall
      get ~0.8 and the next ones over 1); the weights are then normalised
      per particle, so each particle gives exactly its volume to the cells
      of any mesh.  A particle whose support holds no cell centre (cells
      much larger than hp) falls back to its own cell.

    For a cell c of volume V_c:

        alpha.<sediment>_c = min(1, sum_i w_ic alpha^s_i DeltaV_i / V_c)
        alpha.water_c      = min(1 - alpha.<sediment>_c,
                                 sum_i w_ic (1 - alpha^s_i) DeltaV_i / V_c)
        U.<sediment>_c     = sum_i w_ic alpha^s_i DeltaV_i u^s_i
                             / sum_i w_ic alpha^s_i DeltaV_i
        U.water_c          = sum_i w_ic (1 - alpha^s_i) DeltaV_i u^f_i
                             / sum_i w_ic (1 - alpha^s_i) DeltaV_i
        p_c                = sum_i w_ic DeltaV_i p_i / sum_i w_ic DeltaV_i
        sphParticleCount_c = sum_i w_ic (the number of particles in the
                             cell with binning; fractional with kernel)

    (velocities: means weighted by the phase's volume; a cell no particle
    contributes to has sphParticleCount 0 and alpha, U, p 0).
    Since the weights of a particle sum to 1, the integral sum_c alpha_c V_c
    of each phase is exactly the particles' volume of that phase (those
    inside a cell) up to the clipping to [0, 1]; the volume removed by the
    clipping (cells holding more particle volume than their own: cells
    smaller than a particle with binning, or compacted regions) is reported
    in the log and in the data file.  Binning is meaningful where a cell
    holds several particles (cells of a few dp; a warning says when the mean
    cell volume is below two particle volumes); kernel gives smooth fields
    on cells of any size down to below dp.

    The projection runs at the case's write times (Time::writeTime(); the
    function object's writeControl may restrict it further), not at the
    start time, whose folder holds the initial fields setFields wrote.  The fields
    are kept in the mesh registry, so function objects listed after this
    one (e.g. volFieldValue) can use them.  Writes
    postProcessing/<name>/<time>/sphMeshFields.dat with the columns Time,
    the particles' sediment and water volumes, the fields' integrals, the
    clipped volumes and the number of particles outside every cell.

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        meshFields
        {
            type        sphMeshFields;
            libs        (sphFunctionObjects);
            cloud       sphCloud;       // default sphCloud
            projection  kernel;         // default binning
            smoothingLength 0.004;      // kernel: default max(h, cell size)
        }
    }
    \endverbatim

SourceFiles
    sphMeshFields.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphMeshFields_H
#define functionObjects_sphMeshFields_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "volFields.H"
#include "Enum.H"
#include "indexedOctree.H"
#include "treeDataPoint.H"
#include "DynamicList.H"

namespace Foam
{
namespace SPH
{
    class sphCloud;
    class kernel;
}

namespace functionObjects
{

class sphMeshFields
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    //- How the particles are projected onto the cells
    enum class projectionType { binning, kernel };
    static const Enum<projectionType> projectionNames;


private:

    // Private Data

        //- Name of the SPH cloud
        word cloudName_;

        //- Projection method
        projectionType projection_;

        //- Smoothing length of the kernel projection as given (0: default)
        scalar givenSmoothingLength_;

        //- True once the cell size has been checked against the particles
        bool cellSizeChecked_;

        //- Search tree of the cell centres (kernel projection)
        autoPtr<indexedOctree<treeDataPoint>> centreTree_;


    // Private Member Functions

        void writeFileHeader(Ostream& os);

        //- Mean cell size: (mean cell volume / thickness)^(1/nDim)
        scalar cellSize(const SPH::sphCloud& cloud, const scalar thickness)
            const;

        //- Warn when binning cells are smaller than two particle volumes
        void checkCellSize(const SPH::sphCloud& cloud, const scalar thickness);

        //- The cells fluid particle i gives its volume to and the weights
        //  (summing to 1); none if the particle is outside every cell
        void particleWeights
        (
            const SPH::sphCloud& cloud,
            const label i,
            const scalar hp,
            DynamicList<label>& cells,
            DynamicList<scalar>& weights
        );

        //- The unnormalised kernel weights W V_c of the cells of this
        //  mesh within the support of a particle at x; returns their sum
        scalar kernelWeights
        (
            const SPH::kernel& W,
            const point& x,
            const scalar hp,
            DynamicList<label>& cells,
            DynamicList<scalar>& weights
        );

        //- Weighted sums of the particles given to each cell
        struct cellSums
        {
            scalarField sedVol, watVol, totVol, count, pSum;
            vectorField sedMom, watMom;
            label nOutside = 0;
            scalar particleSediment = 0, particleWater = 0;

            explicit cellSums(const label nCells);

            //- Add a particle's share w of volume dV (sediment fraction a)
            void add
            (
                const label celli,
                const scalar w,
                const scalar dV,
                const scalar a,
                const vector& u,
                const vector& us,
                const scalar p
            );
        };

        //- The sums of a parallel run (sphMeshFieldsParallel.C): every
        //  processor's particles near this processor's cells, with the
        //  kernel weights normalised over the cells of all processors
        void parallelSums
        (
            const SPH::sphCloud& cloud,
            const scalar thickness,
            const scalar hp,
            cellSums& sums
        );

        //- The volField of this name in the mesh registry, created (zero,
        //  zeroGradient on non-constraint patches) if absent
        template<class Type>
        GeometricField<Type, fvPatchField, volMesh>& meshField
        (
            const word& fieldName,
            const dimensionSet& dims
        );


public:

    //- Runtime type information
    TypeName("sphMeshFields");


    // Constructors

        sphMeshFields
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~sphMeshFields() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        virtual bool execute();

        //- Project and write the fields (at write times)
        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif
