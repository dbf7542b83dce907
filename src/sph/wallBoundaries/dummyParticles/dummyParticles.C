/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "dummyParticles.H"
#include "sphCloud.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace wallBoundaries
{
    defineTypeNameAndDebug(dummyParticles, 0);
    addToRunTimeSelectionTable(wallBoundary, dummyParticles, dictionary);
}
}
}


Foam::SPH::wallBoundaries::dummyParticles::dummyParticles
(
    const dictionary& dict
)
:
    // A thin sheet at zero or negative pressure sliding along a wall
    // feels no push from walls whose pressure is extrapolated from it,
    // and can reach the wall line (violent impacts, jets, outflows): the
    // contact pressure pushes it back within 0.9 dp of a wall particle,
    // closer than a fluid particle comes in a flow at rest (dp, less the
    // compression of the water: 0.5 % at the bottom of a tank whose sound
    // speed is 10 sqrt(gH); with 1 dp the contact pressure disturbed
    // such a tank)
    wallBoundary(dict, 0.9)
{}


void Foam::SPH::wallBoundaries::dummyParticles::correct(sphCloud& cloud) const
{
    const label nFluid = cloud.nFluid();
    const label n = cloud.x().size();
    const pointField& x = cloud.x();
    const vectorField& u = cloud.u();
    const vector& g = cloud.g();
    const kernel& W = cloud.kern();
    const equationOfState& eos = cloud.eos();
    const labelList& start = cloud.search().neighbourStart();
    const labelList& nbr = cloud.search().neighbours();

    scalarField& p = cloud.pRef();
    scalarField& rho = cloud.rhoRef();
    vectorField& uWall = cloud.uWallRef();

    #pragma omp parallel for schedule(static)
    for (label w = nFluid; w < n; ++w)
    {
        scalar sumW = 0;
        scalar sumPW = 0;
        vector sumRhoRW(Zero);
        vector sumUW(Zero);

        for (label k = start[w]; k < start[w + 1]; ++k)
        {
            const label f = nbr[k];
            if (f >= nFluid) continue;

            const vector rwf = x[w] - x[f];
            const scalar Wwf = W.W(mag(rwf));
            sumW += Wwf;
            sumPW += p[f]*Wwf;
            sumRhoRW += (rho[f]*Wwf)*rwf;
            sumUW += Wwf*u[f];
        }

        if (sumW > VSMALL)
        {
            p[w] = max((sumPW + (g & sumRhoRW))/sumW, 0);
            uWall[w] = -sumUW/sumW;
        }
        else
        {
            p[w] = 0;
            uWall[w] = Zero;
        }
        rho[w] = eos.rho(p[w]);
    }
}

// ************************************************************************* //
