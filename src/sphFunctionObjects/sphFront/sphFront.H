/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::sphFront

Group
    grpSphFunctionObjects

Description
    Front position of an SPH cloud: the largest projection d.x of the fluid
    particles on a direction d, plus dp/2 (a particle stands for the cell of
    size dp around it), optionally over the particles inside a box only.
    With direction (1 0 0) it tracks a dam-break surge front; with (0 1 0)
    and a box next to the back wall it tracks the residual column height.

    With a field and a threshold, only the fluid particles whose value of
    that particle field is at least the threshold count: e.g.
    field alpha.sediment; threshold 0.05; gives a water-sediment mixing
    front.  The field is one of the particle fields the cloud writes
    (sphCloud::outputFields: U, rho, p, mass, and for the mixture
    alpha.<sediment>, U.<sediment>, U.water, p.<sediment>); a vector field
    is compared by its magnitude.  An unknown name stops with FatalIOError
    listing the valid ones.

    Writes postProcessing/<name>/<time>/sphFront.dat with columns
    Time, front, particles (the count it was taken over; front is nan when
    no particle qualifies).

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        front
        {
            type        sphFront;
            libs        (sphFunctionObjects);
            cloud       sphCloud;               // default sphCloud
            direction   (1 0 0);
            box         (0 0 -1) (0.01 1 1);    // optional
            minNeighbours 0;                    // optional, ignore spray
            field       alpha.sediment;         // optional particle field
            threshold   0.05;                   // required with field:
                                                // particles with value >= it
        }
    }
    \endverbatim

SourceFiles
    sphFront.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphFront_H
#define functionObjects_sphFront_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "boundBox.H"

namespace Foam
{
namespace functionObjects
{

class sphFront
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- Name of the SPH cloud
        word cloudName_;

        //- Unit direction of the front
        vector direction_;

        //- Optional box the particles are taken from
        boundBox box_;

        //- True if box_ was given
        bool useBox_;

        //- Particles with fewer neighbours than this are ignored
        label minNeighbours_;

        //- Optional particle field the particles are selected by (empty:
        //  every fluid particle counts)
        word fieldName_;

        //- Particles with fieldName_ >= threshold_ count
        scalar threshold_;

        //- The function object's dictionary, for the error on an unknown
        //  field (checked once the cloud exists)
        dictionary dict_;


    // Private Member Functions

        void writeFileHeader(Ostream& os);


public:

    //- Runtime type information
    TypeName("sphFront");


    // Constructors

        sphFront
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~sphFront() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        virtual bool execute();

        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif
