# The report's judgement: claim rows and verdicts from plain rows, and the Markdown (no HDF5).
# One file per claim rule (Claims.h lists them); every threshold in Thresholds.h.
add_library(fj_report
  Stats.cpp
  Combine.cpp
  Verdict.cpp
  Thresholds.cpp
  ClaimSupport.cpp
  ClaimLinearRegime.cpp
  ClaimSecondPlateau.cpp
  ClaimJump.cpp
  ClaimScaling.cpp
  ClaimG0.cpp
  ClaimJammingPoint.cpp
  ClaimFrequency.cpp
  ClaimExponent.cpp
  Claims.cpp
  ProtocolTable.cpp
  MarkdownTable.cpp
  Markdown.cpp
  StaticComparison.cpp
  FiniteSizeSection.cpp
  OnsetSection.cpp
  Attribution.cpp
  Report.cpp
  ReportTables.cpp
)
target_include_directories(fj_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_report PUBLIC fj_analysis)
