cmake_minimum_required(VERSION 3.20)
project(nurnie VERSION 0.1.0 LANGUAGES C CXX)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(TINYOBJ REQUIRED IMPORTED_TARGET tinyobjloader)
pkg_check_modules(CLIPPER REQUIRED IMPORTED_TARGET polyclipping)
pkg_check_modules(CHECK IMPORTED_TARGET check)
pkg_check_modules(MHD REQUIRED IMPORTED_TARGET libmicrohttpd) # nurnie serve
find_package(embree 3 REQUIRED) # Debian's libembree-dev ships a CMake package, no .pc
find_package(meshoptimizer REQUIRED) # so does libmeshoptimizer-dev
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED) # zlib1g-dev: the PNGs

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 11)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(NN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
add_compile_options(-Wall -Wextra -Werror)
add_compile_definitions(_XOPEN_SOURCE=700)
if(NN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # The sanitizer build is Debug, which alone is -O0: ASan's own advice is -O1
  # for reasonable speed. -O1 keeps every check of both sanitizers, and -g
  # with frame pointers keeps their stack traces readable.
  add_compile_options($<$<CONFIG:Debug>:-O1> $<$<CONFIG:Debug>:-g>)
endif()

# engine/core: one module per concept, no Lua, in rooms by concern. Each room
# is a static library that links only what it uses; a room may use the rooms
# above it in this list and no other (docs/architecture.md).
#   base    errors, vectors, the RNG, text, number formatting, the thread pool,
#           progress, atomic files
#   model   the frame (parsing, geometry), node tiles, grids and pattern classes,
#           splits, layouts, the planar map and its pipe tree
#   geom    meshes, the paper's primitives, UVs, tubes, unit shapes, kitbash parts
#   io      the format table and its writers and readers, relay, spool
#   render  the ray tracer, PNG output, previews of mesh files
#   mesh_in hull meshes (OBJ, glb, ply) read and made into version-2 frames
function(nn_room name)
  file(GLOB sources CONFIGURE_DEPENDS engine/core/${name}/*.c engine/core/${name}/*.cpp)
  add_library(nn_${name} STATIC ${sources})
  target_include_directories(nn_${name} PUBLIC engine/core/${name})
  target_link_libraries(nn_${name} PUBLIC ${ARGN})
endfunction()
nn_room(base Threads::Threads m)
nn_room(model nn_base PkgConfig::CJSON PkgConfig::CLIPPER)
nn_room(geom nn_model nn_base PkgConfig::CJSON PkgConfig::TINYOBJ)
nn_room(io nn_geom nn_base PkgConfig::CJSON meshoptimizer::meshoptimizer)
nn_room(render nn_io nn_base embree ZLIB::ZLIB)
nn_room(mesh_in nn_model nn_base PkgConfig::CJSON)
# The whole engine core, for the Lua bindings and the tools.
add_library(nn_core INTERFACE)
target_link_libraries(nn_core INTERFACE nn_mesh_in nn_render nn_io nn_geom nn_model nn_base)

# engine/lua: the bindings and the sandboxed host.
file(GLOB NN_LUA_SOURCES CONFIGURE_DEPENDS engine/lua/*.c)
add_library(nn_lua STATIC ${NN_LUA_SOURCES})
target_include_directories(nn_lua PUBLIC engine/lua)
target_link_libraries(nn_lua PUBLIC nn_core PkgConfig::LUA)
target_compile_definitions(nn_lua PRIVATE NN_VERSION="${PROJECT_VERSION}")

# engine/cli: the nurnie program.
file(GLOB NN_CLI_SOURCES CONFIGURE_DEPENDS engine/cli/*.c)
add_executable(nurnie ${NN_CLI_SOURCES})
target_link_libraries(nurnie PRIVATE nn_lua PkgConfig::MHD)
target_compile_definitions(nurnie PRIVATE
  NN_VERSION="${PROJECT_VERSION}"
  NN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  NN_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/nurnie")

install(TARGETS nurnie RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scripts rules kitbash web DESTINATION ${CMAKE_INSTALL_DATADIR}/nurnie)

enable_testing()
add_subdirectory(tests)

# bench/: `make bench` (prints figures, asserts nothing).
# nn_objread_bench: the engine's OBJ reader beside tinyobjloader's on one file.
add_executable(nn_objread_bench bench/nn_objread_bench.cpp)
target_link_libraries(nn_objread_bench PRIVATE nn_io PkgConfig::TINYOBJ)
# nn_write_bench: the bare write limit of bench/node.sh (nn_file, no formatting).
add_executable(nn_write_bench bench/nn_write_bench.c)
target_link_libraries(nn_write_bench PRIVATE nn_base)
add_executable(nn_bench bench/nn_bench.c)
target_link_libraries(nn_bench PRIVATE nn_lua)
target_compile_definitions(nn_bench PRIVATE NN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# bench/nn_hull_bench: mesh to frame against hull size (`make bench`).
add_executable(nn_hull_bench bench/nn_hull_bench.c)
target_link_libraries(nn_hull_bench PRIVATE nn_mesh_in)
