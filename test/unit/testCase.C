#include "testCase.H"
#include "OSspecific.H"
#include "volFields.H"
#include <cstdlib>
#include <fstream>

Foam::fileName Foam::SPHtest::projectDir()
{
    const std::string dir(Foam::getEnv("SPH_PROJECT_DIR"));
    if (dir.empty())
    {
        FatalErrorInFunction
            << "SPH_PROJECT_DIR is not set: source etc/bashrc" << exit(FatalError);
    }
    return dir;
}


Foam::SPHtest::testCase::testCase
(
    const fileName& tutorial,
    const word& name,
    const std::string& blockMeshDict
)
:
    dir_(projectDir()/"test/run"/name)
{
    const fileName source(projectDir()/tutorial);

    rmDir(dir_);
    mkDir(dir_);
    for (const word& sub : {"system", "constant"})
    {
        cp(source/sub, dir_);
    }
    cp(source/"0.orig", dir_/"0");
    if (!blockMeshDict.empty())
    {
        std::ofstream(dir_/"system/blockMeshDict") << blockMeshDict;
    }

    const std::string cd("cd '" + dir_ + "' && ");
    if
    (
        std::system((cd + "blockMesh > log.blockMesh 2>&1").c_str()) != 0
     || std::system((cd + "setFields > log.setFields 2>&1").c_str()) != 0
    )
    {
        FatalErrorInFunction
            << "blockMesh/setFields failed in " << dir_ << exit(FatalError);
    }

    runTime_.reset(new Time(Time::controlDictName, dir_.path(), fileName(dir_.name())));
    mesh_.reset
    (
        new fvMesh
        (
            IOobject
            (
                fvMesh::defaultRegion,
                runTime_->timeName(),
                *runTime_,
                IOobject::MUST_READ
            )
        )
    );
    sphProperties_.reset
    (
        new IOdictionary
        (
            IOobject
            (
                "sphProperties",
                runTime_->constant(),
                *mesh_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            )
        )
    );

    // Run a suite with another time scheme (e.g. SPH_TEST_TIMESCHEME=leapfrog
    // sphStabilityTests): the tests' own settings come after this
    const std::string scheme(Foam::getEnv("SPH_TEST_TIMESCHEME"));
    if (!scheme.empty())
    {
        sphProperties_->set("timeScheme", Foam::word(scheme));
    }
}


Foam::autoPtr<Foam::SPH::sphCloud> Foam::SPHtest::testCase::makeCloud()
{
    // SPH_TEST_SHIFTING=<type>: every case that does not name its own
    // particleShifting runs with that scheme (e.g. the stability suite with
    // shifting on: SPH_TEST_SHIFTING=Lind sphStabilityTests)
    const char* shifting = std::getenv("SPH_TEST_SHIFTING");
    if (shifting && *shifting && !sphProperties_->found("particleShifting"))
    {
        sphProperties_->set("particleShifting", word(shifting));
    }
    return SPH::sphCloud::New("sphCloud", *mesh_, *sphProperties_);
}


void Foam::SPHtest::testCase::setUniform(const word& fieldName, const scalar value)
{
    setField(fieldName, [value](const point&) { return value; });
}


void Foam::SPHtest::testCase::setFastThreads(const word& mode)
{
    sphProperties_->set("ompMinParticles", 0);
    sphProperties_->set
    (
        "threads",
        dictionary
        (
            IStringStream
            (
                "type " + mode + "; windowSteps 4; windowTime 0;"
                " probeInterval 2;"
            )()
        )
    );
}
