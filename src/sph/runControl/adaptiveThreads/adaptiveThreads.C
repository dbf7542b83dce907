/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "adaptiveThreads.H"
#include "sphDictionaryChecks.H"
#include "IOstreams.H"
#include <cstdio>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::SPH::adaptiveThreads::modeType>
Foam::SPH::adaptiveThreads::modeNames
({
    { modeType::fixed, "fixed" },
    { modeType::adaptive, "adaptive" },
});

constexpr Foam::scalar Foam::SPH::adaptiveThreads::riseFactor;
constexpr Foam::scalar Foam::SPH::adaptiveThreads::switchMargin;
constexpr Foam::label Foam::SPH::adaptiveThreads::maxBackoff;
constexpr Foam::scalar Foam::SPH::adaptiveThreads::abandonLoss;
constexpr Foam::label Foam::SPH::adaptiveThreads::abandonSteps;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A label entry >= 1 with a default
Foam::label getCountOrDefault
(
    const Foam::dictionary& dict,
    const Foam::word& keyword,
    const Foam::label deflt
)
{
    using namespace Foam;
    const label n = dict.getOrDefault<label>(keyword, deflt);
    if (n < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << keyword << "' in dictionary " << dict.name()
            << " has the value " << n << nl
            << "    allowed range: >= 1" << nl << exit(FatalIOError);
    }
    return n;
}


//- The settings of the threads entry; stops at a keyword it does not read
Foam::SPH::adaptiveThreads::settings readSettings(const Foam::dictionary& d)
{
    using namespace Foam;
    const wordList valid
    ({
        "type", "windowSteps", "windowTime", "probeInterval"
    });
    for (const entry& e : d)
    {
        if (!valid.found(e.keyword()))
        {
            FatalIOErrorInFunction(d)
                << "Unknown keyword '" << e.keyword() << "' in dictionary "
                << d.name() << nl
                << "    valid keywords: " << valid << nl
                << exit(FatalIOError);
        }
    }

    Foam::SPH::adaptiveThreads::settings s;
    s.windowSteps = getCountOrDefault(d, "windowSteps", s.windowSteps);
    s.windowTime =
        Foam::SPH::getBoundedOrDefault(d, "windowTime", s.windowTime, 0, 60);
    s.probeInterval = getCountOrDefault(d, "probeInterval", s.probeInterval);
    return s;
}

//- "1.23 s"
Foam::string seconds(const Foam::scalar t)
{
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.2f s", t);
    return buf;
}


//- "4.1 %"
Foam::string percent(const Foam::scalar f)
{
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.1f %%", 100*f);
    return buf;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::adaptiveThreads::adaptiveThreads
(
    const label nMax,
    const modeType mode,
    const settings& s
)
:
    nMax_(max(nMax, 1)),
    mode_(mode),
    settings_(s),
    // Adaptive: one thread below the largest count first (Description)
    nThreads_(mode_ == modeType::adaptive && nMax_ > 1 ? nMax_ - 1 : nMax_),
    chosen_(nThreads_),
    probing_(false),
    direction_(1),
    skip_(1),
    sum_(0),
    n_(0),
    lastMean_(0),
    lastSteps_(0),
    reference_(0),
    riseSeen_(false),
    windowsSinceProbe_(0),
    interval_(1),
    nRecorded_(0),
    stepsAt_(nMax_, 0),
    timeAt_(nMax_, scalar(0)),
    probeSteps_(0),
    probeTime_(0),
    nProbes_(0),
    nChanges_(0)
{}


Foam::SPH::adaptiveThreads::adaptiveThreads
(
    const label nMax,
    const dictionary& dict
)
:
    adaptiveThreads
    (
        nMax,
        modeNames.get("type", modelDictOrDefault(dict, "threads", "adaptive")),
        readSettings(modelDictOrDefault(dict, "threads", "adaptive"))
    )
{}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::SPH::adaptiveThreads::windowFull() const
{
    return n_ >= settings_.windowSteps && sum_ >= settings_.windowTime;
}


void Foam::SPH::adaptiveThreads::clearWindow()
{
    sum_ = 0;
    n_ = 0;
}


Foam::label Foam::SPH::adaptiveThreads::probeCount()
{
    if (chosen_ == nMax_)
    {
        return nMax_ - 1;
    }
    if (chosen_ == 1)
    {
        return 2;
    }
    const label n = chosen_ + direction_;
    direction_ = -direction_;
    return n;
}


Foam::string Foam::SPH::adaptiveThreads::threadsName(const label n)
{
    return Foam::name(n) + (n == 1 ? " thread" : " threads");
}


void Foam::SPH::adaptiveThreads::endChosenWindow()
{
    lastMean_ = sum_/n_;
    lastSteps_ = n_;
    clearWindow();
    if (reference_ <= 0)
    {
        reference_ = lastMean_;
    }
    ++windowsSinceProbe_;

    // A rise is confirmed by the next window before the probe: the window
    // that shows it may hold steps from before the change, a baseline
    // the probe would be compared with unfairly
    const bool busier = lastMean_ > riseFactor*reference_;
    const bool rose = busier && riseSeen_;
    riseSeen_ = busier && !riseSeen_;
    if (windowsSinceProbe_ >= interval_ || rose)
    {
        riseSeen_ = false;
        nThreads_ = probeCount();
        probing_ = true;
        skip_ = 1;
        ++nProbes_;
    }
}


void Foam::SPH::adaptiveThreads::endProbe(const bool abandoned)
{
    const scalar probeMean = sum_/n_;
    const label probeSteps = n_;
    clearWindow();
    probing_ = false;
    windowsSinceProbe_ = 0;

    if (!abandoned && probeMean < (1 - switchMargin)*lastMean_)
    {
        Info<< "Threads " << chosen_ << " -> " << nThreads_
            << " (adaptive, step " << nRecorded_ << "): "
            << threadsName(nThreads_).c_str() << ' ' << 1e3*probeMean
            << " ms per step (" << probeSteps << " steps), "
            << threadsName(chosen_).c_str() << ' ' << 1e3*lastMean_
            << " ms per step (" << lastSteps_ << " steps)" << endl;
        chosen_ = nThreads_;
        reference_ = probeMean;
        interval_ = settings_.probeInterval;
        ++nChanges_;
        return;
    }

    // Back to the chosen count, the next probe later
    nThreads_ = chosen_;
    skip_ = 1;
    reference_ = lastMean_;
    interval_ =
        interval_ < settings_.probeInterval
      ? settings_.probeInterval
      : min(2*interval_, maxBackoff*settings_.probeInterval);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::SPH::adaptiveThreads::record(const scalar stepTime)
{
    ++nRecorded_;
    ++stepsAt_[nThreads_ - 1];
    timeAt_[nThreads_ - 1] += stepTime;
    if (probing_)
    {
        ++probeSteps_;
        probeTime_ += stepTime;
    }

    if (!active())
    {
        return nThreads_;
    }
    if (skip_ > 0)
    {
        --skip_;
        return nThreads_;
    }

    sum_ += stepTime;
    ++n_;

    if (probing_)
    {
        // A probe that has already lost more than abandonLoss steps of the
        // chosen count's time cannot win its window back but by luck: its
        // cost is bounded whatever its count's stalls (Description)
        if (n_ >= abandonSteps && sum_ > (n_ + abandonLoss)*lastMean_)
        {
            endProbe(true);
        }
        else if (windowFull())
        {
            endProbe(false);
        }
    }
    else if (windowFull())
    {
        endChosenWindow();
    }
    return nThreads_;
}


Foam::scalar Foam::SPH::adaptiveThreads::recordedTime() const
{
    scalar t = 0;
    for (const scalar ti : timeAt_)
    {
        t += ti;
    }
    return t;
}


Foam::string Foam::SPH::adaptiveThreads::summary() const
{
    string s = mode();
    if (!active())
    {
        return s;
    }
    s += ": steps at";
    for (label n = nMax_; n >= 1; --n)
    {
        if (stepsAt_[n - 1])
        {
            s +=
                ' ' + threadsName(n) + ' ' + Foam::name(stepsAt_[n - 1])
              + " (" + seconds(timeAt_[n - 1]) + "),";
        }
    }
    const scalar total = recordedTime();
    s +=
        ' ' + Foam::name(nChanges_) + " changes in "
      + Foam::name(nProbes_) + " probes ("
      + Foam::name(probeSteps_) + " steps, " + seconds(probeTime_) + ": "
      + percent(total > 0 ? probeTime_/total : 0)
      + " of the steps' time)";
    return s;
}


// ************************************************************************* //
