# SPDX-License-Identifier: Apache-2.0
# Running many jobs: the child-process pool, the local and Slurm launchers, and the machine's
# description that every tool's report names. emoreport, emosweep and emoregress share it; it
# knows nothing of what the jobs are.
add_library(emo_jobs STATIC job_pool.cpp launcher.cpp machine_info.cpp)
find_package(Boost REQUIRED COMPONENTS program_options)
target_link_libraries(emo_jobs PUBLIC emo_core Boost::boost Boost::program_options PRIVATE emo_warnings)
