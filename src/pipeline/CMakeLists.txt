add_library(fj_pipeline StageCli.cpp ContactLawParams.cpp RelaxSettings.cpp OutPath.cpp PlainPath.cpp ProductFiles.cpp NumberOption.cpp ShearSettings.cpp FitInputs.cpp
  Manifest.cpp StageKeys.cpp RecordedParams.cpp StateInput.cpp GenerateArtifact.cpp
  CompressArtifact.cpp CompressCheckpoint.cpp RelaxationPerStep.cpp LinearArtifact.cpp
  ShearArtifact.cpp ShearMeasurement.cpp JammingScan.cpp PhicArtifact.cpp GLinTable.cpp ScalingArtifact.cpp G0Artifact.cpp
  Layout.cpp InputArtifact.cpp)
target_include_directories(fj_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_pipeline PUBLIC fj_params fj_store fj_protocol fj_analysis fj_linear CLI11::CLI11
  OpenMP::OpenMP_CXX)
