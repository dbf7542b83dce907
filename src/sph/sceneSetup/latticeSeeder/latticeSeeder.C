/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "latticeSeeder.H"
#include "meshSearch.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::latticeSeeder::latticeSeeder
(
    const fvMesh& mesh,
    const scalar dp,
    const dictionary& dict
)
:
    mesh_(mesh),
    dp_(dp),
    origin_(Zero),
    nInside_(1, 1, 1)
{
    const boundBox& bb = mesh.bounds();
    const Vector<label>& solD = mesh.solutionD();

    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] > 0)
        {
            origin_[d] = bb.min()[d] + 0.5*dp;
            const scalar n = bb.span()[d]/dp;
            nInside_[d] = label(n + 0.5);
            if (mag(n - nInside_[d]) > 1e-6*n)
            {
                WarningInFunction
                    << "The domain span " << bb.span()[d] << " in direction "
                    << label(d) << " is not a multiple of dp = " << dp
                    << ": the far wall gap differs from dp/2" << endl;
            }
        }
        else
        {
            // Empty direction of a 2D mesh: the mid-plane
            origin_[d] = bb.centre()[d];
            nInside_[d] = 1;
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::point Foam::SPH::latticeSeeder::latticePoint(const labelVector& ijk) const
{
    point p(origin_);
    const Vector<label>& solD = mesh_.solutionD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] > 0)
        {
            p[d] += ijk[d]*dp_;
        }
    }
    return p;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::SPH::latticeSeeder::seeds Foam::SPH::latticeSeeder::fluid
(
    const scalarField& cellField
) const
{
    seeds result;

    labelVector ijk(0, 0, 0);
    for (ijk[2] = 0; ijk[2] < nInside_[2]; ++ijk[2])
    {
        for (ijk[1] = 0; ijk[1] < nInside_[1]; ++ijk[1])
        {
            for (ijk[0] = 0; ijk[0] < nInside_[0]; ++ijk[0])
            {
                const point p(latticePoint(ijk));
                const label celli = mesh_.findCell(p);
                if (celli >= 0 && cellField[celli] > 0.5)
                {
                    result.points.append(p);
                    result.ijk.append(ijk);
                }
            }
        }
    }

    return result;
}


Foam::SPH::latticeSeeder::seeds Foam::SPH::latticeSeeder::walls
(
    const label nLayers
) const
{
    if (Pstream::parRun())
    {
        return wallsParallel(nLayers);
    }

    seeds result;

    const meshSearch search(mesh_);
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    const Vector<label>& solD = mesh_.solutionD();
    const scalar reach = (nLayers + 0.01)*dp_;

    labelVector lo, hi;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        lo[d] = solD[d] > 0 ? -nLayers : 0;
        hi[d] = solD[d] > 0 ? nInside_[d] + nLayers : 1;
    }

    labelVector ijk;
    for (ijk[2] = lo[2]; ijk[2] < hi[2]; ++ijk[2])
    {
        for (ijk[1] = lo[1]; ijk[1] < hi[1]; ++ijk[1])
        {
            for (ijk[0] = lo[0]; ijk[0] < hi[0]; ++ijk[0])
            {
                const point p(latticePoint(ijk));
                if (mesh_.findCell(p) >= 0)
                {
                    continue;
                }

                const label facei = search.findNearestBoundaryFace(p);
                if (facei < 0)
                {
                    continue;
                }
                const label patchi = patches.whichPatch(facei);
                if (!isA<wallPolyPatch>(patches[patchi]))
                {
                    continue;
                }

                const point nearest =
                    mesh_.faces()[facei].nearestPoint(p, mesh_.points()).rawPoint();

                // Max-norm distance over the solved directions
                scalar dist = 0;
                for (direction d = 0; d < vector::nComponents; ++d)
                {
                    if (solD[d] > 0)
                    {
                        dist = max(dist, mag(p[d] - nearest[d]));
                    }
                }

                if (dist <= reach)
                {
                    result.points.append(p);
                    result.ijk.append(ijk);
                }
            }
        }
    }

    return result;
}

// ************************************************************************* //
