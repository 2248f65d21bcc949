# The figures: a product's manifest and artifacts -> data tables -> gnuplot (docs/figures.md).
add_library(fj_figures DataTable.cpp FigureInputs.cpp FigureTables.cpp FiniteSizeTable.cpp Gnuplot.cpp Render.cpp)
target_include_directories(fj_figures PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_figures PUBLIC fj_pipeline fj_store fj_analysis)
