/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::sphBedProfile

Group
    grpSphFunctionObjects

Description
    The sediment-bed surface h(x) of an SPH mixture cloud, its crest height
    and the bed's area and volume.

    Definition.  A fluid particle belongs to the bed when its particle
    field (default alpha.<sediment>) is at least the threshold (default
    0.5 alphaMax of the sediment phase: grains in contact, not a dilute
    suspension).  The coordinate along the bed is s = d.x, with d the given
    direction made normal to the height direction e (default -g/|g|); s is
    cut into bins of width binWidth (default 2 dp) from the smallest to the
    largest s of the mesh's bounding box (intersected with the box if one is
    given).  In each bin, h is the height e.x of the highest bed particle
    plus dp/2 (the top of the particle's dp cell); a bin without a bed
    particle has no h (nan in the profile, bed thickness 0).  In 3D a bin is
    a slab across the whole width and h its highest bed particle.

    Reported:
    - crest: the largest h over the bins, and the bin centre s where it is;
    - bedArea: sum over the bins of (h - base) binWidth, the area under the
      profile in the (d, e) plane [m^2], with base the lowest height of the
      mesh (of the box) unless given;
    - bedVolume: sum of the bed particles' volumes DeltaV [m^3] (times the
      mesh thickness in 2D, so that bedVolume ~ bedArea x thickness for a
      bed without holes), and bedSediment: their sediment volume
      sum alpha^s DeltaV [m^3];
    - suspendedSediment: the sediment volume of the other fluid particles
      (field below the threshold: in suspension) [m^3]; bedSediment +
      suspendedSediment is the cloud's sediment volume (in the box).

    Output (OpenFOAM's layout):
    - postProcessing/<name>/<startTime>/sphBedProfile.dat: one row per
      execution of the function object (its writeControl, default every
      step): Time, crest, crestPosition, bedArea, bedVolume, bedSediment,
      bedParticles, suspendedSediment;
    - postProcessing/<name>/<time>/bedProfile.dat at the case's write times
      (Time::writeTime()): one row per bin: s (bin centre), h, h - base,
      bed particles in the bin.  The start time is not sampled (function
      objects run after the first step).

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        bed
        {
            type        sphBedProfile;
            libs        (sphFunctionObjects);
            cloud       sphCloud;               // default sphCloud
            direction   (1 0 0);                // along the bed
            binWidth    0.004;                  // default 2 dp
            field       alpha.sediment;         // default alpha.<sediment>
            threshold   0.3;                    // default 0.5 alphaMax
            heightDirection (0 1 0);            // default -g/|g|
            base        0;                      // default: lowest height
                                                // of the mesh (box)
            box         (0 0 -1) (0.5 1 1);     // optional
        }
    }
    \endverbatim

SourceFiles
    sphBedProfile.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphBedProfile_H
#define functionObjects_sphBedProfile_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "boundBox.H"
#include "scalarField.H"
#include "labelList.H"

namespace Foam
{
namespace SPH
{
    class sphCloud;
}

namespace functionObjects
{

class sphBedProfile
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- Name of the SPH cloud
        word cloudName_;

        //- Direction along the bed as given
        vector givenDirection_;

        //- Height direction as given (zero: -g/|g|)
        vector givenHeightDirection_;

        //- Bin width as given (0: 2 dp)
        scalar givenBinWidth_;

        //- Particle field of the bed criterion (empty: alpha.<sediment>)
        word givenFieldName_;

        //- Bed particles: field >= threshold (< 0: 0.5 alphaMax)
        scalar givenThreshold_;

        //- Optional box the particles and bins are taken from
        boundBox box_;
        bool useBox_;

        //- Height of the bed base, if given
        scalar givenBase_;
        bool baseGiven_;


        // Settings resolved with the cloud (setCloudDefaults)

            //- Unit direction along the bed (normal to heightDirection_)
            vector direction_;

            //- Unit height direction
            vector heightDirection_;

            scalar binWidth_;
            word fieldName_;
            scalar threshold_;
            scalar base_;

            //- Range of s covered by the bins
            scalar sMin_;
            scalar sMax_;

        //- The dictionary, for errors found once the cloud exists
        dictionary dict_;


    // Private Member Functions

        void writeFileHeader(Ostream& os);

        //- The corners of the region sampled: mesh bounds (and box)
        tmp<pointField> regionCorners() const;

        //- Set the defaults that need the cloud (bin width, field,
        //  threshold); checks them
        void setCloudDefaults(const SPH::sphCloud& cloud);

        //- Number of bins
        label nBins() const;

        //- Write the profile of the current time
        void writeProfile
        (
            const scalarField& h,
            const labelList& count
        ) const;


public:

    //- Runtime type information
    TypeName("sphBedProfile");


    // Constructors

        sphBedProfile
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~sphBedProfile() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        virtual bool execute();

        //- Sample the bed: time-series row; profile at write times
        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif
