# The products (docs/figures.md): one file per figure and one for the report, each declaring its
# manifest's groups (name, stage), its params, its plan (the jobs its groups hold, asked of
# JobPlanner.h), the report sections it feeds and, for a figure, its table builder; Registry.cpp
# lists them. plan asks them for their jobs, render and report check manifests against them.
add_library(fj_products
  Fig1.cpp Fig2.cpp Fig3.cpp Fig4.cpp Fig5.cpp
  S1.cpp S2.cpp S3.cpp S4.cpp S5.cpp S6.cpp S7.cpp S8.cpp
  FiniteSize.cpp
  Protocol.cpp
  Report.cpp
  ReportReader.cpp
  Chain.cpp
  G0Fit.cpp
  ProtocolChains.cpp
  ProductSpec.cpp
  Registry.cpp
  ManifestCheck.cpp
  ManifestWriter.cpp
)
target_include_directories(fj_products PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_products PUBLIC fj_figures fj_pipeline fj_analysis fj_report)
