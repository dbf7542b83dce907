/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
\*---------------------------------------------------------------------------*/

#include "sphOpenMP.H"

#ifdef _OPENMP
    #include <omp.h>
#endif

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::SPH::inParallel()
{
    #ifdef _OPENMP
    return omp_in_parallel();
    #else
    return false;
    #endif
}


Foam::label Foam::SPH::threadNo()
{
    #ifdef _OPENMP
    return omp_get_thread_num();
    #else
    return 0;
    #endif
}


Foam::label Foam::SPH::nTeamThreads()
{
    #ifdef _OPENMP
    return omp_get_num_threads();
    #else
    return 1;
    #endif
}


Foam::label Foam::SPH::maxThreads()
{
    #ifdef _OPENMP
    return omp_get_max_threads();
    #else
    return 1;
    #endif
}


void Foam::SPH::setMaxThreads(const label n)
{
    #ifdef _OPENMP
    omp_set_num_threads(n);
    #endif
}


void Foam::SPH::teamBarrier()
{
    #pragma omp barrier
}

// ************************************************************************* //
