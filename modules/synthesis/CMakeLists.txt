kinema_module(kinema_synthesis Kinema::Synthesis
    intern/projforce.cpp
    intern/projlamp.cpp
    intern/projlinalg.h
    intern/random.h
    intern/rbfcpu.cpp
    intern/rbfgeometry.cpp
    intern/rbfgeometry.h
    intern/rbfkernels.cpp
    intern/rbfkernels.h
    intern/rbfsystem.cpp
    intern/rbfsystem.h
    particleswarm.cpp
    particleswarm.h
    poseencoding.cpp
    poseencoding.h
    projection.cpp
    projection.h
    rbfinterpolator.cpp
    rbfinterpolator.h
    viewselection.cpp
    viewselection.h
)
target_link_libraries(kinema_synthesis PUBLIC Kinema::Motion Kinema::Analysis)

# Instruction set. The RBF solves are dense linear algebra (a Cholesky of
# n x n and triangular solves with a pose per column) and evaluation is one
# long matrix-vector product: with Debian's SSE2 baseline the 1,000- and
# 5,000-target solves miss their budgets, with AVX2 + FMA (x86-64-v3) they
# meet them (tests/bench/rbfbench.cpp prints the kernel set it measured).
# Runtime dispatch rather than building the module for v3:
#  - The module's API passes Eigen objects by value (evaluate(), kMeans(),
#    projections, ...). Eigen built with AVX allocates heap blocks 32-byte
#    aligned with its own offset allocator, the baseline modules free them
#    with plain free(): a module-wide -march=x86-64-v3 corrupts the heap at
#    the first returned matrix (seen), and EIGEN_MAX_ALIGN_BYTES=16 does not
#    help (the product kernels still store packets 32-byte aligned).
#  - Files of one library built for different levels share Eigen's template
#    instantiations (COMDAT folding keeps one copy, possibly the wrong one).
# So the hot loops (intern/rbfkernels.cpp, raw pointers in and out, no Eigen
# object crosses) are built twice: for the baseline inside the module, and
# for x86-64-v3 into the private library kinema_synthesis_v3, whose one
# exported symbol is its entry point, so none of its AVX2 copies of Eigen or
# std:: code can stand in for another module's (the dynamic linker binds
# default-visibility definitions to the first library that has them). It
# runs no code at load time, so a CPU without AVX2 loads it harmlessly;
# kernels() uses it only when synthesisCpuSupported() (intern/rbfcpu.cpp)
# says the CPU runs it.
# Hidden visibility, as every module has, keeps the rest in with GCC; the
# version script stays because hidden visibility is not enough in general:
# libstdc++ declares namespace std visibility("default"), so the std::
# function templates clang instantiates out of line stay exported (a clang
# -O0 build of this library exports 23 symbols without the script,
# std::__fill_n_a among them). The script makes "only the entry point" hold
# whatever the compiler and optimisation level.
include(CheckCXXCompilerFlag)
set(kinema_synthesis_v3_default OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT KINEMA_FUZZ)
    check_cxx_compiler_flag(-march=x86-64-v3 KINEMA_HAVE_MARCH_X86_64_V3)
    if(KINEMA_HAVE_MARCH_X86_64_V3)
        set(kinema_synthesis_v3_default ON)
    endif()
endif()
option(KINEMA_SYNTHESIS_X86_64_V3 "Also build modules/synthesis's kernels for x86-64-v3 (AVX2, FMA)"
    ${kinema_synthesis_v3_default})
if(KINEMA_SYNTHESIS_X86_64_V3)
    add_library(kinema_synthesis_v3 SHARED intern/rbfkernels.cpp intern/rbfkernels.h)
    set_target_properties(kinema_synthesis_v3 PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    target_compile_options(kinema_synthesis_v3 PRIVATE -march=x86-64-v3)
    target_compile_definitions(kinema_synthesis_v3 PRIVATE KINEMA_RBF_KERNELS_V3=1)
    target_link_libraries(kinema_synthesis_v3 PRIVATE Eigen3::Eigen Kinema::Runtime)
    target_link_options(kinema_synthesis_v3 PRIVATE
        "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/intern/rbfkernels.map")
    set_property(TARGET kinema_synthesis_v3 APPEND PROPERTY LINK_DEPENDS
        ${CMAKE_CURRENT_SOURCE_DIR}/intern/rbfkernels.map)
    install(TARGETS kinema_synthesis_v3 EXPORT KinemaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    target_link_libraries(kinema_synthesis PRIVATE kinema_synthesis_v3)
    target_compile_definitions(kinema_synthesis PRIVATE KINEMA_SYNTHESIS_X86_64_V3=1)
endif()
