/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    lagrangian output of a parallel run.  A processor's particles (its slab
    of the particle decomposition) are not the particles in its mesh cells
    (decomposePar's decomposition), and the lagrangian files of
    processorN/<time> must hold the particles of processor N's cells for
    reconstructPar.  So each particle is offered to the processors whose
    mesh bounding box contains it, goes with its fields to the first one
    that finds it in a cell, and stays (to be counted as outside) if none
    does.

\*---------------------------------------------------------------------------*/

#include "lagrangianParticleWriter.H"
#include "sphPstreamLists.H"
#include "PstreamBuffers.H"
#include "UIndirectList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

template<class Type>
void send
(
    Ostream& os,
    const HashTable<const UList<Type>*>& table,
    const labelUList& idx
)
{
    for (const word& name : table.sortedToc())
    {
        os << List<Type>(UIndirectList<Type>(*table[name], idx));
    }
}


template<class Type>
void store
(
    const HashTable<const UList<Type>*>& table,
    List<DynamicList<Type>>& values,
    PtrList<List<Type>>& storage,
    HashTable<const UList<Type>*>& result
)
{
    const wordList names(table.sortedToc());
    storage.setSize(names.size());
    forAll(names, k)
    {
        storage.set(k, new List<Type>(std::move(values[k])));
        result.insert(names[k], &storage[k]);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::SPH::lagrangianParticleWriter::toMeshProcessors
(
    const UList<point>& points,
    const fields& pointData,
    List<point>& x,
    PtrList<List<scalar>>& scalars,
    PtrList<List<vector>>& vectors,
    PtrList<List<label>>& labels,
    fields& result
) const
{
    const label nProcs = Pstream::nProcs();
    const label n = points.size();

    List<boundBox> boxes(nProcs);
    boxes[Pstream::myProcNo()] = boundBox(mesh_.points(), false);
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);
    const scalar tol = 1e-6*mag(mesh_.bounds().span());
    for (boundBox& bb : boxes)
    {
        bb.min() -= vector::uniform(tol);
        bb.max() += vector::uniform(tol);
    }

    // Ask the candidates whether one of their cells holds the particle
    List<DynamicList<label>> asked(nProcs);
    for (label i = 0; i < n; ++i)
    {
        for (label proci = 0; proci < nProcs; ++proci)
        {
            if (boxes[proci].contains(points[i])) asked[proci].append(i);
        }
    }
    labelList dest(n, Pstream::myProcNo());
    {
        PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
        for (label proci = 0; proci < nProcs; ++proci)
        {
            UOPstream os(proci, pBufs);
            os << List<point>(UIndirectList<point>(points, asked[proci]));
        }
        pBufs.finishedSends();

        PstreamBuffers answers(Pstream::commsTypes::nonBlocking);
        for (label proci = 0; proci < nProcs; ++proci)
        {
            UIPstream is(proci, pBufs);
            const List<point> p(is);
            boolList found(p.size());
            forAll(p, k) found[k] = mesh_.findCell(p[k]) >= 0;
            UOPstream os(proci, answers);
            os << found;
        }
        answers.finishedSends();

        boolList assigned(n, false);
        for (label proci = 0; proci < nProcs; ++proci)
        {
            UIPstream is(proci, answers);
            const boolList found(is);
            forAll(found, k)
            {
                const label i = asked[proci][k];
                if (found[k] && !assigned[i])
                {
                    dest[i] = proci;
                    assigned[i] = true;
                }
            }
        }
    }

    // Send the particles with their fields
    List<DynamicList<label>> sendTo(nProcs);
    forAll(dest, i) sendTo[dest[i]].append(i);

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        UOPstream os(proci, pBufs);
        os << List<point>(UIndirectList<point>(points, sendTo[proci]));
        send(os, pointData.scalars, sendTo[proci]);
        send(os, pointData.vectors, sendTo[proci]);
        send(os, pointData.labels, sendTo[proci]);
    }
    pBufs.finishedSends();

    DynamicList<point> allX;
    List<DynamicList<scalar>> s;
    List<DynamicList<vector>> v;
    List<DynamicList<label>> l;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        UIPstream is(proci, pBufs);
        const List<point> p(is);
        allX.append(p);
        appendReceivedLists(is, pointData.scalars.size(), s);
        appendReceivedLists(is, pointData.vectors.size(), v);
        appendReceivedLists(is, pointData.labels.size(), l);
    }
    x.transfer(allX);
    store(pointData.scalars, s, scalars, result.scalars);
    store(pointData.vectors, v, vectors, result.vectors);
    store(pointData.labels, l, labels, result.labels);
}

// ************************************************************************* //
