/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphBedProfile.H"
#include "sphCloud.H"
#include "mixtureCloud.H"
#include "sphFunctionObjectTools.H"
#include "addToRunTimeSelectionTable.H"
#include "PstreamCombineReduceOps.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphBedProfile, 0);
    addToRunTimeSelectionTable(functionObject, sphBedProfile, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::sphBedProfile::writeFileHeader(Ostream& os)
{
    writeHeader
    (
        os,
        "SPH sediment bed: particles with " + fieldName_ + " >= "
      + Foam::name(threshold_) + ", bins of " + Foam::name(binWidth_)
      + " along " + Foam::name(direction_) + ", height along "
      + Foam::name(heightDirection_) + " above base " + Foam::name(base_)
    );
    writeHeader(os, "areas [m^2] in the (direction, height) plane, volumes [m^3]");
    writeCommented(os, "Time");
    for
    (
        const char* column
      : {
            "crest", "crestPosition", "bedArea", "bedVolume", "bedSediment",
            "bedParticles", "suspendedSediment"
        }
    )
    {
        writeTabbed(os, column);
    }
    os  << endl;
}


Foam::tmp<Foam::pointField>
Foam::functionObjects::sphBedProfile::regionCorners() const
{
    boundBox region(mesh_.bounds());
    if (useBox_ && !region.intersect(box_))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'box' in dictionary " << dict_.name()
            << " does not overlap the mesh's bounding box " << mesh_.bounds()
            << exit(FatalIOError);
    }
    return region.points();
}


void Foam::functionObjects::sphBedProfile::setCloudDefaults
(
    const SPH::sphCloud& cloud
)
{
    const SPH::mixtureCloud* mixture = sphTools::sedimentCloud(cloud);

    // Height: -g unless given
    heightDirection_ = givenHeightDirection_;
    if (mag(heightDirection_) < VSMALL)
    {
        if (mag(cloud.g()) < VSMALL)
        {
            FatalIOErrorInFunction(dict_)
                << "Gravity is zero: give the entry 'heightDirection' in"
                << " dictionary " << dict_.name() << exit(FatalIOError);
        }
        heightDirection_ = vector(Zero) - cloud.g();   // no -0 components
    }
    heightDirection_ /= mag(heightDirection_);

    // Along the bed: the given direction without its height component
    direction_ =
        givenDirection_ - (givenDirection_ & heightDirection_)*heightDirection_;
    if (mag(direction_) < 1e-6*mag(givenDirection_))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'direction' " << givenDirection_ << " in dictionary "
            << dict_.name() << " is along the height direction "
            << heightDirection_ << ": it must have a horizontal component"
            << exit(FatalIOError);
    }
    direction_ /= mag(direction_);

    binWidth_ = givenBinWidth_ > 0 ? givenBinWidth_ : 2*cloud.dp();

    fieldName_ = givenFieldName_;
    if (fieldName_.empty())
    {
        fieldName_ =
            mixture ? mixture->sediment().fieldName("alpha") : word("alpha.sediment");
    }
    threshold_ = givenThreshold_;
    if (threshold_ < 0)
    {
        if (!mixture)
        {
            FatalIOErrorInFunction(dict_)
                << "The cloud " << cloud.name() << " has no sediment phase:"
                << " the default threshold 0.5 alphaMax does not exist;"
                << " give the entries 'field' and 'threshold' in dictionary "
                << dict_.name() << exit(FatalIOError);
        }
        threshold_ = 0.5*mixture->sediment().alphaMax();
    }

    // Bins and base from the region sampled
    const tmp<pointField> corners(regionCorners());
    const scalarField s(corners() & direction_);
    const scalarField z(corners() & heightDirection_);
    sMin_ = min(s);
    sMax_ = max(s);
    base_ = baseGiven_ ? givenBase_ : min(z);
}


Foam::label Foam::functionObjects::sphBedProfile::nBins() const
{
    // A last bin narrower than 1e-6 binWidth is round-off, not a bin
    return max(1, label(std::ceil((sMax_ - sMin_)/binWidth_ - 1e-6)));
}


void Foam::functionObjects::sphBedProfile::writeProfile
(
    const scalarField& h,
    const labelList& count
) const
{
    autoPtr<OFstream> osPtr = createFile("bedProfile", time_.value());
    if (!osPtr.valid())
    {
        return;
    }
    OFstream& os = osPtr();

    writeHeader
    (
        os,
        "SPH sediment bed profile at time " + time_.timeName()
      + ": bed = particles with " + fieldName_ + " >= "
      + Foam::name(threshold_)
    );
    writeHeader
    (
        os,
        "s = " + Foam::name(direction_) + ".x (bin centre), h along "
      + Foam::name(heightDirection_) + " (nan: no bed particle), base "
      + Foam::name(base_)
    );
    writeCommented(os, "s");
    writeTabbed(os, "h");
    writeTabbed(os, "thickness");
    writeTabbed(os, "particles");
    os  << endl;

    forAll(h, bini)
    {
        os  << sMin_ + (bini + 0.5)*binWidth_ << tab;
        if (count[bini])
        {
            os  << h[bini] << tab << h[bini] - base_;
        }
        else
        {
            os  << "nan" << tab << 0;
        }
        os  << tab << count[bini] << nl;
    }
    os.flush();

    Log << type() << ' ' << name() << " write: "
        << os.name().relative(time_.path()).c_str() << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphBedProfile::sphBedProfile
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    cloudName_("sphCloud"),
    givenDirection_(1, 0, 0),
    givenHeightDirection_(Zero),
    givenBinWidth_(0),
    givenFieldName_(),
    givenThreshold_(-1),
    box_(),
    useBox_(false),
    givenBase_(0),
    baseGiven_(false),
    direction_(1, 0, 0),
    heightDirection_(0, 1, 0),
    binWidth_(0),
    fieldName_(),
    threshold_(0),
    base_(0),
    sMin_(0),
    sMax_(0),
    dict_()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphBedProfile::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    dict_ = dict;

    cloudName_ = dict.getOrDefault<word>("cloud", "sphCloud");

    givenDirection_ = dict.get<vector>("direction");
    if (mag(givenDirection_) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'direction' in dictionary " << dict.name()
            << " is the zero vector" << exit(FatalIOError);
    }

    givenHeightDirection_ = Zero;
    if (dict.readIfPresent("heightDirection", givenHeightDirection_))
    {
        if (mag(givenHeightDirection_) < VSMALL)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'heightDirection' in dictionary " << dict.name()
                << " is the zero vector" << exit(FatalIOError);
        }
    }

    givenBinWidth_ = 0;
    if (dict.readIfPresent("binWidth", givenBinWidth_) && givenBinWidth_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'binWidth' " << givenBinWidth_ << " in dictionary "
            << dict.name() << " must be > 0" << exit(FatalIOError);
    }

    givenFieldName_ = dict.getOrDefault<word>("field", word::null);
    givenThreshold_ = -1;
    if
    (
        dict.readIfPresent("threshold", givenThreshold_)
     && !(givenThreshold_ >= 0)
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'threshold' " << givenThreshold_ << " in dictionary "
            << dict.name() << " must be >= 0" << exit(FatalIOError);
    }

    useBox_ = dict.found("box");
    if (useBox_)
    {
        box_ = boundBox(dict.lookup("box"));
    }
    baseGiven_ = dict.readIfPresent("base", givenBase_);

    writtenHeader_ = false;

    return true;
}


bool Foam::functionObjects::sphBedProfile::execute()
{
    return true;
}


bool Foam::functionObjects::sphBedProfile::write()
{
    const SPH::sphCloud& cloud = sphTools::lookupCloud(mesh_, cloudName_);
    setCloudDefaults(cloud);

    const tmp<scalarField> tvalues
    (
        sphTools::particleField(cloud, fieldName_, dict_, "field")
    );
    const scalarField& values = tvalues();
    const SPH::mixtureCloud* mixture = sphTools::sedimentCloud(cloud);
    const scalar thickness = sphTools::emptyThickness(mesh_);
    const scalar halfDp = 0.5*cloud.dp();

    const label n = nBins();
    scalarField h(n, -GREAT);
    labelList count(n, 0);
    scalar bedVolume = 0, bedSediment = 0, suspendedSediment = 0;
    label bedParticles = 0;

    for (label i = 0; i < cloud.nFluid(); ++i)
    {
        const point& x = cloud.x()[i];
        if (useBox_ && !box_.contains(x)) continue;
        const scalar s = direction_ & x;
        if (s < sMin_ || s > sMax_) continue;

        const scalar dV = cloud.particleVolume(i)*thickness;
        const scalar sediment = mixture ? mixture->alphaS()[i]*dV : 0;
        if (values[i] < threshold_)
        {
            suspendedSediment += sediment;
            continue;
        }

        const label bini = min(label((s - sMin_)/binWidth_), n - 1);
        h[bini] = max(h[bini], (heightDirection_ & x) + halfDp);
        ++count[bini];

        bedVolume += dV;
        bedSediment += sediment;
        ++bedParticles;
    }

    // Parallel: the profile and the sums over every processor's particles
    Pstream::listCombineGather(h, maxEqOp<scalar>());
    Pstream::listCombineScatter(h);
    Pstream::listCombineGather(count, plusEqOp<label>());
    Pstream::listCombineScatter(count);
    reduce(bedVolume, sumOp<scalar>());
    reduce(bedSediment, sumOp<scalar>());
    reduce(suspendedSediment, sumOp<scalar>());
    reduce(bedParticles, sumOp<label>());

    scalar crest = -GREAT, crestPosition = 0, bedArea = 0;
    forAll(h, bini)
    {
        if (!count[bini]) continue;

        // The last bin may be narrower than binWidth
        const scalar s0 = sMin_ + bini*binWidth_;
        const scalar width = min(binWidth_, sMax_ - s0);
        bedArea += (h[bini] - base_)*width;
        if (h[bini] > crest)
        {
            crest = h[bini];
            crestPosition = s0 + 0.5*binWidth_;
        }
    }

    if (!writtenHeader_)
    {
        writeFileHeader(file());
        writtenHeader_ = true;
    }
    writeCurrentTime(file());
    if (bedParticles)
    {
        file() << tab << crest << tab << crestPosition;
    }
    else
    {
        file() << tab << "nan" << tab << "nan";
    }
    file()
        << tab << bedArea << tab << bedVolume << tab << bedSediment
        << tab << bedParticles << tab << suspendedSediment << endl;

    if (time_.writeTime())
    {
        writeProfile(h, count);
    }

    return true;
}

// ************************************************************************* //
