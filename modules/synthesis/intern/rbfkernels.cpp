#include "rbfkernels.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#ifdef KINEMA_RBF_KERNELS_V3
#define KINEMA_RBF_KERNEL_SET v3
#else
#define KINEMA_RBF_KERNEL_SET baseline
#endif

namespace kinema::rbf::KINEMA_RBF_KERNEL_SET {

namespace {

using Block = Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
using ConstBlock = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

// Block of the right-looking Cholesky: Eigen's own choice for large matrices.
constexpr long kCholeskyBlock = 128;

// Blocked right-looking Cholesky, reporting after every block (Eigen's LLT is
// one call with no progress).
int cholesky(double* data, long n, long lda, bool (*progress)(void*, double), void* context)
{
    Block a(data, n, n, Eigen::OuterStride<>(lda));
    const double total = std::max(1.0, static_cast<double>(n) * n * n);
    for (long k = 0; k < n; k += kCholeskyBlock) {
        const long bs = std::min(kCholeskyBlock, n - k);
        const long rest = n - k - bs;
        Eigen::Ref<Eigen::MatrixXd> a11 = a.block(k, k, bs, bs);
        Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(a11);
        if (llt.info() != Eigen::Success)
            return static_cast<int>(k);
        if (rest > 0) {
            auto a21 = a.block(k + bs, k, rest, bs);
            a11.transpose().triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(a21);
            a.block(k + bs, k + bs, rest, rest).selfadjointView<Eigen::Lower>().rankUpdate(a21, -1.0);
        }
        const double done = total - static_cast<double>(rest) * rest * rest;
        if (progress && !progress(context, done / total))
            return -2;
    }
    return -1;
}

void choleskySolve(const double* l, long n, long ldl, double* b, long m, long ldb)
{
    const ConstBlock lower(l, n, n, Eigen::OuterStride<>(ldl));
    Block rhs(b, n, m, Eigen::OuterStride<>(ldb));
    lower.triangularView<Eigen::Lower>().solveInPlace(rhs);
    lower.transpose().triangularView<Eigen::Upper>().solveInPlace(rhs);
}

void multiplyTransposed(const double* c, long rows, long cols, long ldc, const double* x, double* out)
{
    const ConstBlock matrix(c, rows, cols, Eigen::OuterStride<>(ldc));
    Eigen::Map<Eigen::VectorXd> result(out, cols);
    result.noalias() = matrix.transpose() * Eigen::Map<const Eigen::VectorXd>(x, rows);
}

}  // namespace

constexpr Kernels kKernels{cholesky, choleskySolve, multiplyTransposed,
#ifdef KINEMA_RBF_KERNELS_V3
                           "x86-64-v3"
#else
                           "x86-64 baseline"
#endif
};

}  // namespace kinema::rbf::KINEMA_RBF_KERNEL_SET

#ifdef KINEMA_RBF_KERNELS_V3

// The v3 library's only exported symbol (rbfkernels.map hides the rest, so
// its AVX2 copies of Eigen and std:: code never stand in for anyone else's).
extern "C" __attribute__((visibility("default"))) const kinema::rbf::Kernels* kinema_rbf_kernels_v3()
{
    return &kinema::rbf::v3::kKernels;
}

#else

#ifdef KINEMA_SYNTHESIS_X86_64_V3
extern "C" const kinema::rbf::Kernels* kinema_rbf_kernels_v3();
#endif

namespace kinema {
bool synthesisCpuSupported();
}

const kinema::rbf::Kernels& kinema::rbf::kernels()
{
#ifdef KINEMA_SYNTHESIS_X86_64_V3
    // No code of the v3 library runs before this check (it has no static
    // initialisers), so a CPU without AVX2 loads it harmlessly.
    // KINEMA_SYNTHESIS_KERNELS=baseline forces the baseline build, to test
    // and measure it on a machine that has AVX2.
    static const Kernels* chosen = [] {
        const char* forced = std::getenv("KINEMA_SYNTHESIS_KERNELS");
        const bool baselineOnly = forced && std::strcmp(forced, "baseline") == 0;
        return synthesisCpuSupported() && !baselineOnly ? kinema_rbf_kernels_v3() : &baseline::kKernels;
    }();
    return *chosen;
#else
    return baseline::kKernels;
#endif
}

#endif
