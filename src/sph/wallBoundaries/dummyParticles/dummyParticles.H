/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::wallBoundaries::dummyParticles

Description
    Fixed dummy wall particles after Adami, Hu & Adams (2012): several
    layers of wall particles whose pressure is extrapolated from the fluid,
        P_w = (sum_f P_f W_wf + g . sum_f rho_f r_wf W_wf) / sum_f W_wf
    (walls at rest), clipped at zero so that walls never pull on the fluid,
    density from the inverted equation of state, and, for noSlip, the
    mirrored velocity u_w = -sum_f u_f W_wf / sum_f W_wf in the viscous
    term.  freeSlip drops the wall's viscous term (the tangential stress of
    a free-slip wall is zero).  A fluid particle closer than
    contactDistance (default 0.9 dp) to a wall particle sees the wall's
    pressure raised by the contact pressure rho0 c0^2 (1 - r/r_c): the
    extrapolated pressure alone does not stop a thin sheet at zero or
    negative pressure from reaching the wall line.

Usage
    \verbatim
    wallBoundary    { type dummyParticles; slip noSlip; contactDistance 0.9; }
    \endverbatim

SourceFiles
    dummyParticles.C

\*---------------------------------------------------------------------------*/

#ifndef sph_wallBoundaries_dummyParticles_H
#define sph_wallBoundaries_dummyParticles_H

#include "wallBoundary.H"

namespace Foam
{
namespace SPH
{
namespace wallBoundaries
{

class dummyParticles
:
    public wallBoundary
{
public:

    //- Runtime type information
    TypeName("dummyParticles");

    // Constructors

        explicit dummyParticles(const dictionary& dict);

    //- Destructor
    virtual ~dummyParticles() = default;

    // Member Functions

        virtual void correct(sphCloud& cloud) const;
};

} // End namespace wallBoundaries
} // End namespace SPH
} // End namespace Foam

#endif
