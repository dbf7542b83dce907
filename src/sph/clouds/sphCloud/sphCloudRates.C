/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Description
    Rates carried between steps, for the time schemes that reuse an
    evaluation (timeSchemes leapfrog and Verlet).

    An evaluation (updateRates) leaves per-particle fields that the update
    (advanceFields) reads: the rates (du/dt, drho/dt and the derived
    cloud's) and the coefficients of the implicit parts of the update (the
    mixture's drag and sediment shear).  rateFields lists them; every one is
    already a per-particle field of the cloud, so it is permuted by the
    storage reordering, compacted with the removed particles and carried
    by the parallel migration with its particle: a scheme can leave them
    for the next step.  keepRates and blendRates combine the rates of two
    evaluations (the coefficients stay the last evaluation's); the kept
    copies live only within a step (no reordering between keepRates and
    the update that uses them).

    Restart (writeCarriedRates, readCarriedRates in sphCloudIO.C): a
    scheme that carries them (timeScheme::carriesRates) needs them to
    continue exactly, so writeState writes them with the state,
    one IOField per field under its rateFields name, and the state names
    the scheme (entry carriedRates).  sphCloud::New reads them back once
    the derived cloud is built, if the state carries them for the same
    scheme; otherwise ratesValid() is false and the scheme starts with an
    evaluation of the current state, as at the first step.

\*---------------------------------------------------------------------------*/

#include "sphCloud.H"

// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::SPH::sphCloud::rateFields(rateFieldRefs& f)
{
    f.vectorNames.append("dUdt");
    f.vectors.append(&dudt_);
    f.scalarNames.append("drhodt");
    f.scalars.append(&drhodt_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

namespace
{

//- k = r, element-wise inside keepRates' parallel region (k sized before)
template<class Type>
void copyShared(const Foam::List<Type>& r, Foam::List<Type>& k)
{
    const Foam::label n = r.size();
    #pragma omp for schedule(static) nowait
    for (Foam::label j = 0; j < n; ++j)
    {
        k[j] = r[j];
    }
}

} // End anonymous namespace


void Foam::SPH::sphCloud::keepRates()
{
    rateFieldRefs f;
    rateFields(f);

    // Sized here, copied by the threads (element-wise: the same on any
    // thread count; a serial copy was 1.7 % of the 1-thread step at 1e5
    // particles, threadProfile)
    keptScalarRates_.setSize(f.scalars.size());
    forAll(f.scalars, i)
    {
        keptScalarRates_[i].setSize(f.scalars[i]->size());
    }
    keptVectorRates_.setSize(f.vectors.size());
    forAll(f.vectors, i)
    {
        keptVectorRates_[i].setSize(f.vectors[i]->size());
    }
    #pragma omp parallel if (x_.size() >= ompMinParticles_)
    {
        threadProfile::enter();
        forAll(f.scalars, i)
        {
            copyShared(*f.scalars[i], keptScalarRates_[i]);
        }
        forAll(f.vectors, i)
        {
            copyShared(*f.vectors[i], keptVectorRates_[i]);
        }
        threadProfile::mark(threadProfile::keepRates);
    }
}


namespace
{

//- r = wNew*r + wKept*k, k = r before; sizes equal (else k = r, unblended)
template<class Type>
void blend
(
    Foam::List<Type>& r,
    Foam::List<Type>& k,
    const Foam::scalar wNew,
    const Foam::scalar wKept
)
{
    if (k.size() != r.size())
    {
        // An unallocated field (size 0) of both, or a field that changed
        // size since keepRates: nothing to blend with
        #pragma omp single
        k = r;
        return;
    }
    // Inside blendRates' parallel region (element-wise: the same on any
    // thread count)
    const Foam::label n = r.size();
    #pragma omp for schedule(static) nowait
    for (Foam::label j = 0; j < n; ++j)
    {
        const Type rNew = r[j];
        r[j] = wNew*rNew + wKept*k[j];
        k[j] = rNew;
    }
}

} // End anonymous namespace


void Foam::SPH::sphCloud::blendRates(const scalar wNew, const scalar wKept)
{
    rateFieldRefs f;
    rateFields(f);

    if
    (
        keptScalarRates_.size() != f.scalars.size()
     || keptVectorRates_.size() != f.vectors.size()
    )
    {
        FatalErrorInFunction
            << "blendRates called without keepRates in cloud " << name()
            << exit(FatalError);
    }
    // One parallel region for every field's blend
    #pragma omp parallel if (x_.size() >= ompMinParticles_)
    {
        threadProfile::enter();
        forAll(f.scalars, i)
        {
            blend(*f.scalars[i], keptScalarRates_[i], wNew, wKept);
        }
        forAll(f.vectors, i)
        {
            blend(*f.vectors[i], keptVectorRates_[i], wNew, wKept);
        }
        threadProfile::mark(threadProfile::blendRates);
    }
}


void Foam::SPH::sphCloud::swapKeptRates()
{
    rateFieldRefs f;
    rateFields(f);

    forAll(f.scalars, i)
    {
        if (keptScalarRates_[i].size() == f.scalars[i]->size())
        {
            f.scalars[i]->swap(keptScalarRates_[i]);
        }
    }
    forAll(f.vectors, i)
    {
        if (keptVectorRates_[i].size() == f.vectors[i]->size())
        {
            f.vectors[i]->swap(keptVectorRates_[i]);
        }
    }
}


// ************************************************************************* //
