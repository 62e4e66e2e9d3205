# A standalone project that uses an *installed* mrmha, the way a downstream
# user would: find_package(mrmha) and link mrmha::mrmha, nothing from the
# source tree. Built and run by scripts/consumer_check.sh; not part of the main
# build (the top-level CMakeLists.txt does not add this directory).
cmake_minimum_required(VERSION 3.22)
project(mrmha_consumer LANGUAGES CXX)

find_package(mrmha 0.1 REQUIRED)

add_executable(mrmha_consumer main.cpp)
target_link_libraries(mrmha_consumer PRIVATE mrmha::mrmha)
