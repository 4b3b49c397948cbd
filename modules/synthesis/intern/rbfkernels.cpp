#include "rbfkernels.h"

#include <runtime/parallel.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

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

// The parallel loops below split their work into pieces whose sizes depend
// on the problem only, never on the thread count, and hand whole pieces to
// threads: every element then sees the same operations in the same order on
// one core or eight, so a solve gives the same bits on a loaded machine.

// Pieces of the panel solve and the trailing update of an n-row remainder.
long choleskyPieces(long n)
{
    return std::clamp(n / kCholeskyBlock, 1L, 8L);
}

// Row bands [bounds[i], bounds[i + 1]) of an n x n lower triangle that cost
// the same: the work up to row r grows as r^2.
std::vector<long> triangleBands(long n, long pieces)
{
    std::vector<long> bounds(static_cast<size_t>(pieces) + 1, n);
    bounds[0] = 0;
    for (long i = 1; i < pieces; ++i)
        bounds[static_cast<size_t>(i)] = std::clamp(std::lround(n * std::sqrt(static_cast<double>(i) / pieces)), 0L, n);
    return bounds;
}

// Runs piece(i) for i in [0, pieces) on the runtime's threads, `flops`
// being all of them together; small jobs run in runs of several pieces.
template <typename Piece> void inPieces(long pieces, double flops, Piece&& piece)
{
    runtime::parallelFor(pieces, runtime::grainFor(pieces, flops / static_cast<double>(std::max(pieces, 1L))),
                         [&](long lo, long hi) {
                             for (long i = lo; i < hi; ++i)
                                 piece(i);
                         });
}

// Blocked right-looking Cholesky, reporting after every block (Eigen's LLT is
// one call with no progress, on one core). The panel solve and the trailing
// update, nearly all of the n^3/3 flops, run in row pieces over the cores;
// each piece writes only its own rows.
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
            const long pieces = choleskyPieces(rest);
            inPieces(pieces, static_cast<double>(rest) * bs * bs, [&](long i) {
                auto rows = a21.middleRows(rest * i / pieces, rest * (i + 1) / pieces - rest * i / pieces);
                a11.transpose().triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(rows);
            });
            const std::vector<long> bands = triangleBands(rest, pieces);
            inPieces(pieces, static_cast<double>(rest) * rest * bs, [&](long i) {
                const long lo = bands[static_cast<size_t>(i)], rows = bands[static_cast<size_t>(i) + 1] - lo;
                if (rows <= 0)
                    return;
                const auto band = a21.middleRows(lo, rows);
                if (lo > 0)
                    a.block(k + bs + lo, k + bs, rows, lo).noalias() -= band * a21.topRows(lo).transpose();
                a.block(k + bs + lo, k + bs + lo, rows, rows).selfadjointView<Eigen::Lower>().rankUpdate(band, -1.0);
            });
        }
        const double done = total - static_cast<double>(rest) * rest * rest;
        if (progress && !progress(context, done / total))
            return -2;
    }
    return -1;
}

// Columns per piece of a multi-column solve: wide enough for the blocked
// triangular solves to run at matrix-product speed.
constexpr long kSolveColumns = 64;

// The columns are independent: pieces of kSolveColumns over the cores.
void choleskySolve(const double* l, long n, long ldl, double* b, long m, long ldb)
{
    const ConstBlock lower(l, n, n, Eigen::OuterStride<>(ldl));
    Block rhs(b, n, m, Eigen::OuterStride<>(ldb));
    const long pieces = (m + kSolveColumns - 1) / kSolveColumns;
    inPieces(pieces, 2.0 * n * n * m, [&](long i) {
        const long lo = i * kSolveColumns;
        auto columns = rhs.middleCols(lo, std::min(kSolveColumns, m - lo));
        lower.triangularView<Eigen::Lower>().solveInPlace(columns);
        lower.transpose().triangularView<Eigen::Upper>().solveInPlace(columns);
    });
}

void multiplyTransposed(const double* c, long rows, long cols, long ldc, const double* x, double* out)
{
    const ConstBlock matrix(c, rows, cols, Eigen::OuterStride<>(ldc));
    Eigen::Map<Eigen::VectorXd> result(out, cols);
    result.noalias() = matrix.transpose() * Eigen::Map<const Eigen::VectorXd>(x, rows);
}

// Columns per piece of a batched product: fixed, so the result does not
// depend on the core count, and wide, because every piece packs all of A
// again (as costly as the product itself for a piece of 32).
constexpr long kBatchColumns = 128;

void multiplySingle(const float* a, long rows, long inner, long lda, const float* x, long xcols, long ldx, float* out,
                    long ldout)
{
    using FloatBlock = Eigen::Map<Eigen::MatrixXf, 0, Eigen::OuterStride<>>;
    using ConstFloatBlock = Eigen::Map<const Eigen::MatrixXf, 0, Eigen::OuterStride<>>;
    const ConstFloatBlock matrix(a, rows, inner, Eigen::OuterStride<>(lda));
    const ConstFloatBlock points(x, inner, xcols, Eigen::OuterStride<>(ldx));
    FloatBlock result(out, rows, xcols, Eigen::OuterStride<>(ldout));
    const long pieces = (xcols + kBatchColumns - 1) / kBatchColumns;
    inPieces(pieces, 2.0 * rows * inner * xcols, [&](long i) {
        const long lo = i * kBatchColumns, width = std::min(kBatchColumns, xcols - lo);
        result.middleCols(lo, width).noalias() = matrix * points.middleCols(lo, width);
    });
}

}  // namespace

constexpr Kernels kKernels{cholesky, choleskySolve, multiplyTransposed, multiplySingle,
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
