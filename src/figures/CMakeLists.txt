# The figures' machinery: a manifest's artifacts by group, the rows the products' table builders
# share, data tables as text, gnuplot (docs/figures.md). What each figure is: src/products/.
add_library(fj_figures DataTable.cpp FigureInputs.cpp TableRows.cpp Gnuplot.cpp Render.cpp)
target_include_directories(fj_figures PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_figures PUBLIC fj_pipeline fj_store)
