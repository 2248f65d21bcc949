# The report's judgement: claim rows and verdicts from plain rows, and the Markdown (no HDF5).
add_library(fj_report Stats.cpp Verdict.cpp Claims.cpp Markdown.cpp StaticComparison.cpp)
target_include_directories(fj_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
