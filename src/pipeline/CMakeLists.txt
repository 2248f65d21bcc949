add_library(fj_pipeline cli/StageCli.cpp cli/ContactLawParams.cpp cli/RelaxSettings.cpp paths/OutPath.cpp paths/PlainPath.cpp files/ProductFiles.cpp cli/NumberOption.cpp cli/ShearSettings.cpp cli/CompressSettings.cpp cli/GenerateSettings.cpp cli/LinearSettings.cpp cli/FindPhicSettings.cpp cli/ScalingFitSettings.cpp artifacts/FitInputs.cpp
  files/Manifest.cpp cli/StageKeys.cpp artifacts/RecordedParams.cpp cli/StateInput.cpp artifacts/GenerateArtifact.cpp
  artifacts/CompressArtifact.cpp paths/CompressCheckpoint.cpp artifacts/RelaxationPerStep.cpp artifacts/LinearArtifact.cpp
  artifacts/ShearArtifact.cpp runs/ShearMeasurement.cpp runs/JammingScan.cpp runs/StateMeasurement.cpp runs/G0DzFit.cpp runs/ScalingCollapse.cpp artifacts/PhicArtifact.cpp artifacts/GLinTable.cpp artifacts/ScalingArtifact.cpp artifacts/G0Artifact.cpp
  artifacts/Layout.cpp paths/InputArtifact.cpp)
target_include_directories(fj_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_pipeline PUBLIC fj_params fj_store fj_protocol fj_analysis fj_linear CLI11::CLI11
  OpenMP::OpenMP_CXX)
