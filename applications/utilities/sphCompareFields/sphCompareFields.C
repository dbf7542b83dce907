/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Application
    sphCompareFields

Group
    grpPostProcessingUtilities

Description
    Compares the volFields of a case with those of a reference case on the
    same mesh, at the times present in both, and writes the norms of the
    difference to <case>/postProcessing/sphCompareFields/compare.csv.

    For each selected time of the case (OpenFOAM's time selection: -time,
    -latestTime, -noZero, ...), the reference time closest to it within
    -timeTolerance is used; times without a match are skipped (and listed).
    For each field (volScalarField or volVectorField; a vector difference
    is taken by its magnitude), with d_c = |a_c - b_c| on cell c of volume
    V_c and V = sum V_c:

        L1   = sum d_c V_c / V
        L2   = sqrt(sum d_c^2 V_c / V)
        Linf = max d_c

    and the same norms of the reference field b (refL1, refL2, refLinf), so
    that relative errors are L1/refL1 etc.  Only the internal fields are
    read (from the files, so that boundary condition types of the other
    solver's libraries are not needed).  The meshes must have the same
    number of cells (FatalError otherwise); cells are matched by index.

    CSV columns: time, referenceTime, field, L1, L2, Linf, refL1, refL2,
    refLinf.

Usage
    \verbatim
    sphCompareFields -case A -reference B -fields '(alpha.sediment U.water)'
        [-time 0.5:2] [-latestTime] [-noZero] [-timeTolerance 1e-6]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "timeSelector.H"
#include "Time.H"
#include "fvMesh.H"
#include "volFields.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Class name of the field file name at timeName of mesh (empty: no file)
word fieldClass(const fvMesh& mesh, const word& timeName, const word& name)
{
    IOobject io(name, timeName, mesh, IOobject::MUST_READ, IOobject::NO_WRITE, false);
    if (!io.typeHeaderOk<regIOobject>(false))
    {
        return word::null;
    }
    return io.headerClassName();
}


//- The internal field of a volField file, read from its dictionary only
//  (the boundary condition types need not be known here)
template<class Type>
tmp<Field<Type>> readInternalField
(
    const fvMesh& mesh,
    const word& timeName,
    const word& name
)
{
    IOobject io(name, timeName, mesh, IOobject::MUST_READ, IOobject::NO_WRITE, false);
    IFstream is(io.objectPath());
    if (!is.good() || !io.readHeader(is))
    {
        FatalErrorInFunction
            << "Cannot read " << io.objectPath() << exit(FatalError);
    }
    const dictionary dict(is);
    return tmp<Field<Type>>::New("internalField", dict, mesh.nCells());
}


//- |a - b| per cell
tmp<scalarField> difference(const scalarField& a, const scalarField& b)
{
    return mag(a - b);
}

tmp<scalarField> difference(const vectorField& a, const vectorField& b)
{
    return mag(a - b);
}


//- L1, L2, Linf of d >= 0 weighted by the cell volumes
FixedList<scalar, 3> norms(const scalarField& d, const scalarField& V)
{
    const scalar totalV = gSum(V);
    return FixedList<scalar, 3>
    ({
        gSum(d*V)/totalV,
        Foam::sqrt(gSum(sqr(d)*V)/totalV),
        gMax(d)
    });
}


//- Norms of the difference and of the reference field name
template<class Type>
FixedList<scalar, 6> compareField
(
    const fvMesh& mesh,
    const word& timeName,
    const fvMesh& refMesh,
    const word& refTimeName,
    const word& name
)
{
    const tmp<Field<Type>> a(readInternalField<Type>(mesh, timeName, name));
    const tmp<Field<Type>> b(readInternalField<Type>(refMesh, refTimeName, name));

    const FixedList<scalar, 3> diff(norms(difference(a(), b()), mesh.V()));
    const FixedList<scalar, 3> ref(norms(mag(b()), mesh.V()));
    return FixedList<scalar, 6>({diff[0], diff[1], diff[2], ref[0], ref[1], ref[2]});
}


//- Index of the time of times closest to t within tol, or -1
label matchingTime(const instantList& times, const scalar t, const scalar tol)
{
    label best = -1;
    scalar bestDiff = GREAT;
    forAll(times, i)
    {
        if (times[i].name() == "constant") continue;
        const scalar diff = mag(times[i].value() - t);
        if (diff <= tol && diff < bestDiff)
        {
            best = i;
            bestDiff = diff;
        }
    }
    return best;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Compare the volFields of a case with a reference case on the same"
        " mesh at matching times: L1, L2, Linf of the difference (volume-"
        "weighted) to postProcessing/sphCompareFields/compare.csv"
    );
    timeSelector::addOptions(false, false);
    argList::addOption
    (
        "reference", "dir", "The reference case (same mesh)"
    );
    argList::addOption
    (
        "fields", "wordList", "The fields to compare, e.g. '(alpha.sediment U.water)'"
    );
    argList::addOption
    (
        "timeTolerance", "scalar",
        "Largest difference of matching times (default 1e-6)"
    );

    #include "setRootCase.H"

    if (!args.found("reference") || !args.found("fields"))
    {
        FatalErrorInFunction
            << "Both -reference <case> and -fields '(names)' are required"
            << exit(FatalError);
    }
    const wordList fieldNames(args.getList<word>("fields"));
    const scalar timeTol = args.getOrDefault<scalar>("timeTolerance", 1e-6);
    fileName refCase(args.get<fileName>("reference"));
    refCase.toAbsolute();
    if (!isDir(refCase/"system"))
    {
        FatalErrorInFunction
            << "Reference case " << refCase << " has no system folder"
            << exit(FatalError);
    }

    #include "createTime.H"
    instantList times = timeSelector::select0(runTime, args);
    fvMesh mesh
    (
        IOobject
        (
            fvMesh::defaultRegion,
            runTime.timeName(),
            runTime,
            IOobject::MUST_READ
        )
    );

    Time refTime(Time::controlDictName, refCase.path(), fileName(refCase.name()));
    const instantList refTimes(refTime.times());
    fvMesh refMesh
    (
        IOobject
        (
            fvMesh::defaultRegion,
            refTime.timeName(),
            refTime,
            IOobject::MUST_READ
        )
    );

    if (mesh.nCells() != refMesh.nCells())
    {
        FatalErrorInFunction
            << "The meshes differ: " << runTime.path() << " has "
            << mesh.nCells() << " cells, the reference " << refCase << " has "
            << refMesh.nCells() << exit(FatalError);
    }
    const scalar volumeDiff =
        mag(gSum(mesh.V()) - gSum(refMesh.V()))/gSum(refMesh.V());
    if (volumeDiff > 1e-6)
    {
        WarningInFunction
            << "The meshes have the same number of cells but their volumes"
            << " differ by " << 100*volumeDiff << " %" << endl;
    }

    const fileName outDir(runTime.path()/"postProcessing"/"sphCompareFields");
    mkDir(outDir);
    OFstream csv(outDir/"compare.csv");
    csv.precision(10);
    csv << "time,referenceTime,field,L1,L2,Linf,refL1,refL2,refLinf" << nl;

    Info<< "Reference case " << refCase << nl
        << "Fields " << fieldNames << nl << endl;

    wordList unmatched;
    label nRows = 0;
    for (const instant& t : times)
    {
        const label refi = matchingTime(refTimes, t.value(), timeTol);
        if (refi < 0)
        {
            unmatched.append(t.name());
            continue;
        }
        const word refName(refTimes[refi].name());

        Info<< "Time = " << t.name() << " (reference " << refName << ")" << nl;
        for (const word& name : fieldNames)
        {
            const word cls(fieldClass(mesh, t.name(), name));
            const word refCls(fieldClass(refMesh, refName, name));
            if (cls.empty() || refCls.empty())
            {
                Info<< "    " << name << ": not in "
                    << (cls.empty() ? "the case" : "the reference")
                    << ", skipped" << nl;
                continue;
            }
            if (cls != refCls)
            {
                FatalErrorInFunction
                    << "Field " << name << " at " << t.name() << " is a "
                    << cls << " in the case, a " << refCls
                    << " in the reference" << exit(FatalError);
            }

            FixedList<scalar, 6> n;
            if (cls == volScalarField::typeName)
            {
                n = compareField<scalar>(mesh, t.name(), refMesh, refName, name);
            }
            else if (cls == volVectorField::typeName)
            {
                n = compareField<vector>(mesh, t.name(), refMesh, refName, name);
            }
            else
            {
                Info<< "    " << name << ": " << cls
                    << " not compared (volScalarField, volVectorField only)"
                    << nl;
                continue;
            }

            Info<< "    " << name << ": L1 " << n[0] << ", L2 " << n[1]
                << ", Linf " << n[2] << " (reference L1 " << n[3] << ")"
                << nl;
            csv << t.name() << ',' << refName << ',' << name;
            for (const scalar value : n)
            {
                csv << ',' << value;
            }
            csv << nl;
            ++nRows;
        }
    }

    if (unmatched.size())
    {
        Info<< nl << "Times without a reference time within " << timeTol
            << ": " << unmatched << nl;
    }
    Info<< nl << "Wrote " << nRows << " rows to "
        << (outDir/"compare.csv").relative(runTime.path()).c_str() << nl
        << nl << "End" << nl << endl;

    return 0;
}

// ************************************************************************* //
