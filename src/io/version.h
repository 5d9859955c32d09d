#pragma once
// spudsim's version, recorded in results files. Keep equal to project(VERSION) in CMakeLists.txt, or
// define SPUDSIM_VERSION from CMake (target_compile_definitions) to make it follow automatically.
namespace spudsim {

#ifdef SPUDSIM_VERSION
inline constexpr const char* kVersion = SPUDSIM_VERSION;
#else
inline constexpr const char* kVersion = "0.1.0";
#endif

}  // namespace spudsim
