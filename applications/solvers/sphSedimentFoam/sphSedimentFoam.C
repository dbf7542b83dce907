/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Application
    sphSedimentFoam

Group
    grpLagrangianSolvers

Description
    Weakly compressible SPH solver for water and water-sediment flows after
    dam breaks (two-phase mixture model of the reference paper, as the code
    discretises it: doc/model.md).  The scene comes from an ordinary OpenFOAM
    case: the mesh (blockMesh) bounds it and its wall patches become wall
    particles; the initial fields (setFields) say where the water is.
    Settings and models are read from constant/sphProperties; time control
    from system/controlDict (endTime, writeControl, maxDeltaT, functions).

    Output at each write time: the particles in the formats listed by
    writeFormats in constant/sphProperties (default vtp: VTK PolyData in
    VTK/ with a .vtp.series file for ParaView; ensight: EnSight/; lagrangian:
    an OpenFOAM cloud in <time>/lagrangian/), mesh fields through the
    function object sphMeshFields, and the restart state in
    <time>/uniform/sphState/ (startFrom latestTime continues from it).

    After each step the particles are checked for a blow-up (NaN/Inf,
    density band, particles through walls, time step collapse): a failed
    check writes the last good state and stops with a diagnosis (exit code
    1).  SIGINT/SIGTERM write the current time and stop the run.

    sphSedimentFoam -listModels prints every model family, the keyword that
    selects it and the names registered in its run-time selection table,
    and exits (listModels.H).

    OpenMP: OMP_NUM_THREADS threads (ompMinParticles in sphProperties: the
    smaller scenes run serial).  Unless the environment sets
    OMP_WAIT_POLICY the solver restarts itself at once with
    OMP_WAIT_POLICY=PASSIVE (ompWaitPolicy.H: threads that wait sleep
    instead of spinning, which keeps a 2-thread run fast on a machine where
    another program is running); set OMP_WAIT_POLICY=ACTIVE to spin.
    The thread count is adaptive by default (threads in sphProperties,
    adaptiveThreads.H): the steps' wall times are measured and fewer
    threads are used while they are faster (a busy machine); the log
    reports each change with the measured times.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sphCloud.H"
#include "sphDictionaryChecks.H"
#include "IFstream.H"
#include "stopSignals.H"
#include "listModels.H"
#include "ompWaitPolicy.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    // Threads that wait at a barrier sleep (OpenMP's PASSIVE wait policy)
    // unless the environment chose a policy: restarts the program once
    SPH::ompWaitPolicy::setPassive(argv);

    argList::addNote
    (
        "Weakly compressible SPH solver for water and water-sediment flows"
    );
    argList::addBoolOption
    (
        "listModels",
        "List the model families and the names registered in their"
        " run-time selection tables, and exit"
    );

    #include "setRootCase.H"

    if (args.found("listModels"))
    {
        SPH::listModels();
        return 0;
    }

    #include "checkControlDict.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"

    // The initial state opens the particle time series
    sphParticles.writeParticles();

    // SIGINT/SIGTERM: write the current time and stop cleanly
    SPH::stopSignals stopOnSignal;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        SPH::solveStep(runTime, sphParticles, maxDeltaT);
    }

    sphParticles.report(true);
    sphParticles.summary();

    Info<< "End\n" << endl;

    return 0;
}

// ************************************************************************* //
