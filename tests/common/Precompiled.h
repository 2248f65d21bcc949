// The headers nearly every test file parses (GoogleTest, yaml-cpp and nlohmann json through the
// params and the store, the standard library), precompiled once and shared by every test target
// (tests/CMakeLists.txt): parsing them was most of each test file's compile time. Nothing here
// changes what a test means; a file still includes what it uses.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
