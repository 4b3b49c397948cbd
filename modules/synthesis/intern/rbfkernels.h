#pragma once

namespace kinema::rbf {

// The hot loops of the solves and of evaluation, on raw column-major storage
// so that no Eigen object crosses between the two builds of this code: one
// for the x86_64 baseline inside the module, one for x86-64-v3 (AVX2, FMA) in
// the private library kinema_synthesis_v3 (see CMakeLists.txt). kernels()
// picks the v3 build once, when the library is there and the CPU runs it.
struct Kernels {
    // In-place Cholesky of the lower triangle of the n x n block at `a`
    // (leading dimension lda). `progress(context, fraction)` may return false
    // to cancel. Returns -1 on success, -2 when cancelled, otherwise the
    // column where the block stopped being positive definite.
    int (*cholesky)(double* a, long n, long lda, bool (*progress)(void*, double), void* context);
    // B := (L L^T)^{-1} B for the n x m block B (ldb), L as cholesky left it.
    void (*choleskySolve)(const double* l, long n, long ldl, double* b, long m, long ldb);
    // out := C^T x for the rows x cols block C (ldc).
    void (*multiplyTransposed)(const double* c, long rows, long cols, long ldc, const double* x, double* out);
    // out := A X in single precision: A rows x inner (lda), X inner x xcols
    // (ldx), out rows x xcols (ldout).
    void (*multiplySingle)(const float* a, long rows, long inner, long lda, const float* x, long xcols, long ldx,
                           float* out, long ldout);
    const char* name;
};

const Kernels& kernels();
// Which set kernels() uses ("x86-64-v3" or "x86-64 baseline"), for the bench.
inline const char* kernelName()
{
    return kernels().name;
}

}  // namespace kinema::rbf
