// A line describing the machine a measurement ran on, and where this program's siblings are.
#pragma once

#include <string>

namespace emo::evaluation {

// "2-core AMD EPYC 7B13 (Linux)": the CPU model from /proc/cpuinfo and the CPUs this process may use.
std::string machine_description();
// The directory holding the running executable (build/, where emocosim sits beside emoreport).
std::string executable_directory();
// Seconds since `start` on the steady clock, as "123.4 s (2 min 3 s)".
std::string run_time_text(double seconds);

}  // namespace emo::evaluation
