# The examples, built against an installed FlexHex:
#   cmake --install build --prefix build/install
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=$PWD/build/install
#   cmake --build build/examples && build/examples/whole_job build/examples
cmake_minimum_required(VERSION 3.25)
project(flexhex_examples LANGUAGES CXX)

find_package(flexhex REQUIRED)

add_executable(whole_job whole_job.cpp)
target_link_libraries(whole_job PRIVATE flexhex::flexhex)
