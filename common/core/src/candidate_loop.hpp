// GRF_CANDIDATE_LOOP: build a function for several x86 instruction sets and pick one at run
// time. Only +, *, /, sqrt and selects run in such loops (and -ffp-contract=off forbids fused
// multiply-add), all exactly rounded in every instruction set, so each clone gives the same
// bits. Off under sanitizers and on other compilers or CPUs.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(__SANITIZE_THREAD__)
#define GRF_CANDIDATE_LOOP __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define GRF_CANDIDATE_LOOP
#endif
