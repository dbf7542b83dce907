#include "functionObjectsTestTools.H"
#include "volFields.H"
#include "IStringStream.H"
#include "catch.hpp"
#include <fstream>
#include <sstream>

void Foam::SPHtest::setCellField
(
    testCase& tc,
    const word& fieldName,
    const std::function<scalar(const point&)>& value
)
{
    const fvMesh& mesh = tc.mesh();
    volScalarField field
    (
        IOobject
        (
            fieldName,
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh
    );
    forAll(field, celli)
    {
        field[celli] = value(mesh.C()[celli]);
    }
    field.write();
}


Foam::dictionary Foam::SPHtest::functionDict
(
    testCase& tc,
    const word& name,
    const std::string& text
)
{
    IStringStream is(text);
    dictionary dict(is);
    dict.name() = tc.runTime().controlDict().name()/"functions"/name;
    return dict;
}


Foam::autoPtr<Foam::functionObject> Foam::SPHtest::makeFunctionObject
(
    testCase& tc,
    const word& name,
    const std::string& text
)
{
    return functionObject::New(name, tc.runTime(), functionDict(tc, name, text));
}


std::vector<std::vector<double>> Foam::SPHtest::readRows(const fileName& file)
{
    std::ifstream is(file.c_str());
    INFO("reading " << file);
    REQUIRE(is.good());

    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(is, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::vector<double> row;
        std::string token;
        while (ls >> token)
        {
            row.push_back(std::stod(token));
        }
        rows.push_back(row);
    }
    return rows;
}


Foam::scalar Foam::SPHtest::emptyThickness(const fvMesh& mesh)
{
    scalar t = 1;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (mesh.solutionD()[d] < 0) t *= mesh.bounds().span()[d];
    }
    return t;
}
