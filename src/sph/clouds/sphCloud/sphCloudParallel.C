/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    Parallel runs of sphCloud over OpenFOAM's Pstream (MPI):
    `decomposePar; mpirun -np N sphSedimentFoam -parallel`.

    Decomposition: particle space, in slabs along the longest solved axis of
    the mesh's (global) bounding box.  Processor p owns the fluid particles
    with cuts_[p-1] <= x[axis] < cuts_[p].  The cuts are chosen so that every
    slab holds the same number of fluid particles (a global histogram), at
    the first step and every reorderInterval steps, so the decomposition
    follows the flow.  The decomposed mesh of decomposePar is used for what
    is cell based: each processor seeds the particles of its own cells and
    reads its cells' fields; the particles move to their slab before the
    first step.  (Following the mesh decomposition instead would need a
    global point location for every migrating particle and halos along
    arbitrary processor patches; slabs give both from one coordinate.)

    Wall particles are replicated: every processor holds all of them, in the
    same (lattice) order.  An evaluation uses only the walls within
    haloWidth_ + dp of the slab (set aside and put back around it, like the
    halo): those are all the walls an owned particle's rates can depend on,
    and their wall state, from the owned and halo fluid, is exact.

    Halo: before each evaluation, every owned fluid particle closer than
    haloWidth_ = 2 support + dp to another processor's slab is copied to it,
    with all its fields (particleFields), and inserted as fluid before the
    walls; after the evaluation the copies are removed, so that outside
    updateRates a processor holds its owned particles only.  Two supports:
    the rates of a particle use neighbour quantities that are themselves
    sums over neighbours (wall pressure, eddy viscosity, sediment stress),
    dp: the particles' motion within the step.

    Migration: after each step, the fluid particles outside this slab are
    sent to their owner with all their fields.

    Global reductions: the time step (the maximum speed, acceleration and
    wave speed before the limits, then min of the step), the blow-up checks
    (a failure anywhere stops every processor), the progress line and the
    summary; the function objects reduce their own sums.

\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphPstreamLists.H"
#include "PstreamBuffers.H"
#include "PstreamCombineReduceOps.H"
#include "globalIndex.H"
#include "UIndirectList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The fields of one type that are allocated for all n particles
template<class Type>
bool carried(const List<Type>* f, const label n)
{
    return f->size() == n;
}


//- Write the values at idx of every field (an empty list for a field
//  that is not carried: the stream has one list per field)
template<class Type>
void packFields
(
    Ostream& os,
    const DynamicList<List<Type>*>& fields,
    const labelUList& idx,
    const label n
)
{
    for (const List<Type>* f : fields)
    {
        if (carried(f, n))
        {
            os << List<Type>(UIndirectList<Type>(*f, idx));
        }
        else
        {
            os << List<Type>();
        }
    }
}


//- Insert values into every carried field at position at
template<class Type>
void insertFields
(
    const DynamicList<List<Type>*>& fields,
    const List<DynamicList<Type>>& received,
    const label at,
    const label n,
    const label nNew
)
{
    forAll(fields, k)
    {
        List<Type>& f = *fields[k];
        if (!carried(&f, n)) continue;

        const List<Type>& values = received[k];
        List<Type> result(n + nNew);
        for (label i = 0; i < at; ++i) result[i] = f[i];
        for (label i = 0; i < nNew; ++i)
        {
            // A field the sender did not carry: zero (not read before set)
            result[at + i] = values.size() == nNew ? values[i] : pTraits<Type>::zero;
        }
        for (label i = at; i < n; ++i) result[nNew + i] = f[i];
        f.transfer(result);
    }
}


//- Remove entries [start, start + count) of every carried field
template<class Type>
void eraseFields
(
    const DynamicList<List<Type>*>& fields,
    const label start,
    const label count,
    const label n
)
{
    for (List<Type>* fp : fields)
    {
        List<Type>& f = *fp;
        if (!carried(&f, n)) continue;
        for (label i = start + count; i < n; ++i) f[i - count] = f[i];
        f.setSize(n - count);
    }
}


//- Drop the fluid entries not kept from every carried field
template<class Type>
void compactFields
(
    const DynamicList<List<Type>*>& fields,
    const boolList& keep,
    const label n
)
{
    for (List<Type>* f : fields)
    {
        if (carried(f, n)) Foam::SPH::compactFirst(*f, keep);
    }
}


//- Keep the fluid and the near walls in every carried field; the far
//  walls' values go to stash
template<class Type>
void setAsideWalls
(
    const DynamicList<List<Type>*>& fields,
    const label nFluid,
    const label n,
    const labelList& near,
    const labelList& far,
    List<List<Type>>& stash
)
{
    stash.setSize(fields.size());
    forAll(fields, k)
    {
        List<Type>& f = *fields[k];
        if (!carried(&f, n))
        {
            stash[k].clear();
            continue;
        }
        stash[k] = UIndirectList<Type>(SubList<Type>(f, n - nFluid, nFluid), far);
        List<Type> result(nFluid + near.size());
        for (label i = 0; i < nFluid; ++i) result[i] = f[i];
        forAll(near, j) result[nFluid + j] = f[nFluid + near[j]];
        f.transfer(result);
    }
}


//- Put the far walls back, in their places among the walls
template<class Type>
void restoreWalls
(
    const DynamicList<List<Type>*>& fields,
    const label nFluid,
    const labelList& near,
    const labelList& far,
    const List<List<Type>>& stash
)
{
    const label n = nFluid + near.size();
    forAll(fields, k)
    {
        List<Type>& f = *fields[k];
        if (!carried(&f, n)) continue;

        // A field allocated during the evaluation: zero at the far walls
        const bool stashed = k < stash.size() && stash[k].size() == far.size();
        List<Type> result(n + far.size());
        for (label i = 0; i < nFluid; ++i) result[i] = f[i];
        forAll(near, j) result[nFluid + near[j]] = f[nFluid + j];
        forAll(far, j)
        {
            result[nFluid + far[j]] = stashed ? stash[k][j] : pTraits<Type>::zero;
        }
        f.transfer(result);
    }
}


//- Distance of coordinate c to the interval [lo, hi)
inline scalar intervalDistance(const scalar c, const scalar lo, const scalar hi)
{
    return c < lo ? lo - c : (c > hi ? c - hi : 0);
}


//- Received values of all fields, by type
struct receivedValues
{
    List<DynamicList<scalar>> scalars;
    List<DynamicList<vector>> vectors;
    List<DynamicList<label>> labels;
    label n = 0;
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Send the fluid particles sendTo[r] to every processor r, return the
//  values received from all (in processor order)
static receivedValues exchangeParticles
(
    const sphCloud::particleFieldRefs& refs,
    const List<DynamicList<label>>& sendTo,
    const label n
)
{
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci == Pstream::myProcNo()) continue;
        UOPstream os(proci, pBufs);
        os << sendTo[proci].size();
        packFields(os, refs.scalars, sendTo[proci], n);
        packFields(os, refs.vectors, sendTo[proci], n);
        packFields(os, refs.labels, sendTo[proci], n);
    }
    pBufs.finishedSends();

    receivedValues result;
    result.scalars.setSize(refs.scalars.size());
    result.vectors.setSize(refs.vectors.size());
    result.labels.setSize(refs.labels.size());
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci == Pstream::myProcNo()) continue;
        UIPstream is(proci, pBufs);
        const label nRecv = readLabel(is);
        appendReceivedLists(is, refs.scalars.size(), result.scalars);
        appendReceivedLists(is, refs.vectors.size(), result.vectors);
        appendReceivedLists(is, refs.labels.size(), result.labels);
        result.n += nRecv;
    }
    return result;
}


static void insertReceived
(
    const sphCloud::particleFieldRefs& refs,
    const receivedValues& r,
    const label at,
    const label n
)
{
    insertFields(refs.scalars, r.scalars, at, n, r.n);
    insertFields(refs.vectors, r.vectors, at, n, r.n);
    insertFields(refs.labels, r.labels, at, n, r.n);
}

} // End namespace SPH
} // End namespace Foam


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::SPH::sphCloud::particleFields(particleFieldRefs& f)
{
    f.vectors.append(&x_);
    f.vectors.append(&u_);
    f.scalars.append(&rho_);
    f.scalars.append(&p_);
    f.scalars.append(&m_);
    f.vectors.append(&uWall_);
    f.labels.append(&id_);
    f.vectors.append(&dudt_);
    f.scalars.append(&drhodt_);
    f.vectors.append(&x0_);
    f.vectors.append(&u0_);
    f.scalars.append(&rho0_);
}


Foam::label Foam::SPH::sphCloud::slabOwner(const scalar c) const
{
    label proci = 0;
    while (proci < cuts_.size() && c >= cuts_[proci]) ++proci;
    return proci;
}


void Foam::SPH::sphCloud::balanceSlabs()
{
    const label nProcs = Pstream::nProcs();
    const boundBox& bb = mesh_.bounds();
    const scalar lo = bb.min()[sliceAxis_] - dp_;
    const scalar span = bb.span()[sliceAxis_] + 2*dp_;

    // Global histogram of the fluid coordinates, bins of dp/4
    const label nBins = max(label(4*span/dp_), 4*nProcs);
    List<label> count(nBins, 0);
    for (label i = 0; i < nFluid_; ++i)
    {
        const scalar s = (x_[i][sliceAxis_] - lo)/span;
        count[min(max(label(s*nBins), 0), nBins - 1)]++;
    }
    Pstream::listCombineGather(count, plusEqOp<label>());
    Pstream::listCombineScatter(count);

    label total = 0;
    for (const label c : count) total += c;

    // Cut r after the bin where the running count reaches r/nProcs
    cuts_.setSize(nProcs - 1);
    label running = 0;
    label bin = 0;
    for (label r = 1; r < nProcs; ++r)
    {
        const scalar target = scalar(r)*total/nProcs;
        while (bin < nBins && running + count[bin] <= target)
        {
            running += count[bin++];
        }
        cuts_[r - 1] = lo + span*scalar(bin)/nBins;
    }
}


void Foam::SPH::sphCloud::migrateParticles()
{
    const label myProc = Pstream::myProcNo();
    const label n = x_.size();

    List<DynamicList<label>> sendTo(Pstream::nProcs());
    boolList keep(nFluid_, true);
    label nKept = nFluid_;
    for (label i = 0; i < nFluid_; ++i)
    {
        const label proci = slabOwner(x_[i][sliceAxis_]);
        if (proci != myProc)
        {
            sendTo[proci].append(i);
            keep[i] = false;
            --nKept;
            ++nMigrated_;
        }
    }

    particleFieldRefs refs;
    particleFields(refs);

    const receivedValues received(exchangeParticles(refs, sendTo, n));

    compactFields(refs.scalars, keep, n);
    compactFields(refs.vectors, keep, n);
    compactFields(refs.labels, keep, n);
    const label nAfter = n - (nFluid_ - nKept);
    nFluid_ = nKept;

    insertReceived(refs, received, nFluid_, nAfter);
    nFluid_ += received.n;
}


void Foam::SPH::sphCloud::insertHalo()
{
    const label myProc = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    particleFieldRefs refs;
    particleFields(refs);

    // The walls that can reach an owned particle's rates
    {
        const scalar lo = myProc > 0 ? cuts_[myProc - 1] : -GREAT;
        const scalar hi = myProc < nProcs - 1 ? cuts_[myProc] : GREAT;
        const label nW = nWall();
        DynamicList<label> near(nW), far(nW);
        for (label w = 0; w < nW; ++w)
        {
            const scalar c = x_[nFluid_ + w][sliceAxis_];
            (intervalDistance(c, lo, hi) < haloWidth_ + dp_ ? near : far)
                .append(w);
        }
        nearWalls_.transfer(near);
        farWalls_.transfer(far);

        const label n = x_.size();
        setAsideWalls(refs.scalars, nFluid_, n, nearWalls_, farWalls_, farScalars_);
        setAsideWalls(refs.vectors, nFluid_, n, nearWalls_, farWalls_, farVectors_);
        setAsideWalls(refs.labels, nFluid_, n, nearWalls_, farWalls_, farLabels_);
    }
    const label n = x_.size();

    List<DynamicList<label>> sendTo(nProcs);
    for (label i = 0; i < nFluid_; ++i)
    {
        const scalar c = x_[i][sliceAxis_];
        for (label proci = 0; proci < nProcs; ++proci)
        {
            if (proci == myProc) continue;
            const scalar lo = proci > 0 ? cuts_[proci - 1] : -GREAT;
            const scalar hi = proci < nProcs - 1 ? cuts_[proci] : GREAT;
            if (intervalDistance(c, lo, hi) < haloWidth_)
            {
                sendTo[proci].append(i);
            }
        }
    }

    const receivedValues received(exchangeParticles(refs, sendTo, n));
    insertReceived(refs, received, nFluid_, n);
    nFluid_ += received.n;
    nHalo_ = received.n;
}


void Foam::SPH::sphCloud::removeHalo()
{
    particleFieldRefs refs;
    particleFields(refs);
    const label n = x_.size();
    const label start = nFluid_ - nHalo_;

    eraseFields(refs.scalars, start, nHalo_, n);
    eraseFields(refs.vectors, start, nHalo_, n);
    eraseFields(refs.labels, start, nHalo_, n);
    nFluid_ = start;
    nHalo_ = 0;

    restoreWalls(refs.scalars, nFluid_, nearWalls_, farWalls_, farScalars_);
    restoreWalls(refs.vectors, nFluid_, nearWalls_, farWalls_, farVectors_);
    restoreWalls(refs.labels, nFluid_, nearWalls_, farWalls_, farLabels_);
}


void Foam::SPH::sphCloud::combineColumnTops
(
    HashTable<scalar, labelVector, Hash<labelVector>>& tops
)
{
    if (!Pstream::parRun()) return;
    Pstream::mapCombineGather(tops, maxEqOp<scalar>());
    Pstream::mapCombineScatter(tops);
}


void Foam::SPH::sphCloud::makeGlobalIds()
{
    if (!Pstream::parRun()) return;

    // Fluid: numbered processor by processor; walls (the same on every
    // processor) after all fluid particles
    const globalIndex fluidIndex(nFluid_);
    for (label i = 0; i < nFluid_; ++i)
    {
        id_[i] = fluidIndex.toGlobal(i);
    }
    for (label i = nFluid_; i < x_.size(); ++i)
    {
        id_[i] = fluidIndex.size() + i - nFluid_;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::sphCloud::distribute()
{
    if (!Pstream::parRun() || distributed_)
    {
        return;
    }
    distributed_ = true;

    if (wallBoundary_->evolvesWallDensity())
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'wallBoundary' in dictionary " << dict_.name()
            << " is " << wallBoundary_->type() << ": its wall particles"
            << " evolve their density, which the replicated walls of a"
            << " parallel run do not keep consistent" << nl
            << "    allowed in parallel: dummyParticles" << nl
            << exit(FatalIOError);
    }

    // The longest solved axis of the mesh
    const vector span(mesh_.bounds().span());
    sliceAxis_ = 0;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (mesh_.solutionD()[d] > 0 && span[d] > span[sliceAxis_])
        {
            sliceAxis_ = d;
        }
    }
    haloWidth_ = 2*kernel_->support() + dp_;

    balanceSlabs();
    migrateParticles();

    Info<< "    parallel: " << Pstream::nProcs() << " slabs along "
        << vector::componentNames[sliceAxis_] << ", cuts " << cuts_
        << ", halo width " << haloWidth_ << ", walls on every processor"
        << " (an evaluation uses those within halo width + dp)"
        << nl << endl;
}


Foam::label Foam::SPH::sphCloud::nFluidGlobal() const
{
    return returnReduce(nOwnedFluid(), sumOp<label>());
}

// ************************************************************************* //
