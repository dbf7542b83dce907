/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphMeshFields.H"
#include "sphCloud.H"
#include "mixtureCloud.H"
#include "sphFunctionObjectTools.H"
#include "zeroGradientFvPatchFields.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphMeshFields, 0);
    addToRunTimeSelectionTable(functionObject, sphMeshFields, dictionary);
}
}


const Foam::Enum
<
    Foam::functionObjects::sphMeshFields::projectionType
>
Foam::functionObjects::sphMeshFields::projectionNames
({
    { projectionType::binning, "binning" },
    { projectionType::kernel, "kernel" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::sphMeshFields::writeFileHeader(Ostream& os)
{
    writeHeader(os, "SPH particles projected on the mesh cells (volumes [m^3])");
    writeCommented(os, "Time");
    for
    (
        const char* column
      : {
            "particleSediment", "fieldSediment", "clippedSediment",
            "particleWater", "fieldWater", "clippedWater", "outside"
        }
    )
    {
        writeTabbed(os, column);
    }
    os  << endl;
}


template<class Type>
Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>&
Foam::functionObjects::sphMeshFields::meshField
(
    const word& fieldName,
    const dimensionSet& dims
)
{
    typedef GeometricField<Type, fvPatchField, volMesh> FieldType;

    FieldType* ptr = mesh_.getObjectPtr<FieldType>(fieldName);
    if (!ptr)
    {
        if (mesh_.foundObject<regIOobject>(fieldName))
        {
            FatalErrorInFunction
                << "The mesh registry holds an object " << fieldName
                << " that is not a " << FieldType::typeName
                << exit(FatalError);
        }

        // zeroGradient on the ordinary patches; constraint patches (empty,
        // symmetry, ...) get their own type
        ptr = new FieldType
        (
            IOobject
            (
                fieldName,
                time_.timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                true
            ),
            mesh_,
            dimensioned<Type>(dims, Zero),
            zeroGradientFvPatchField<Type>::typeName
        );
        mesh_.objectRegistry::store(ptr);
    }
    return *ptr;
}


Foam::scalar Foam::functionObjects::sphMeshFields::cellSize
(
    const SPH::sphCloud& cloud,
    const scalar thickness
) const
{
    const scalar meanCellV = gSum(mesh_.V())/max(mesh_.nCells(), 1);
    return pow(meanCellV/thickness, 1.0/cloud.nDim());
}


void Foam::functionObjects::sphMeshFields::checkCellSize
(
    const SPH::sphCloud& cloud,
    const scalar thickness
)
{
    if (cellSizeChecked_ || projection_ != projectionType::binning)
    {
        return;
    }
    cellSizeChecked_ = true;

    const scalar particleV = pow(cloud.dp(), cloud.nDim())*thickness;
    const scalar meanCellV = gSum(mesh_.V())/max(mesh_.nCells(), 1);
    if (meanCellV < 2*particleV)
    {
        WarningInFunction
            << "The mean cell volume " << meanCellV << " holds only "
            << meanCellV/particleV << " particle volumes dp^"
            << cloud.nDim() << (cloud.nDim() < 3 ? " x thickness" : "")
            << " = " << particleV << ":" << nl
            << "    the cell binning of " << name()
            << " is noisy and may clip alpha; cells of a few dp are best,"
            << " or projection kernel" << endl;
    }
}


Foam::scalar Foam::functionObjects::sphMeshFields::kernelWeights
(
    const SPH::kernel& W,
    const point& x,
    const scalar hp,
    DynamicList<label>& cells,
    DynamicList<scalar>& weights
)
{
    cells.clear();
    weights.clear();

    if (!centreTree_.valid())
    {
        treeBoundBox bb(mesh_.bounds());
        bb.inflate(1e-4);
        centreTree_.reset
        (
            new indexedOctree<treeDataPoint>
            (
                treeDataPoint(mesh_.cellCentres()),
                bb, 8, 10, 3.0
            )
        );
    }

    // Distances in the solved directions only: in a 2D mesh the cell
    // centres lie on the mid-plane, the particle may not
    const Vector<label>& solD = mesh_.solutionD();
    point centre(x);
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] < 0) centre[d] = mesh_.bounds().centre()[d];
    }

    const scalar radius = W.qMax()*hp;

    // The particle and its mirror images across the sides of the
    // mesh's bounding box within the support: the part of the kernel
    // beyond a side is folded back inside, so that particles filling a
    // box fill its cells uniformly up to the walls
    const boundBox& bb = mesh_.bounds();
    DynamicList<point> images(8);
    images.append(centre);
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] < 0) continue;
        const label nImages = images.size();
        for (const scalar side : {bb.min()[d], bb.max()[d]})
        {
            if (mag(centre[d] - side) >= radius) continue;
            for (label k = 0; k < nImages; ++k)
            {
                point image(images[k]);
                image[d] = 2*side - image[d];
                images.append(image);
            }
        }
    }

    // Every cell an image reaches is within the support of the
    // particle itself (an image is farther from the inside)
    const labelList near(centreTree_->findSphere(centre, sqr(radius)));
    const vectorField& C = mesh_.cellCentres();
    const scalarField& V = mesh_.V();

    scalar sum = 0;
    for (const label celli : near)
    {
        point c(C[celli]);
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solD[d] < 0) c[d] = centre[d];
        }
        scalar w = 0;
        for (const point& image : images)
        {
            w += W.w(mag(c - image)/hp);
        }
        w *= V[celli];
        if (w > 0)
        {
            cells.append(celli);
            weights.append(w);
            sum += w;
        }
    }
    return sum;
}


Foam::functionObjects::sphMeshFields::cellSums::cellSums(const label nCells)
:
    sedVol(nCells, 0),
    watVol(nCells, 0),
    totVol(nCells, 0),
    count(nCells, 0),
    pSum(nCells, 0),
    sedMom(nCells, Zero),
    watMom(nCells, Zero)
{}


void Foam::functionObjects::sphMeshFields::cellSums::add
(
    const label celli,
    const scalar w,
    const scalar dV,
    const scalar a,
    const vector& u,
    const vector& us,
    const scalar p
)
{
    sedVol[celli] += w*a*dV;
    watVol[celli] += w*(1 - a)*dV;
    totVol[celli] += w*dV;
    count[celli] += w;
    watMom[celli] += (w*(1 - a)*dV)*u;
    pSum[celli] += w*dV*p;
    sedMom[celli] += (w*a*dV)*us;
}


void Foam::functionObjects::sphMeshFields::particleWeights
(
    const SPH::sphCloud& cloud,
    const label i,
    const scalar hp,
    DynamicList<label>& cells,
    DynamicList<scalar>& weights
)
{
    cells.clear();
    weights.clear();

    const point& x = cloud.x()[i];
    const label own = mesh_.findCell(x);
    if (own < 0)
    {
        return;
    }

    if (projection_ == projectionType::kernel)
    {
        const scalar sum = kernelWeights(cloud.kern(), x, hp, cells, weights);
        if (sum > 0)
        {
            for (scalar& w : weights)
            {
                w /= sum;
            }
            return;
        }
        cells.clear();
        weights.clear();
    }

    // Binning, or no cell centre within the kernel's support
    cells.append(own);
    weights.append(1);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphMeshFields::sphMeshFields
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    cloudName_("sphCloud"),
    projection_(projectionType::binning),
    givenSmoothingLength_(0),
    cellSizeChecked_(false),
    centreTree_()
{
    read(dict);
    writeFileHeader(file());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphMeshFields::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    cloudName_ = dict.getOrDefault<word>("cloud", "sphCloud");
    const word projection(dict.getOrDefault<word>("projection", "binning"));
    if (!projectionNames.found(projection))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown projection " << projection << " (entry 'projection'"
            << " in dictionary " << dict.name() << ")" << nl
            << "    Valid projections: " << projectionNames.sortedToc()
            << exit(FatalIOError);
    }
    projection_ = projectionNames[projection];

    givenSmoothingLength_ = 0;
    if
    (
        dict.readIfPresent("smoothingLength", givenSmoothingLength_)
     && !(givenSmoothingLength_ > 0)
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'smoothingLength' " << givenSmoothingLength_
            << " in dictionary " << dict.name() << " must be > 0"
            << exit(FatalIOError);
    }
    cellSizeChecked_ = false;

    return true;
}


bool Foam::functionObjects::sphMeshFields::execute()
{
    return true;
}


bool Foam::functionObjects::sphMeshFields::write()
{
    if (!time_.writeTime())
    {
        return true;
    }

    const SPH::sphCloud& cloud = sphTools::lookupCloud(mesh_, cloudName_);

    // Phases: a mixture cloud names them; a single-phase cloud is water
    const auto* mixture = dynamic_cast<const SPH::mixtureCloud*>(&cloud);
    const bool withSediment = mixture && mixture->hasSediment();
    const word waterName(mixture ? mixture->water().name() : word("water"));
    const word sedimentName(withSediment ? mixture->sediment().name() : word());

    const scalar thickness = sphTools::emptyThickness(mesh_);
    const scalarField& V = mesh_.V();
    const label nCells = mesh_.nCells();
    checkCellSize(cloud, thickness);

    const scalar hp =
        givenSmoothingLength_ > 0
      ? givenSmoothingLength_
      : max(cloud.h(), cellSize(cloud, thickness));

    // Weighted sums over the particles given to each cell
    cellSums sums(nCells);
    if (Pstream::parRun())
    {
        parallelSums(cloud, thickness, hp, sums);
    }
    else
    {
        DynamicList<label> cells;
        DynamicList<scalar> weights;
        for (label i = 0; i < cloud.nFluid(); ++i)
        {
            const scalar dV = cloud.particleVolume(i)*thickness;
            const scalar a = withSediment ? mixture->alphaS()[i] : 0;
            sums.particleSediment += a*dV;
            sums.particleWater += (1 - a)*dV;

            particleWeights(cloud, i, hp, cells, weights);
            if (cells.empty())
            {
                ++sums.nOutside;
                continue;
            }
            const vector us(withSediment ? mixture->Us()[i] : Zero);
            forAll(cells, k)
            {
                sums.add
                (
                    cells[k], weights[k], dV, a, cloud.u()[i], us,
                    cloud.p()[i]
                );
            }
        }
    }
    const scalarField& sedVol = sums.sedVol;
    const scalarField& watVol = sums.watVol;
    const scalarField& totVol = sums.totVol;
    const scalarField& count = sums.count;
    const vectorField& sedMom = sums.sedMom;
    const vectorField& watMom = sums.watMom;
    const scalarField& pSum = sums.pSum;

    volScalarField& alphaW = meshField<scalar>("alpha." + waterName, dimless);
    volVectorField& UW = meshField<vector>("U." + waterName, dimVelocity);
    volScalarField& p = meshField<scalar>("p", dimPressure);
    volScalarField& n = meshField<scalar>("sphParticleCount", dimless);

    scalarField alphaS(nCells, 0);
    scalar clippedSediment = 0, clippedWater = 0;
    scalar fieldSediment = 0, fieldWater = 0;
    label nOccupied = 0;
    forAll(V, celli)
    {
        alphaS[celli] = sedVol[celli]/V[celli];
        if (alphaS[celli] > 1)
        {
            clippedSediment += sedVol[celli] - V[celli];
            alphaS[celli] = 1;
        }
        alphaW[celli] = watVol[celli]/V[celli];
        if (alphaW[celli] > 1 - alphaS[celli])
        {
            alphaW[celli] = 1 - alphaS[celli];
            clippedWater += watVol[celli] - alphaW[celli]*V[celli];
        }
        fieldSediment += alphaS[celli]*V[celli];
        fieldWater += alphaW[celli]*V[celli];

        UW[celli] = watVol[celli] > 0 ? watMom[celli]/watVol[celli] : Zero;
        p[celli] = totVol[celli] > 0 ? pSum[celli]/totVol[celli] : 0;
        n[celli] = count[celli];
        if (count[celli] > 0) ++nOccupied;
    }

    // Parallel: the totals over every processor's cells and particles
    label nOutside = sums.nOutside;
    scalar particleSediment = sums.particleSediment;
    scalar particleWater = sums.particleWater;
    for
    (
        scalar* v
      : {
            &particleSediment, &particleWater, &fieldSediment, &fieldWater,
            &clippedSediment, &clippedWater
        }
    )
    {
        reduce(*v, sumOp<scalar>());
    }
    reduce(nOutside, sumOp<label>());
    reduce(nOccupied, sumOp<label>());

    wordList written;
    if (withSediment)
    {
        volScalarField& alphaSed =
            meshField<scalar>("alpha." + sedimentName, dimless);
        volVectorField& USed =
            meshField<vector>("U." + sedimentName, dimVelocity);
        alphaSed.primitiveFieldRef() = alphaS;
        forAll(V, celli)
        {
            USed[celli] =
                sedVol[celli] > 0 ? sedMom[celli]/sedVol[celli] : Zero;
        }
        alphaSed.correctBoundaryConditions();
        USed.correctBoundaryConditions();
        alphaSed.write();
        USed.write();
        written.append(alphaSed.name());
        written.append(USed.name());
    }
    for (volScalarField* fld : {&alphaW, &n})
    {
        fld->correctBoundaryConditions();
        fld->write();
        written.append(fld->name());
    }
    UW.correctBoundaryConditions();
    p.correctBoundaryConditions();
    UW.write();
    p.write();
    written.append(UW.name());
    written.append(p.name());

    Log << type() << ' ' << name() << " write (" << projectionNames[projection_];
    if (projection_ == projectionType::kernel)
    {
        Log << ", smoothing length " << hp;
    }
    Log << "):";
    for (const word& fieldName : written)
    {
        Log << ' ' << fieldName;
    }
    Log << nl
        << "    particles " << cloud.nFluidGlobal() << " (outside every cell "
        << nOutside << "), cells with particles " << nOccupied << nl;
    if (withSediment)
    {
        Log << "    sediment volume: particles " << particleSediment
            << ", field " << fieldSediment << ", clipped " << clippedSediment
            << nl;
    }
    Log << "    water volume: particles " << particleWater << ", field "
        << fieldWater << ", clipped " << clippedWater << endl;

    writeCurrentTime(file());
    file()
        << tab << particleSediment << tab << fieldSediment
        << tab << clippedSediment
        << tab << particleWater << tab << fieldWater << tab << clippedWater
        << tab << nOutside << endl;

    return true;
}

// ************************************************************************* //
