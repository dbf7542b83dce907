/*---------------------------------------------------------------------------*\
  sphSedimentFoam tests
-------------------------------------------------------------------------------
Description
    The one way every test folder checks bad input: run a piece of code,
    catch the FatalIOError it raises (catchMain turns OpenFOAM's fatal
    errors into exceptions) and check what the message names.  Any other
    exception propagates and fails the test case.

\*---------------------------------------------------------------------------*/

#ifndef sphTestErrors_H
#define sphTestErrors_H

#include "catch.hpp"
#include "error.H"
#include "wordList.H"
#include <string>

namespace Foam
{
namespace SPHtest
{

//- Message and file of the FatalIOError that f raises ("" if none)
template<class F>
std::string ioErrorOf(const F& f)
{
    try
    {
        f();
    }
    catch (const Foam::IOerror& e)
    {
        return e.message() + " @" + e.ioFileName();
    }
    return "";
}



//- Message of the fatal error (FatalError or FatalIOError) that f raises
//  ("" if none)
template<class F>
std::string errorOf(const F& f)
{
    try
    {
        f();
    }
    catch (const Foam::error& e)
    {
        return e.message();
    }
    return "";
}

//- msg is a FatalIOError about constant/sphProperties naming every word
inline void checkNames(const std::string& msg, const wordList& words)
{
    INFO(msg);
    REQUIRE_FALSE(msg.empty());
    CHECK(msg.find("sphProperties") != std::string::npos);
    for (const word& w : words)
    {
        CHECK(msg.find(w) != std::string::npos);
    }
}

} // End namespace SPHtest
} // End namespace Foam

#endif
