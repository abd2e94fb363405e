# SPDX-License-Identifier: Apache-2.0
# Bit-exact models of the RTL (emo_golden) and the correctly rounded MPFR reference beside them.
# The vectorised kernel is compiled for every x86 target Highway has and dispatched at run time.
find_package(hwy 1.0 REQUIRED)
# The double-precision reference (emotion_reference) is written with Eigen's arrays, a library of
# its own beside the kernel's (docs/design.md §2, "The golden side"); no fast math in it either.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(emo_golden STATIC fp_exp.cpp emotion_model.cpp vector_kernel.cpp emotion_batch.cpp
                              emotion_reference.cpp)
target_link_libraries(emo_golden PUBLIC emo_core Eigen3::Eigen PRIVATE hwy::hwy emo_warnings)
target_compile_definitions(emo_golden PUBLIC EIGEN_FAST_MATH=0)

add_library(emo_reference STATIC fp_reference.cpp exp_exhaustive.cpp)
target_link_libraries(emo_reference PUBLIC emo_golden ${MPFR_LIBRARY} ${GMP_LIBRARY} Threads::Threads
                      PRIVATE emo_warnings)

add_executable(gen_exp_tables tools/gen_exp_tables.cpp)
target_link_libraries(gen_exp_tables PRIVATE ${MPFR_LIBRARY} ${GMP_LIBRARY} emo_warnings)

add_executable(emo_accuracy tools/emo_accuracy.cpp)
target_link_libraries(emo_accuracy PRIVATE emo_golden emo_warnings)
set_target_properties(emo_accuracy PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
