/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    Helper of the parallel particle exchanges (halo, migration, output):
    read the lists one processor sent for each of nFields per-particle
    fields, and append each to that field's received values.

\*---------------------------------------------------------------------------*/

#ifndef sph_sphPstreamLists_H
#define sph_sphPstreamLists_H

#include "Istream.H"
#include "DynamicList.H"

namespace Foam
{
namespace SPH
{

//- Read nFields lists from is, appending list k to received[k]
template<class Type>
inline void appendReceivedLists
(
    Istream& is,
    const label nFields,
    List<DynamicList<Type>>& received
)
{
    received.setSize(nFields);
    forAll(received, k)
    {
        List<Type> values(is);
        received[k].append(values);
    }
}

} // End namespace SPH
} // End namespace Foam

#endif
