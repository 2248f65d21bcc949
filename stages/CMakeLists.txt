# One small main() per executable; each parses its command line and calls src/.
add_executable(audit audit.cpp)
target_link_libraries(audit PRIVATE fj_store CLI11::CLI11)
