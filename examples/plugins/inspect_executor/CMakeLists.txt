# An executor plugin built outside the fewgrasp tree, against the installed framework:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<fewgrasp install prefix>
#   cmake --build build
#   FEWGRASP_PLUGIN_PATH=$PWD/build/plugins fewgrasp plugins show inspect
cmake_minimum_required(VERSION 3.22)
project(fewgrasp_inspect_executor LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fewgrasp 0.1 REQUIRED)
fewgrasp_add_plugin(fewgrasp_inspect SOURCES inspect_executor.cpp)
