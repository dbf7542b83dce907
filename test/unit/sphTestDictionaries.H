/*---------------------------------------------------------------------------*\
Description
    Dictionaries the unit tests build: the sph dictionary with one model
    entry, as a case's constant/sphProperties would hold it.
\*---------------------------------------------------------------------------*/

#ifndef sphTestDictionaries_H
#define sphTestDictionaries_H

#include "dictionary.H"

namespace Foam
{
namespace SPHtest
{

//- The sph dictionary with one model entry  keyword { type name; coeffs }
inline dictionary modelEntry
(
    const word& keyword,
    const word& name,
    const dictionary& coeffs = dictionary()
)
{
    dictionary sphDict;
    sphDict.name() = "constant/sphProperties";
    dictionary sub(coeffs);
    sub.add("type", name);
    sphDict.add(keyword, sub);
    return sphDict;
}

} // End namespace SPHtest
} // End namespace Foam

#endif
