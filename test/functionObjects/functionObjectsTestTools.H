/*---------------------------------------------------------------------------*\
  sphSedimentFoam tests
-------------------------------------------------------------------------------
Description
    Helpers of the function-object tests: set an initial field cell by cell
    (what setFields does, with any shape), build a function object from
    dictionary text through OpenFOAM's functionObject table, and read the
    numeric rows of a postProcessing .dat file.

\*---------------------------------------------------------------------------*/

#ifndef functionObjectsTestTools_H
#define functionObjectsTestTools_H

#include "testCase.H"
#include "functionObject.H"
#include <functional>
#include <string>
#include <vector>

namespace Foam
{
namespace SPHtest
{

//- Set the internal field of the start time's volScalarField fieldName to
//  value(cell centre) and write it back (before makeCloud)
void setCellField
(
    testCase& tc,
    const word& fieldName,
    const std::function<scalar(const point&)>& value
);

//- The dictionary of function object name parsed from text, named as it
//  would be read from the case's system/controlDict
dictionary functionDict(testCase& tc, const word& name, const std::string& text);

//- A function object selected from OpenFOAM's functionObject table
autoPtr<functionObject> makeFunctionObject
(
    testCase& tc,
    const word& name,
    const std::string& text
);

//- The rows of numbers of a .dat file (comment lines '#' skipped; "nan"
//  reads as NaN)
std::vector<std::vector<double>> readRows(const fileName& file);

//- Thickness of the mesh in its empty directions (1 in 3D)
scalar emptyThickness(const fvMesh& mesh);

} // End namespace SPHtest
} // End namespace Foam

#endif
