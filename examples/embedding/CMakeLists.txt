# An outside project using an installed paraload:
#   cmake -S examples/embedding -B build-embedding -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.20)
project(paraload_embedding LANGUAGES CXX)

find_package(paraload REQUIRED)

add_executable(peak_tension main.cpp)
target_compile_features(peak_tension PRIVATE cxx_std_20)
target_link_libraries(peak_tension PRIVATE paraload::paraload)
