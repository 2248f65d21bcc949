add_library(fj_params Number.cpp Schema.cpp PipelineSchema.cpp PipelineRules.cpp Params.cpp)
target_include_directories(fj_params PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_params PUBLIC yaml-cpp)
