/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "WenYu.H"
#include "SchillerNaumann.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace dragModels
{
    defineTypeNameAndDebug(WenYu, 0);
    addToRunTimeSelectionTable(dragModel, WenYu, dictionary);
}
}
}


Foam::SPH::dragModels::WenYu::WenYu
(
    const dictionary& dict,
    const phase& sediment,
    const phase& water
)
:
    dragModel(dict, sediment, water)
{}


Foam::scalar Foam::SPH::dragModels::WenYu::K
(
    const scalar alphaS,
    const scalar magUr
) const
{
    const scalar alphaF = boundedAlphaF(alphaS);

    // Clear water (alpha^f = 1, most particles of a scene): pow(1, y) is
    // exactly 1 (C99 F.9.4.4), so the call is skipped with the same result
    const scalar voidage = alphaF == 1 ? scalar(1) : pow(alphaF, -3.65);

    return KfromCdRe
    (
        alphaS,
        SchillerNaumann::CdRe(alphaF*Re(magUr))*voidage*alphaF
    );
}

// ************************************************************************* //
