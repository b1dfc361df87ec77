# The libFuzzer harnesses of `make fuzz`: a project of its own, configured with
# clang (CC=clang CXX=clang++), that builds the engine's sources again with
# coverage for the fuzzer and ASan + UBSan. It is not part of the main build,
# so the main build and `make test` never need clang.
cmake_minimum_required(VERSION 3.20)
project(nurnie_fuzz LANGUAGES C CXX)

if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz harnesses need clang: CC=clang CXX=clang++ cmake -S tests/fuzz -B build-fuzz")
endif()

get_filename_component(NN_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
# The engine's version, as the main build has it (packs check it).
file(STRINGS ${NN_ROOT}/CMakeLists.txt NN_PROJECT_LINE REGEX "^project\\(nurnie VERSION")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" NN_VERSION "${NN_PROJECT_LINE}")
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(TINYOBJ REQUIRED IMPORTED_TARGET tinyobjloader)
pkg_check_modules(CLIPPER REQUIRED IMPORTED_TARGET polyclipping)
find_package(embree 3 REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(Threads REQUIRED)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 11)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_definitions(_XOPEN_SOURCE=700)
set(NN_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(-Wall -Wextra ${NN_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
add_link_options(${NN_FUZZ_FLAGS})

# The engine's rooms (engine/core/*/), as one library here: the fuzzers link it all.
file(GLOB NN_CORE_SOURCES CONFIGURE_DEPENDS ${NN_ROOT}/engine/core/*/*.c ${NN_ROOT}/engine/core/*/*.cpp)
file(GLOB NN_CORE_ROOMS LIST_DIRECTORIES true ${NN_ROOT}/engine/core/*)
add_library(nn_core STATIC ${NN_CORE_SOURCES})
target_include_directories(nn_core PUBLIC ${NN_CORE_ROOMS})
target_link_libraries(nn_core PUBLIC PkgConfig::CJSON PkgConfig::TINYOBJ PkgConfig::CLIPPER embree
  meshoptimizer::meshoptimizer Threads::Threads m)

file(GLOB NN_LUA_SOURCES CONFIGURE_DEPENDS ${NN_ROOT}/engine/lua/*.c)
add_library(nn_lua STATIC ${NN_LUA_SOURCES})
target_include_directories(nn_lua PUBLIC ${NN_ROOT}/engine/lua)
target_link_libraries(nn_lua PUBLIC nn_core PkgConfig::LUA)
target_compile_definitions(nn_lua PRIVATE NN_VERSION="${NN_VERSION}")

foreach(name fuzz_frame fuzz_part fuzz_style fuzz_hull)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.c)
  target_link_libraries(${name} PRIVATE nn_lua)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE NN_SOURCE_DIR="${NN_ROOT}")
  # the C++ adapter (nn_part_obj.cpp) needs the C++ runtime
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)
endforeach()
