/*---------------------------------------------------------------------------*\
  sphSedimentFoam tests
-------------------------------------------------------------------------------
Description
    A tutorial case prepared for a test: copied into test/run/<name>,
    meshed with Debian's blockMesh and setFields, then opened in-process
    (Time, fvMesh, sphProperties) so that a test can change settings in
    memory, build the cloud and step it with the solver's own loop.
    The environment variable SPH_TEST_TIMESCHEME, when set, replaces the
    case's timeScheme (before the test's own changes): a suite run with
    another scheme, e.g. SPH_TEST_TIMESCHEME=leapfrog sphStabilityTests.

\*---------------------------------------------------------------------------*/

#ifndef testCase_H
#define testCase_H

#include "fvMesh.H"
#include "volFields.H"
#include "Time.H"
#include "IOdictionary.H"
#include "sphCloud.H"
#include "sphTestErrors.H"

namespace Foam
{
namespace SPHtest
{

//- The project's top folder (from SPH_PROJECT_DIR)
fileName projectDir();

class testCase
{
    fileName dir_;
    autoPtr<Time> runTime_;
    autoPtr<fvMesh> mesh_;
    autoPtr<IOdictionary> sphProperties_;

public:

    //- Copy a case (path relative to the project) to test/run/name, mesh it
    //  (with blockMeshDict, if given, as its system/blockMeshDict)
    testCase
    (
        const fileName& tutorial,
        const word& name,
        const std::string& blockMeshDict = ""
    );

    const fileName& dir() const { return dir_; }
    Time& runTime() { return *runTime_; }
    const fvMesh& mesh() const { return *mesh_; }

    //- The case's sphProperties, to modify before building the cloud
    dictionary& sphProperties() { return *sphProperties_; }

    //- Build the cloud the dictionary selects
    autoPtr<SPH::sphCloud> makeCloud();

    //- Message and file of the FatalIOError that building the cloud from
    //  a copy of sphProperties, changed by change(dict), raises ("" if the
    //  cloud builds)
    template<class Change>
    std::string cloudError(const Change& change)
    {
        dictionary dict(*sphProperties_);
        change(dict);
        return ioErrorOf([&]{ SPH::sphCloud::New("sphCloud", *mesh_, dict); });
    }

    //- Set the internal field of a volScalarField of the start time to
    //  valueAt(cell centre) and write it back (before makeCloud)
    template<class ValueAt>
    void setField(const word& fieldName, const ValueAt& valueAt)
    {
        volScalarField field
        (
            IOobject
            (
                fieldName,
                runTime_->timeName(),
                *mesh_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            ),
            *mesh_
        );
        forAll(field, celli)
        {
            field[celli] = valueAt(mesh_->C()[celli]);
        }
        field.write();
    }

    //- setField with a uniform value
    void setUniform(const word& fieldName, const scalar value);

    //- Thread count "fixed" or "adaptive" with short windows (4 steps, no
    //  minimum time, a probe every 2 windows) and the parallel loops on
    //  whatever the particle count: a short run changes its count often
    void setFastThreads(const word& mode);

    //- Run the solver loop until endTime; call check(cloud) after each step
    template<class Check>
    void run(SPH::sphCloud& cloud, const scalar endTime, const Check& check)
    {
        runTime_->setEndTime(endTime);
        const scalar maxDeltaT =
            runTime_->controlDict().getOrDefault<scalar>("maxDeltaT", GREAT);
        while (runTime_->run())
        {
            SPH::solveStep(*runTime_, cloud, maxDeltaT);
            check(cloud);
        }
    }
};

} // End namespace SPHtest
} // End namespace Foam

#endif
