/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    Blow-up detection of sphCloud: the checks of each step, the restore of
    the state at the start of a failed step and the diagnosis.

\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "wallPolyPatch.H"
#include "emptyPolyPatch.H"
#include "wedgePolyPatch.H"
#include "OStringStream.H"
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The names of the checks; compared by address
const char* const nonFiniteX = "NaN or Inf in the position x";
const char* const nonFiniteU = "NaN or Inf in the velocity U";
const char* const nonFiniteRho = "NaN or Inf in the density rho";
const char* const densityBandCheck = "density outside densityBand";
const char* const throughWallCheck = "fluid particle through a wall";
const char* const outsideMeshCheck =
    "fluid particle outside the mesh (inside a wall)";

inline bool isFinite(const Foam::vector& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

const char* const sideNames[6] =
    {"x min", "x max", "y min", "y max", "z min", "z max"};

} // End anonymous namespace


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::SPH::sphCloud::classifyBoundary()
{
    // A side of the bounding box is closed if the boundary faces on its
    // plane are wall faces only: a particle beyond it went through a wall.
    // Particles beyond an open side (another patch type) are removed as
    // leaving the domain.
    const boundBox& bb = mesh_.bounds();
    const scalar tol = 1e-6*mag(bb.span());

    FixedList<bool, 6> hasWall(false);
    FixedList<bool, 6> hasOpen(false);
    closedMesh_ = true;

    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        // Processor patches (parallel) are inside the domain
        if (isA<emptyPolyPatch>(pp) || isA<wedgePolyPatch>(pp) || pp.coupled())
        {
            continue;
        }
        const bool wall = isA<wallPolyPatch>(pp);
        closedMesh_ = closedMesh_ && (wall || pp.empty());

        for (const point& c : pp.faceCentres())
        {
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                FixedList<bool, 6>& flags = wall ? hasWall : hasOpen;
                if (mag(c[d] - bb.min()[d]) <= tol) flags[2*d] = true;
                if (mag(c[d] - bb.max()[d]) <= tol) flags[2*d + 1] = true;
            }
        }
    }

    // Parallel: the sides of the whole mesh
    for (label s = 0; s < 6; ++s)
    {
        reduce(hasWall[s], orOp<bool>());
        reduce(hasOpen[s], orOp<bool>());
    }
    reduce(closedMesh_, andOp<bool>());

    const Vector<label>& solD = mesh_.solutionD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        for (label s = 2*d; s < 2*d + 2; ++s)
        {
            wallSide_[s] = solD[d] > 0 && hasWall[s] && !hasOpen[s];
        }
    }

    // A mesh of axis-aligned box cells filling its bounding box (the
    // cells' volumes add up to the box's)
    boxMesh_ = true;
    const pointField& points = mesh_.points();
    const labelListList& cellPoints = mesh_.cellPoints();
    forAll(cellPoints, celli)
    {
        const labelList& cPoints = cellPoints[celli];
        const boundBox cellBb(points, cPoints, false);
        const scalar tol = 1e-8*mag(cellBb.span());
        boxMesh_ = boxMesh_
            && mesh_.cells()[celli].size() == 6 && cPoints.size() == 8;
        for (label k = 0; boxMesh_ && k < cPoints.size(); ++k)
        {
            const point& pt = points[cPoints[k]];
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                boxMesh_ = boxMesh_
                 && (
                        mag(pt[d] - cellBb.min()[d]) <= tol
                     || mag(pt[d] - cellBb.max()[d]) <= tol
                    );
            }
        }
        if (!boxMesh_) break;
    }
    const scalar boxVolume = cmptProduct(bb.span());
    const scalar meshVolume = gSum(mesh_.cellVolumes());    // all processors
    boxMesh_ = boxMesh_ && mag(meshVolume - boxVolume) <= 1e-9*boxVolume;
    reduce(boxMesh_, andOp<bool>());
}


const char* Foam::SPH::sphCloud::particleFault(const label i) const
{
    const point& x = x_[i];
    if (!isFinite(x)) return nonFiniteX;
    if (!isFinite(u_[i])) return nonFiniteU;
    if (!std::isfinite(rho_[i])) return nonFiniteRho;

    const boundBox& bb = mesh_.bounds();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if
        (
            (wallSide_[2*d] && x[d] < bb.min()[d])
         || (wallSide_[2*d + 1] && x[d] > bb.max()[d])
        )
        {
            return throughWallCheck;
        }
    }

    if (mag(rho_[i]/eos_->rho0() - 1) > densityBand_) return densityBandCheck;
    return nullptr;
}


bool Foam::SPH::sphCloud::checkState()
{
    // One pass over the fluid particles; the first failing particle (in
    // storage order, whatever the thread count)
    label bad = labelMax;

    // Serial below ompMinParticles, like the step's other regions (a
    // region of 2 threads on a busy machine waits for a descheduled one)
    #pragma omp parallel if (nFluid_ >= ompMinParticles_)
    {
        threadProfile::enter();
        #pragma omp for schedule(static) reduction(min:bad)
        for (label i = 0; i < nFluid_; ++i)
        {
            if (i < bad && particleFault(i))
            {
                bad = i;
            }
        }
        threadProfile::mark(threadProfile::checkState);
    }

    const char* check = bad < nFluid_ ? particleFault(bad) : nullptr;

    // At write times, in a mesh closed by walls: inside a cell (findCell
    // uses the mesh's octree; serial, as the tree is built on first use).
    // Not in a parallel run: a processor's particles (its slab) are not in
    // its mesh cells
    // A mesh that fills its bounding box with box cells needs no point
    // location: a particle beyond the box went through a wall (above)
    if
    (
        !check && closedMesh_ && !boxMesh_ && mesh_.time().writeTime()
     && !Pstream::parRun()
    )
    {
        for (label i = 0; i < nFluid_; ++i)
        {
            if (mesh_.findCell(x_[i]) < 0)
            {
                bad = i;
                check = outsideMeshCheck;
                break;
            }
        }
    }

    // Parallel: a failure on any processor stops all of them
    const bool anyFailed = returnReduce(check != nullptr, orOp<bool>());
    if (!anyFailed)
    {
        return true;
    }
    if (!check)
    {
        restoreOldState();
        failure_ =
            "Blow-up detected in SPH cloud " + name()
          + " on another processor (its log has the diagnosis)\n";
        return false;
    }

    const Time& runTime = mesh_.time();
    OStringStream os;
    os  << "Blow-up detected in SPH cloud " << name()
        << " in the step to time " << runTime.timeName()
        << " (step " << nSteps_ + 1 << ", deltaT " << runTime.deltaTValue()
        << ", stable step set by the " << deltaTLimiter_ << " limit)" << nl
        << "    check: " << check;

    if (check == densityBandCheck)
    {
        os  << ": |rho/rho0 - 1| = " << mag(rho_[bad]/eos_->rho0() - 1)
            << " > densityBand " << densityBand_
            << " (rho0 " << eos_->rho0() << ", " << dict_.name() << ")";
    }
    else if (check == throughWallCheck)
    {
        const boundBox& bb = mesh_.bounds();
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (wallSide_[2*d] && x_[bad][d] < bb.min()[d])
            {
                os  << ": beyond the wall at " << sideNames[2*d] << " = "
                    << bb.min()[d];
            }
            if (wallSide_[2*d + 1] && x_[bad][d] > bb.max()[d])
            {
                os  << ": beyond the wall at " << sideNames[2*d + 1] << " = "
                    << bb.max()[d];
            }
        }
    }
    os  << nl
        << "    particle id " << id_[bad] << " (fluid particle " << bad
        << " of " << nFluid_ << ") after the failed step:" << nl
        << describeParticle(bad).c_str();

    // The largest acceleration of the failed step's last evaluation
    label iMax = -1;
    scalar a2Max = -1;
    for (label i = 0; i < nFluid_; ++i)
    {
        const scalar a2 = magSqr(dudt_[i]);
        if (!std::isfinite(a2))
        {
            iMax = i;
            a2Max = a2;
            break;
        }
        if (a2 > a2Max)
        {
            iMax = i;
            a2Max = a2;
        }
    }
    if (iMax >= 0)
    {
        os  << "    largest acceleration in the step: " << sqrt(a2Max)
            << " m/s^2 (particle id " << id_[iMax] << " at " << x_[iMax]
            << ")" << nl;
    }

    // Back to the state at the start of the step (no particle was removed
    // or reordered: the checks come first)
    restoreOldState();

    os  << describeAccelerationTerms(bad).c_str();

    failure_ = os.str();
    return false;
}


void Foam::SPH::sphCloud::restoreOldState()
{
    x_ = x0_;
    u_ = u0_;
    rho_ = rho0_;
    maxAcceleration_ = maxAcceleration0_;
    updatePressure();

    // The rates are those of the failed step, not of the restored state
    ratesValid_ = false;
}


void Foam::SPH::sphCloud::accelerationTerms
(
    const label,
    wordList& names,
    List<vector>& terms
) const
{
    names.clear();
    terms.clear();
}


Foam::string Foam::SPH::sphCloud::describeParticle(const label i) const
{
    OStringStream os;
    os  << "        x " << x_[i] << ", U " << u_[i] << " (|U| " << mag(u_[i])
        << ")" << nl
        << "        rho " << rho_[i] << " (rho/rho0 - 1 = "
        << rho_[i]/eos_->rho0() - 1 << "), p " << eos_->p(rho_[i])
        << ", |dU/dt| " << mag(dudt_[i]) << ", drho/dt " << drhodt_[i] << nl;
    return os.str();
}


Foam::string Foam::SPH::sphCloud::describeAccelerationTerms(const label i)
{
    // The wall state and the neighbours of the current state
    search_.build(x_);
    updatePressure();
    wallBoundary_->correct(*this);

    wordList names;
    List<vector> terms;
    accelerationTerms(i, names, terms);

    OStringStream os;
    if (names.empty())
    {
        return os.str();
    }

    os  << "    acceleration terms of particle id " << id_[i]
        << " at the last good state:" << nl;
    label dominant = 0;
    forAll(names, k)
    {
        os  << "        " << names[k] << ": " << terms[k]
            << " (magnitude " << mag(terms[k]) << ")" << nl;
        if (mag(terms[k]) > mag(terms[dominant])) dominant = k;
    }
    os  << "        dominant: " << names[dominant] << nl;
    return os.str();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::SPH::sphCloud::checkDeltaT(const scalar dt)
{
    failure_.clear();
    if (dt >= minDeltaT_)
    {
        return true;
    }

    // The particle behind the limit: the fastest one for the acoustic
    // limit, the most accelerated one otherwise
    label iFast = 0, iAcc = 0;
    for (label i = 1; i < nFluid_; ++i)
    {
        if (magSqr(u_[i]) > magSqr(u_[iFast])) iFast = i;
        if (magSqr(dudt_[i]) > magSqr(dudt_[iAcc])) iAcc = i;
    }
    const label i = deltaTLimiter_ == "force" ? iAcc : iFast;

    OStringStream os;
    os  << "Blow-up detected in SPH cloud " << name()
        << " at time " << mesh_.time().timeName()
        << " (after step " << nSteps_ << ")" << nl
        << "    check: time step collapse: the stable step " << dt
        << " s (set by the " << deltaTLimiter_ << " limit) is below minDeltaT "
        << minDeltaT_ << " s (" << dict_.name() << ")" << nl
        << "    largest speed " << mag(u_[iFast]) << " m/s (particle id "
        << id_[iFast] << "), largest acceleration " << maxAcceleration_
        << " m/s^2 (particle id " << id_[iAcc] << ")" << nl;

    if (nFluid_)
    {
        os  << "    particle id " << id_[i] << " (fluid particle " << i
            << " of " << nFluid_ << "):" << nl
            << describeParticle(i).c_str()
            << describeAccelerationTerms(i).c_str();
    }

    failure_ = os.str();
    return false;
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::SPH::stopOnFailure(Time& runTime, sphCloud& cloud)
{
    if (cloud.seededState())
    {
        // Failed in the first step: the start time's fields are the last
        // good state (a state written there would override them next run)
        FatalErrorInFunction
            << cloud.failure().c_str()
            << "    last good state: the initial state, seeded from the"
            << " fields of time " << runTime.timeName() << " (not rewritten)"
            << nl << exit(FatalError);
    }

    Info<< nl << "Blow-up check failed: writing the last good state, time "
        << runTime.timeName() << nl << endl;

    cloud.writeParticles();
    cloud.writeState();
    runTime.writeNow();

    FatalErrorInFunction
        << cloud.failure().c_str()
        << "    last good state written: time " << runTime.timeName()
        << " (" << runTime.timePath() << ")" << nl
        << exit(FatalError);
}

// ************************************************************************* //
