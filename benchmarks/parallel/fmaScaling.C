// Throughput-bound kernel (many independent FMA chains, vectorised): if the
// two vCPUs were SMT siblings of one host core this would scale far below 2x
// while a latency-bound chain (machineScaling's compute) still scales ~2x.
#include <omp.h>
#include <cstdio>
#include <fstream>
#include <string>
static long steal()
{
    std::ifstream f("/proc/stat"); std::string cpu; long v[10] = {0};
    f >> cpu; for (int i = 0; i < 10; ++i) f >> v[i];
    return v[7];
}
int main()
{
    const long n = 400000000L;
    for (int t : {1, 2, 1, 2})
    {
        omp_set_num_threads(t);
        long s0 = steal(); double t0 = omp_get_wtime();
        double total = 0;
        #pragma omp parallel reduction(+:total)
        {
            double a[16]; for (int k = 0; k < 16; ++k) a[k] = 1.0 + k*1e-3;
            const long m = n/omp_get_num_threads();
            for (long i = 0; i < m; ++i)
            {
                #pragma omp simd
                for (int k = 0; k < 16; ++k) a[k] = a[k]*0.9999999 + 1e-7;
            }
            for (int k = 0; k < 16; ++k) total += a[k];
        }
        double t1 = omp_get_wtime(); long s1 = steal();
        std::printf("threads %d wall %.3f s steal %ld ticks (%.4f)\n", t, t1 - t0, s1 - s0, total);
    }
}
