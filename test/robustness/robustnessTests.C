// Blow-up checks, restart state and signal stop of the SPH cloud, in
// process (the solver's own runs are in test/scripts/restartAfterSigterm
// and test/scripts/blowUpStopsWithDiagnosis):
// - bad values of the new keywords densityBand and minDeltaT, and a restart
//   state that does not match sphProperties (dp, cloudType), stop with
//   FatalIOError naming the dictionary and the keyword;
// - a cloud built where a state was written continues it exactly;
// - a fluid particle beyond a wall, and a stable step below minDeltaT, stop
//   solveStep with FatalError naming the check and the particle, after the
//   last good state was written (not over the seeded initial state);
// - SIGTERM makes solveStep write the current time and end the run.

#include "catch.hpp"
#include "testCase.H"
#include "stopSignals.H"
#include "IOField.H"
#include "vectorIOField.H"
#include <csignal>

using namespace Foam;

namespace
{

const scalar dp = 0.01143;      // a/5: 50 fluid particles

//- The message and file of the FatalIOError raised by building the cloud
//  of tc's sphProperties with one change ("" if the cloud was built)
template<class Change>
std::string cloudError(SPHtest::testCase& tc, const Change& change)
{
    return tc.cloudError(change);
}

using SPHtest::checkNames;

//- The message of the FatalError raised by running tc's cloud for steps
//  steps ("" if none)
std::string runError(SPHtest::testCase& tc, SPH::sphCloud& cloud, const label steps)
{
    try
    {
        for (label i = 0; i < steps && tc.runTime().run(); ++i)
        {
            SPH::solveStep(tc.runTime(), cloud, 1e-3);
        }
    }
    catch (const Foam::error& e)
    {
        return e.message();
    }
    return "";
}

//- A coarse dam break in test/run/<name>
SPHtest::testCase& damBreak(const word& name)
{
    auto* tc = new SPHtest::testCase("tutorials/water/damBreak", name);
    tc->sphProperties().set("dp", dp);
    return *tc;
}

} // End anonymous namespace


TEST_CASE("bad densityBand and minDeltaT stop with FatalIOError", "[robustness][input]")
{
    static SPHtest::testCase& tc = damBreak("robustnessInput");

    CHECK(cloudError(tc, [](dictionary& d){ d.set("densityBand", 0.5); d.set("minDeltaT", 1e-7); }).empty());

    SECTION("densityBand outside (0, 1]")
    {
        checkNames(cloudError(tc, [](dictionary& d){ d.set("densityBand", 0); }),
            {"densityBand", "(0, 1]"});
        checkNames(cloudError(tc, [](dictionary& d){ d.set("densityBand", -0.1); }),
            {"densityBand", "-0.1"});
        checkNames(cloudError(tc, [](dictionary& d){ d.set("densityBand", 1.5); }),
            {"densityBand", "1.5"});
    }
    SECTION("minDeltaT <= 0")
    {
        checkNames(cloudError(tc, [](dictionary& d){ d.set("minDeltaT", 0); }),
            {"minDeltaT", "allowed range"});
        checkNames(cloudError(tc, [](dictionary& d){ d.set("minDeltaT", -1e-9); }),
            {"minDeltaT", "-1e-09"});
    }
}


TEST_CASE("a written state is continued exactly, and must match sphProperties", "[robustness][restart]")
{
    SPHtest::testCase& tc = damBreak("robustnessState");

    autoPtr<SPH::sphCloud> seeded = tc.makeCloud();
    REQUIRE_FALSE(seeded->restarted());
    seeded->writeState();
    const fileName dir(tc.dir()/"0/uniform/sphState/sphCloud");
    REQUIRE(isFile(dir/"state"));
    CHECK_FALSE(isDir(dir + ".tmp"));
    seeded.clear();

    autoPtr<SPH::sphCloud> restarted = tc.makeCloud();
    CHECK(restarted->restarted());

    // The same particles, bitwise
    autoPtr<SPH::sphCloud> reseeded;
    {
        // Seed again with the state moved away
        mv(dir, dir + ".away");
        reseeded = tc.makeCloud();
        mv(dir + ".away", dir);
    }
    REQUIRE(restarted->x().size() == reseeded->x().size());
    CHECK(restarted->nFluid() == reseeded->nFluid());
    bool same = true;
    forAll(reseeded->x(), i)
    {
        same = same
            && restarted->x()[i] == reseeded->x()[i]
            && restarted->rho()[i] == reseeded->rho()[i]
            && restarted->m()[i] == reseeded->m()[i]
            && restarted->id()[i] == reseeded->id()[i];
    }
    CHECK(same);
    CHECK(restarted->eos().c0() == reseeded->eos().c0());

    SECTION("a different dp")
    {
        checkNames(cloudError(tc, [](dictionary& d){ d.set("dp", 0.5*dp); }),
            {"dp", "restart state"});
    }
    SECTION("a different cloud type")
    {
        checkNames
        (
            cloudError(tc, [](dictionary& d)
            {
                d.set("cloudType", "mixture");
                d.set("phases", wordList({"water"}));
            }),
            {"cloudType", "restart state", "singlePhase"}
        );
    }
}


TEST_CASE("a fluid particle beyond a wall stops the run", "[robustness][blowUp]")
{
    SPHtest::testCase& tc = damBreak("robustnessWall");

    // A state with one fluid particle a third of dp beyond the right wall
    label movedId = -1;
    {
        autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
        cloud->writeState();
        vectorIOField x
        (
            IOobject
            (
                "x", "0", "uniform/sphState/sphCloud", tc.mesh(),
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            )
        );
        x[0].x() = tc.mesh().bounds().max().x() + 0.3*dp;
        movedId = cloud->id()[0];
        x.writeObject(IOstream::BINARY, IOstream::currentVersion, IOstream::UNCOMPRESSED, true);
    }

    autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
    REQUIRE(cloud->restarted());
    const std::string msg = runError(tc, cloud.ref(), 1);
    INFO(msg);
    CHECK(msg.find("Blow-up detected") != std::string::npos);
    CHECK(msg.find("check: fluid particle through a wall: beyond the wall at x max") != std::string::npos);
    CHECK(msg.find("particle id " + std::to_string(movedId) + " ") != std::string::npos);
    CHECK(msg.find("last good state written: time 0 ") != std::string::npos);
    CHECK(cloud->failure().size() > 0);
}


TEST_CASE("a stable step below minDeltaT stops the run", "[robustness][blowUp]")
{
    SPHtest::testCase& tc = damBreak("robustnessMinDeltaT");
    tc.sphProperties().set("minDeltaT", 1.0);

    autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
    CHECK(cloud->minDeltaT() == 1.0);
    const std::string msg = runError(tc, cloud.ref(), 1);
    INFO(msg);
    CHECK(msg.find("check: time step collapse") != std::string::npos);
    CHECK(msg.find("below minDeltaT 1 s") != std::string::npos);
    CHECK(msg.find("set by the") != std::string::npos);
    CHECK(msg.find("particle id ") != std::string::npos);

    // Failed in the first step: the start time's fields stay the initial
    // state (no restart state written over them)
    CHECK(msg.find("last good state: the initial state") != std::string::npos);
    CHECK_FALSE(isDir(tc.dir()/"0/uniform/sphState"));
}


TEST_CASE("SIGTERM writes the current time and ends the run", "[robustness][signal]")
{
    SPHtest::testCase& tc = damBreak("robustnessSignal");
    autoPtr<SPH::sphCloud> cloud = tc.makeCloud();
    Time& runTime = tc.runTime();

    SPH::stopSignals stopOnSignal(false);
    for (label i = 0; i < 5; ++i)
    {
        SPH::solveStep(runTime, cloud.ref(), 1e-3);
    }
    REQUIRE_FALSE(runTime.writeTime());

    std::raise(SIGTERM);
    CHECK(SPH::stopSignals::caught() == SIGTERM);
    SPH::solveStep(runTime, cloud.ref(), 1e-3);

    CHECK_FALSE(runTime.run());
    CHECK(runTime.timeIndex() == 6);
    CHECK(isFile(runTime.timePath()/"uniform/time"));
    CHECK(isFile(runTime.timePath()/"uniform/sphState/sphCloud/state"));
    SPH::stopSignals::reset();
}


namespace
{

//- Every output field and the positions of a cloud, copied
struct snapshot
{
    List<point> x;
    HashTable<List<scalar>> scalars;
    HashTable<List<vector>> vectors;

    explicit snapshot(const SPH::sphCloud& c)
    :
        x(c.x())
    {
        const SPH::particleWriter::fields f(c.outputFields());
        forAllConstIters(f.scalars, iter)
        {
            scalars.insert(iter.key(), List<scalar>(*iter.val()));
        }
        forAllConstIters(f.vectors, iter)
        {
            vectors.insert(iter.key(), List<vector>(*iter.val()));
        }
    }

    //- The names of the fields that differ from s's (bitwise), "" if none
    std::string differences(const snapshot& s) const
    {
        std::string d;
        if (x != s.x) d += " x";
        forAllConstIters(scalars, iter)
        {
            if (iter.val() != s.scalars[iter.key()]) d += " " + iter.key();
        }
        forAllConstIters(vectors, iter)
        {
            if (iter.val() != s.vectors[iter.key()]) d += " " + iter.key();
        }
        return d;
    }
};


//- A case of the restart tests in test/run/<name>, with timeScheme scheme
//  (dilatant: the mixture with dilatancy PailhaPouliquen)
SPHtest::testCase* restartCase
(
    const fileName& source,
    const word& name,
    const word& scheme,
    const bool mixture,
    const bool dilatant = false
)
{
    auto* tc = new SPHtest::testCase(source, name);
    dictionary& d = tc->sphProperties();
    d.set("timeScheme", scheme);
    d.set("verletSteps", 7);        // the Euler steps of Verlet cross the restart
    d.set("writeFormats", wordList());
    if (mixture)
    {
        // A packed column collapsing beside clear water: drag, contact
        // stress and the sediment flux all act
        d.set("sedimentConservation", "conservative");
        d.set("sedimentInitialisation", "lithostatic");
        auto alpha = [](const point& c) { return c.x() < 0.02 && c.y() < 0.04 ? 0.55 : 0; };
        tc->setField("alpha.sediment", alpha);
        tc->setField("alpha.water", [&](const point& c) { return 1 - alpha(c); });
        if (dilatant)
        {
            dictionary dilatancy;
            dilatancy.add("type", word("PailhaPouliquen"));
            d.set("dilatancy", dilatancy);
        }
    }
    else
    {
        d.set("dp", dp);
        dictionary wall;
        wall.add("type", "dynamic");    // the DBC walls evolve their density
        d.set("wallBoundary", wall);
    }
    return tc;
}


//- The state after nSteps uninterrupted, against nStop steps, a state
//  written, a new cloud built from it and continued to nSteps; with
//  withRates false the carried rates are removed from the state
std::string restartDifferences
(
    const fileName& source,
    const word& scheme,
    const bool mixture,
    const bool withRates = true,
    const bool dilatant = false
)
{
    const label nStop = 55, nSteps = 80;    // storage reordered at step 50
    const word tag
    (
        scheme + (mixture ? "Mixture" : "") + (dilatant ? "Dilatant" : "")
      + (withRates ? "" : "NoRates")
    );

    // (the cases are never deleted, as the other tests': a Time closes the
    // function object library it loaded, which OpenFOAM cannot reload)
    SPHtest::testCase* tcA =
        restartCase(source, "restartA_" + tag, scheme, mixture, dilatant);
    autoPtr<SPH::sphCloud> a = tcA->makeCloud();
    for (label i = 0; i < nSteps; ++i)
    {
        SPH::solveStep(tcA->runTime(), a.ref(), 1e-3);
    }
    const snapshot uninterrupted(a());
    a.clear();

    SPHtest::testCase* tcB =
        restartCase(source, "restartB_" + tag, scheme, mixture, dilatant);
    Time& runTime = tcB->runTime();
    autoPtr<SPH::sphCloud> b = tcB->makeCloud();
    for (label i = 0; i < nStop; ++i)
    {
        SPH::solveStep(runTime, b.ref(), 1e-3);
    }
    b->writeState();
    const fileName dir(runTime.timePath()/"uniform/sphState/sphCloud");
    CHECK(isFile(dir/"dUdt"));
    CHECK(isFile(dir/"drhodt"));
    if (mixture)
    {
        for (const word f : {"dUsdt", "shearPull", "dsedVoldt", "beta", "shearRate"})
        {
            INFO(f);
            CHECK(isFile(dir/f));
        }
    }
    if (dilatant)
    {
        // The packing rate of the last evaluation, which leapfrog's
        // predictor integrates the packing with
        CHECK(isFile(dir/"dpackingdt"));
    }
    if (!withRates)
    {
        rm(dir/"dUdt");
    }
    b.clear();

    b = tcB->makeCloud();
    REQUIRE(b->restarted());
    CHECK(b->ratesValid() == withRates);
    for (label i = nStop; i < nSteps; ++i)
    {
        SPH::solveStep(runTime, b.ref(), 1e-3);
    }
    return snapshot(b()).differences(uninterrupted);
}

} // End anonymous namespace


TEST_CASE("leapfrog and Verlet continue a written state bitwise (the carried rates are in the state)", "[robustness][restart][timeScheme]")
{
    const fileName damBreak("tutorials/water/damBreak");
    const fileName bed("test/cases/sedimentBed");
    for (const word scheme : {"leapfrog", "Verlet"})
    {
        INFO(scheme << ", single-phase dam break (DBC walls)");
        CHECK(restartDifferences(damBreak, scheme, false) == "");
    }
    for (const word scheme : {"leapfrog", "Verlet"})
    {
        INFO(scheme << ", mixture (packed column beside clear water)");
        CHECK(restartDifferences(bed, scheme, true) == "");
    }

    // Without the carried rates the restart re-evaluates them at the
    // written state: a valid run, but not the uninterrupted one (so the
    // comparison above can fail)
    CHECK(restartDifferences(damBreak, "leapfrog", false, false) != "");

    // A state without carried rates (Euler wrote it) is continued by
    // leapfrog from an evaluation of the written state
    SPHtest::testCase& tc = *restartCase(damBreak, "restartFromEuler", "Euler", false);
    autoPtr<SPH::sphCloud> c = tc.makeCloud();
    SPH::solveStep(tc.runTime(), c.ref(), 1e-3);
    c->writeState();
    CHECK_FALSE(isFile(tc.runTime().timePath()/"uniform/sphState/sphCloud/dUdt"));
    c.clear();
    tc.sphProperties().set("timeScheme", "leapfrog");
    c = tc.makeCloud();
    CHECK_FALSE(c->ratesValid());
    SPH::solveStep(tc.runTime(), c.ref(), 1e-3);
    CHECK(c->ratesValid());
}


TEST_CASE("leapfrog and Verlet continue a written state of a dilatant mixture bitwise (the packing rate is carried)", "[robustness][restart][timeScheme][dilatancy]")
{
    // dilatancy PailhaPouliquen: the evaluation leaves the structural
    // packing's rate d(alpha_0)/dt for the update, as it leaves the drag
    // and shear coefficients; leapfrog's predictor integrates the packing
    // with the previous step's evaluation, so a restart must find that
    // rate in the state (the packed column of the mixture restart test,
    // collapsing: its contact network shears, the packing moves).  Compared
    // as above: every output field (the packing included) and x, bitwise
    const fileName bed("test/cases/sedimentBed");
    for (const word scheme : {"leapfrog", "Verlet"})
    {
        INFO(scheme << ", dilatant mixture (packed column beside clear water)");
        CHECK(restartDifferences(bed, scheme, true, true, true) == "");
    }
}
