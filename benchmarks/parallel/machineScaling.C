// Machine ceiling for OpenMP scaling: how much faster 2 threads run than 1
// on kernels of known character, independent of the SPH code.
//
//   g++ -O2 -march=native -fopenmp benchmarks/parallel/machineScaling.C -o /tmp/machineScaling
//   OMP_WAIT_POLICY=passive /tmp/machineScaling [sync]  # idle machine for wall times;
//                                                       # sync: region and barrier costs only
//
// Each kernel gives every thread the same private work (no shared data, no
// imbalance), so a speed-up below 2 is the machine's.  Besides the wall time
// it reports the work per second of each thread's own CPU time
// (CLOCK_THREAD_CPUTIME_ID), against 1 thread: "cpu_rate" = 1 means a thread
// does its work as fast on a busy pair of CPUs as alone; below 1 means the two
// CPUs share execution resources (hyperthreads of one host core) or memory
// bandwidth.  That ratio does not depend on a third process descheduling a
// thread (descheduled time is no thread CPU time), unless the other process
// itself runs on the sibling hyperthread.
//
// Kernels:
//   latency   a dependent chain of multiply-add and sqrt (the lead's compute
//             kernel): few instructions in flight, leaves a core's units idle
//   fma       8 independent vectorised multiply-add streams on an L1-resident
//             array: the floating-point throughput of a core
//   pairs     an SPH-like pair loop (gather of neighbour positions and
//             velocities, sqrt, a Wendland gradient, sums) over an
//             L2-resident lattice of 4096 particles per thread
//   triad     the stream triad a = b + 3c on 3 x 160 MB arrays (memory)
//   region    the cost of an empty parallel region [us]
//   barrier   the cost of a barrier between two equal 20 us pieces of
//             work [us] (a step of the SPH has 15-20 such barriers); run
//             the probe with OMP_WAIT_POLICY=passive (sphSedimentFoam's
//             default: a waiting thread sleeps, a virtual CPU that sleeps
//             may have to be woken by the host), active, and
//             GOMP_SPINCOUNT=N to see what waking a thread costs here
#include <omp.h>
#include <time.h>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

static double threadCpu()
{
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9*t.tv_nsec;
}

static double latencyWork(long n)
{
    double s = 0;
    for (long i = 0; i < n; ++i)
    {
        double x = 1e-9*i;
        for (int k = 0; k < 20; ++k) x = x*0.999 + std::sqrt(x + 1.0);
        s += x;
    }
    return s;
}

static double fmaWork(long reps)
{
    const int n = 2048;                 // 16 kB: L1
    std::vector<double> y(n, 1.0);
    for (long r = 0; r < reps; ++r)
    {
        for (int i = 0; i < n; ++i) y[i] = 0.9999*y[i] + 1e-4;
    }
    return y[n/2];
}

struct lattice
{
    std::vector<double> x, y, u, v, ax, ay;
    std::vector<int> start, nb;
    explicit lattice(int side)
    {
        const int n = side*side;
        const double dp = 1.0, r2 = 4.0*dp*dp;
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i)
            {
                x.push_back(i*dp + 1e-3*((i*7 + j*13) % 11));
                y.push_back(j*dp);
                u.push_back(1e-3*i);
                v.push_back(-1e-3*j);
            }
        ax.assign(n, 0); ay.assign(n, 0);
        start.push_back(0);
        for (int a = 0; a < n; ++a)
        {
            const int ia = a % side, ja = a/side;
            for (int jb = ja - 2; jb <= ja + 2; ++jb)
                for (int ib = ia - 2; ib <= ia + 2; ++ib)
                {
                    if (ib < 0 || jb < 0 || ib >= side || jb >= side) continue;
                    const int b = ib + side*jb;
                    const double dx = x[a] - x[b], dy = y[a] - y[b];
                    if (b != a && dx*dx + dy*dy < r2) nb.push_back(b);
                }
            start.push_back(nb.size());
        }
    }
    double sweep()
    {
        const int n = x.size();
        const double h = 1.0;
        for (int a = 0; a < n; ++a)
        {
            double sx = 0, sy = 0;
            for (int k = start[a]; k < start[a + 1]; ++k)
            {
                const int b = nb[k];
                const double dx = x[a] - x[b], dy = y[a] - y[b];
                const double r = std::sqrt(dx*dx + dy*dy);
                const double q = r/h;
                const double f = q < 2 ? -5*q*std::pow(1 - 0.5*q, 3)/(r + 1e-12) : 0;
                const double du = u[a] - u[b], dv = v[a] - v[b];
                const double visc = (du*dx + dv*dy)/(r*r + 0.01);
                sx += f*dx*(1 + visc);
                sy += f*dy*(1 - visc);
            }
            ax[a] = sx; ay[a] = sy;
        }
        return ax[n/2];
    }
};

static double pairsWork(long reps)
{
    lattice l(64);                      // 4096 particles, ~0.4 MB: L2
    double s = 0;
    for (long r = 0; r < reps; ++r) s += l.sweep();
    return s;
}

// Every thread of a team of t runs work(); wall time and each thread's CPU
template<class Work>
static void timeKernel(const char* name, int t, Work work, double& wall, double& cpu)
{
    omp_set_num_threads(t);
    std::vector<double> cpuOf(t, 0);
    const double w0 = omp_get_wtime();
    #pragma omp parallel
    {
        const double c0 = threadCpu();
        volatile double s = work();
        (void)s;
        cpuOf[omp_get_thread_num()] = threadCpu() - c0;
    }
    wall = omp_get_wtime() - w0;
    cpu = 0;
    for (double c : cpuOf) cpu += c/t;
    (void)name;
}

static double triad(std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c, int reps)
{
    const long n = a.size();
    for (int r = 0; r < reps; ++r)
    {
        #pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i) a[i] = b[i] + 3.0*c[i];
    }
    return a[n/2];
}

static double regions(int reps)
{
    double s = 0;
    for (int r = 0; r < reps; ++r)
    {
        #pragma omp parallel reduction(+:s)
        { s += omp_get_thread_num(); }
    }
    return s;
}

static double barriers(int reps)
{
    double s = 0;
    #pragma omp parallel reduction(+:s)
    {
        double x = omp_get_thread_num();
        for (int r = 0; r < reps; ++r)
        {
            // About 20 us of dependent work, then a barrier
            for (int k = 0; k < 4000; ++k) x = x*0.999 + 1e-3;
            #pragma omp barrier
        }
        s += x;
    }
    return s;
}

int main(int argc, char** argv)
{
    // "machineScaling sync": the region and barrier costs only
    const bool syncOnly = argc > 1 && std::string(argv[1]) == "sync";
    std::printf("kernel,threads,wall_s,thread_cpu_s,speedup,cpu_rate\n");
    struct k { const char* name; double w1, c1; };
    auto report = [](const char* name, int t, double w, double c, double w1, double c1)
    {
        // The same work per thread: t times the work in wall w
        std::printf("%s,%d,%.3f,%.3f,%.2f,%.2f\n", name, t, w, c, t*w1/w, c1/c);
    };
    for (int pass = 0; pass < (syncOnly ? 0 : 2); ++pass)
    {
        double w1 = 0, c1 = 0, w, c;
        for (int t : {1, 2})
        {
            timeKernel("latency", t, [] { return latencyWork(10000000); }, w, c);
            if (t == 1) { w1 = w; c1 = c; }
            report("latency", t, w, c, w1, c1);
        }
        for (int t : {1, 2})
        {
            timeKernel("fma", t, [] { return fmaWork(300000); }, w, c);
            if (t == 1) { w1 = w; c1 = c; }
            report("fma", t, w, c, w1, c1);
        }
        for (int t : {1, 2})
        {
            timeKernel("pairs", t, [] { return pairsWork(60); }, w, c);
            if (t == 1) { w1 = w; c1 = c; }
            report("pairs", t, w, c, w1, c1);
        }
    }

    const long nm = syncOnly ? 1000 : 20000000;
    std::vector<double> a(nm, 0), b(nm, 1), c(nm, 2);
    double tr1 = 0;
    for (int t : {1, 2, 1, 2})
    {
        omp_set_num_threads(t);
        const double t0 = omp_get_wtime();
        volatile double m = triad(a, b, c, 10);
        (void)m;
        const double tt = omp_get_wtime() - t0;
        if (t == 1) tr1 = tt;
        std::printf("triad,%d,%.3f,,%.2f,\n", t, tt, tr1/tt);
    }
    for (int t : {1, 2})
    {
        omp_set_num_threads(t);
        const double t0 = omp_get_wtime();
        volatile double q = regions(100000);
        (void)q;
        std::printf("region_us,%d,%.2f,,,\n", t, (omp_get_wtime() - t0)/100000*1e6);
    }
    double b1 = 0;
    for (int t : {1, 2, 1, 2})
    {
        omp_set_num_threads(t);
        const double t0 = omp_get_wtime();
        volatile double q = barriers(20000);
        (void)q;
        const double us = (omp_get_wtime() - t0)/20000*1e6;
        if (t == 1) b1 = us;
        std::printf("barrier_us,%d,%.2f,,,(work+barrier per iteration; 2 threads - 1 thread = %.2f us)\n", t, us, us - b1);
    }
    return 0;
}
