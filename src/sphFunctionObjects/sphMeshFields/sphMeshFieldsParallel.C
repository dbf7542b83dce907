/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    sphMeshFields in a parallel run.  A processor's particles (its slab of
    the particle decomposition) are not the particles in its mesh cells
    (decomposePar's decomposition), and a particle's kernel reaches cells
    of several processors.  So, at each write:

    1. every processor sends each of its particles (position, volume,
       alpha^s, velocities, pressure) to every processor whose mesh
       bounding box, grown by the projection's reach, contains it;
    2. each receiver returns, per particle, whether one of its cells
       contains the particle and the sum of the kernel weights of its
       cells (binning: 1 for the containing cell);
    3. the sender adds these up (the normaliser over all cells) and sends
       it back with the first processor that contains the particle;
    4. each receiver adds w/sum of the particle to its cells (kernel), or
       the whole particle to its cell (binning, or no cell centre within
       the support).

    The result equals the serial projection onto the undecomposed mesh up
    to the summation order.

\*---------------------------------------------------------------------------*/

#include "sphMeshFields.H"
#include "kernel.H"
#include "sphCloud.H"
#include "mixtureCloud.H"
#include "PstreamBuffers.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The particles one processor projects for the others
struct projectedParticles
{
    DynamicList<point> x;
    DynamicList<scalar> dV, a, p;
    DynamicList<vector> u, us;

    void append
    (
        const point& xi, const scalar dVi, const scalar ai, const scalar pi,
        const vector& ui, const vector& usi
    )
    {
        x.append(xi); dV.append(dVi); a.append(ai); p.append(pi);
        u.append(ui); us.append(usi);
    }
};


Ostream& operator<<(Ostream& os, const projectedParticles& pp)
{
    os << pp.x << pp.dV << pp.a << pp.p << pp.u << pp.us;
    return os;
}


Istream& operator>>(Istream& is, projectedParticles& pp)
{
    List<point> x; List<scalar> dV, a, p; List<vector> u, us;
    is >> x >> dV >> a >> p >> u >> us;
    pp.x = x; pp.dV = dV; pp.a = a; pp.p = p; pp.u = u; pp.us = us;
    return is;
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::functionObjects::sphMeshFields::parallelSums
(
    const SPH::sphCloud& cloud,
    const scalar thickness,
    const scalar hp,
    cellSums& sums
)
{
    const label nProcs = Pstream::nProcs();
    const label myProc = Pstream::myProcNo();
    const auto* mixture = dynamic_cast<const SPH::mixtureCloud*>(&cloud);
    const bool withSediment = mixture && mixture->hasSediment();
    const bool useKernel = projection_ == projectionType::kernel;
    const SPH::kernel& W = cloud.kern();

    // The mesh bounding boxes of all processors, grown by the reach
    List<boundBox> boxes(nProcs);
    boxes[myProc] = boundBox(mesh_.points(), false);
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);
    const scalar reach =
        (useKernel ? W.qMax()*hp : 0) + 1e-6*mag(mesh_.bounds().span());
    for (boundBox& bb : boxes)
    {
        bb.min() -= vector::uniform(reach);
        bb.max() += vector::uniform(reach);
    }

    // 1. The particles to the processors they may reach
    List<projectedParticles> toSend(nProcs);
    List<DynamicList<label>> sentIndex(nProcs);
    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        const point& x = cloud.x()[i];
        const scalar dV = cloud.particleVolume(i)*thickness;
        const scalar a = withSediment ? mixture->alphaS()[i] : 0;
        sums.particleSediment += a*dV;
        sums.particleWater += (1 - a)*dV;
        const vector us(withSediment ? mixture->Us()[i] : Zero);

        for (label proci = 0; proci < nProcs; ++proci)
        {
            if (boxes[proci].contains(x))
            {
                toSend[proci].append
                (
                    x, dV, a, cloud.p()[i], cloud.u()[i], us
                );
                sentIndex[proci].append(i);
            }
        }
    }

    List<projectedParticles> received(nProcs);
    {
        PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
        for (label proci = 0; proci < nProcs; ++proci)
        {
            UOPstream os(proci, pBufs);
            os << toSend[proci];
        }
        pBufs.finishedSends();
        for (label proci = 0; proci < nProcs; ++proci)
        {
            UIPstream is(proci, pBufs);
            is >> received[proci];
        }
    }

    // 2. Per received particle: in one of my cells? my kernel weight sum
    DynamicList<label> cells;
    DynamicList<scalar> weights;
    List<scalarList> localSum(nProcs);
    List<labelList> ownCell(nProcs);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        const projectedParticles& pp = received[proci];
        localSum[proci].setSize(pp.x.size(), 0);
        ownCell[proci].setSize(pp.x.size(), -1);
        forAll(pp.x, k)
        {
            ownCell[proci][k] = mesh_.findCell(pp.x[k]);
            if (useKernel)
            {
                localSum[proci][k] = kernelWeights(W, pp.x[k], hp, cells, weights);
            }
        }
    }

    // 3. The senders add up the sums and name the containing processor
    List<scalarList> totalSum(nProcs);
    List<labelList> binProc(nProcs);
    {
        PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
        for (label proci = 0; proci < nProcs; ++proci)
        {
            boolList found(ownCell[proci].size());
            forAll(found, k) found[k] = ownCell[proci][k] >= 0;
            UOPstream os(proci, pBufs);
            os << localSum[proci] << found;
        }
        pBufs.finishedSends();

        scalarField sum(cloud.nFluid(), 0);
        labelList firstProc(cloud.nFluid(), labelMax);
        for (label proci = 0; proci < nProcs; ++proci)
        {
            UIPstream is(proci, pBufs);
            scalarList s;
            boolList found;
            is >> s >> found;
            forAll(s, k)
            {
                const label i = sentIndex[proci][k];
                sum[i] += s[k];
                if (found[k]) firstProc[i] = min(firstProc[i], proci);
            }
        }
        for (const label p : firstProc)
        {
            if (p == labelMax) ++sums.nOutside;
        }

        PstreamBuffers pBufs2(Pstream::commsTypes::nonBlocking);
        for (label proci = 0; proci < nProcs; ++proci)
        {
            const labelList idx(sentIndex[proci]);
            UOPstream os(proci, pBufs2);
            os << scalarList(UIndirectList<scalar>(sum, idx))
               << labelList(UIndirectList<label>(firstProc, idx));
        }
        pBufs2.finishedSends();
        for (label proci = 0; proci < nProcs; ++proci)
        {
            UIPstream is(proci, pBufs2);
            is >> totalSum[proci] >> binProc[proci];
        }
    }

    // 4. The contributions to my cells
    for (label proci = 0; proci < nProcs; ++proci)
    {
        const projectedParticles& pp = received[proci];
        forAll(pp.x, k)
        {
            if (binProc[proci][k] == labelMax) continue;   // outside the mesh

            const scalar sum = totalSum[proci][k];
            if (useKernel && sum > 0)
            {
                kernelWeights(W, pp.x[k], hp, cells, weights);
                forAll(cells, c)
                {
                    sums.add
                    (
                        cells[c], weights[c]/sum, pp.dV[k], pp.a[k],
                        pp.u[k], pp.us[k], pp.p[k]
                    );
                }
            }
            else if (binProc[proci][k] == myProc && ownCell[proci][k] >= 0)
            {
                sums.add
                (
                    ownCell[proci][k], 1, pp.dV[k], pp.a[k], pp.u[k],
                    pp.us[k], pp.p[k]
                );
            }
        }
    }
}

// ************************************************************************* //
