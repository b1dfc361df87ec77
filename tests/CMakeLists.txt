# Check suites, one per core module: tests/core/check_<module>.c
if(CHECK_FOUND)
  # Suites that read back what their module wrote, through a later room.
  set(NN_SUITE_ROOM_check_mesh_color io)
  set(NN_SUITE_ROOM_check_out render)
  set(NN_SUITE_ROOM_check_lod io)
  file(GLOB NN_CHECK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/check_*.c)
  foreach(src ${NN_CHECK_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    # A suite links the room of its module (check_rng: nn_base, no Embree), or
    # of the module its name begins with (check_mesh_color: nn_mesh's room);
    # a suite of no one module links the whole core.
    string(REGEX REPLACE "^check_" "" module ${name})
    string(REGEX REPLACE "_.*" "" stem ${module})
    file(GLOB homes ${CMAKE_SOURCE_DIR}/engine/core/*/nn_${module}.h ${CMAKE_SOURCE_DIR}/engine/core/*/nn_${stem}.h)
    file(GLOB lua_homes ${CMAKE_SOURCE_DIR}/engine/lua/nn_${module}.h ${CMAKE_SOURCE_DIR}/engine/lua/nn_${stem}.h)
    if(DEFINED NN_SUITE_ROOM_${name})
      target_link_libraries(${name} PRIVATE nn_${NN_SUITE_ROOM_${name}} PkgConfig::CHECK)
    elseif(lua_homes)
      # A suite of an engine/lua module needs the sandbox and Lua.
      target_link_libraries(${name} PRIVATE nn_lua PkgConfig::CHECK)
    elseif(homes)
      list(GET homes 0 home)
      get_filename_component(room ${home} DIRECTORY)
      get_filename_component(room ${room} NAME)
      target_link_libraries(${name} PRIVATE nn_${room} PkgConfig::CHECK)
    else()
      target_link_libraries(${name} PRIVATE nn_core PkgConfig::CHECK)
    endif()
    target_compile_definitions(${name} PRIVATE NN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
    add_test(NAME core/${name} COMMAND ${name})
    # Check forks per test by default; keep it, so one crash does not hide the rest.
    # Check's own default of 4 s a test fails a slow test on a busy machine, so
    # every test gets 120 s unless its suite sets its own, and three times as
    # long under the sanitizers; ctest's limit is for a suite that hangs as a
    # whole.
    set(ck_env "CK_DEFAULT_TIMEOUT=120")
    if(NN_SANITIZE)
      set(ck_env "CK_DEFAULT_TIMEOUT=120;CK_TIMEOUT_MULTIPLIER=3")
    endif()
    # The generators' 50 seeds each (twice, for determinism) are 10 under the
    # sanitizers, where Lua runs several times slower.
    if(NN_SANITIZE AND name STREQUAL "check_framescript")
      set(ck_env "${ck_env};NN_FRAME_SEEDS=10")
    endif()
    set_tests_properties(core/${name} PROPERTIES LABELS core TIMEOUT 1800 ENVIRONMENT "${ck_env}")
  endforeach()
else()
  message(WARNING "check not found: the C suites are not built (run `make deps`)")
endif()

# ctest's timeouts are a backstop against a hang, never a measure: generous,
# and more so under the sanitizers (a CLI test runs several times slower there,
# and slower again on a busy machine).
if(NN_SANITIZE)
  set(NN_SCRIPT_TIMEOUT 1800)
else()
  set(NN_SCRIPT_TIMEOUT 600)
endif()

# CLI tests: tests/cli/<name>.sh, run against the built program.
file(GLOB NN_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(script ${NN_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  # Peak RSS under ASan is its quarantine and shadow memory, not the engine's:
  # test_memory would measure the sanitizer, so only the plain build runs it.
  if(NN_SANITIZE AND name STREQUAL "test_memory")
    continue()
  endif()
  # The Blender add-on's test spends its time in Blender, not in nurnie, whose
  # every path it takes the other CLI tests run under the sanitizers: only the
  # plain build runs it.
  if(NN_SANITIZE AND name STREQUAL "test_blender")
    continue()
  endif()
  add_test(NAME cli/${name} COMMAND sh ${script})
  set_tests_properties(cli/${name} PROPERTIES LABELS cli TIMEOUT ${NN_SCRIPT_TIMEOUT} SKIP_RETURN_CODE 77
    ENVIRONMENT "NURNIE=$<TARGET_FILE:nurnie>;OBJCHECK=$<TARGET_FILE:nn_objcheck>;LAYOUTCHECK=$<TARGET_FILE:nn_layoutcheck>;READBACK=$<TARGET_FILE:nn_readback>;OUTLINECHECK=$<TARGET_FILE:nn_outlinecheck>;HULLCHECK=$<TARGET_FILE:nn_hullcheck>;NN_SRC=${CMAKE_SOURCE_DIR};NN_TESTS=${CMAKE_CURRENT_SOURCE_DIR};NN_SANITIZED=${NN_SANITIZE}")
endforeach()

# Lua tests: tests/lua/test_*.lua, run in the engine's sandbox by `nurnie test`.
file(GLOB NN_LUA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_*.lua)
foreach(script ${NN_LUA_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME lua/${name} COMMAND nurnie test ${script})
  set_tests_properties(lua/${name} PROPERTIES LABELS lua TIMEOUT ${NN_SCRIPT_TIMEOUT})
endforeach()

# nn_objcheck: reads an OBJ back through tinyobjloader (what other tools use) and
# checks counts and that every face of every connected piece faces outward.
add_executable(nn_objcheck ${CMAKE_CURRENT_SOURCE_DIR}/tools/objcheck.cpp)
target_link_libraries(nn_objcheck PRIVATE PkgConfig::TINYOBJ)

# nn_readback: counts what a glb or ply holds and the colours of a PNG, read
# from the file with cJSON and stb_image rather than the engine's own readers.
add_executable(nn_readback ${CMAKE_CURRENT_SOURCE_DIR}/tools/readback.c)
target_link_libraries(nn_readback PRIVATE PkgConfig::CJSON meshoptimizer::meshoptimizer m)

# nn_outlinecheck: checks an OBJ against its frame's outlines (nothing outside
# them) and a mirror-symmetric frame's output against its mirror image.
add_executable(nn_outlinecheck ${CMAKE_CURRENT_SOURCE_DIR}/tools/outlinecheck.c)
target_link_libraries(nn_outlinecheck PRIVATE nn_model m)

# nn_layoutcheck: checks a --dump-layout file against its frame (tiling, sizes,
# n-ominoes, symmetry, blocked panels along concave seams).
add_executable(nn_layoutcheck ${CMAKE_CURRENT_SOURCE_DIR}/tools/layoutcheck.c)
target_link_libraries(nn_layoutcheck PRIVATE nn_core)

# nn_hullcheck: checks a ship against the hull mesh it was grown on (inside
# the hull's box grown by the tallest nurnie, nothing inside a closed part, the
# surface covered), reading both through the engine's OBJ read-back.
add_executable(nn_hullcheck ${CMAKE_CURRENT_SOURCE_DIR}/tools/hullcheck.c)
target_link_libraries(nn_hullcheck PRIVATE nn_core m)

# The fuzz corpora, replayed: each libFuzzer harness of tests/fuzz (fuzzed by
# `make fuzz`, which needs clang) is linked here with a plain main,
# tests/fuzz/replay.c, and runs every input of its corpus once, in this build
# and the sanitized one. A broken rule or a crash fails it, and so does a
# corpus with fewer inputs than are committed (the counts below), so that an
# emptied or moved corpus does not pass as a clean one. The part harness also
# takes the refused parts of the kitbash tests (tests/data/kitbash/bad), the
# hull harness the test hulls and the bad meshes of the catalogue.
set(NN_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
file(GLOB NN_FUZZ_BAD_PARTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/kitbash/bad/*.obj)
set(NN_FUZZ_INPUTS_frame ${NN_FUZZ_CORPUS}/frame)
set(NN_FUZZ_INPUTS_part ${NN_FUZZ_CORPUS}/part ${NN_FUZZ_BAD_PARTS})
set(NN_FUZZ_INPUTS_style ${NN_FUZZ_CORPUS}/style)
file(GLOB NN_FUZZ_HULLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/hulls/*.obj ${CMAKE_CURRENT_SOURCE_DIR}/data/hulls/*.glb
  ${CMAKE_CURRENT_SOURCE_DIR}/data/hulls/*.ply ${CMAKE_CURRENT_SOURCE_DIR}/data/meshes/bad/*.obj
  ${CMAKE_CURRENT_SOURCE_DIR}/data/meshes/bad/*.glb ${CMAKE_CURRENT_SOURCE_DIR}/data/meshes/bad/*.ply)
set(NN_FUZZ_INPUTS_hull ${NN_FUZZ_CORPUS}/hull ${NN_FUZZ_HULLS})
set(NN_FUZZ_MIN_frame 15)
set(NN_FUZZ_MIN_part 21)
set(NN_FUZZ_MIN_style 30)
set(NN_FUZZ_MIN_hull 35)
foreach(h frame part style hull)
  add_executable(replay_${h} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay.c ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${h}.c)
  target_link_libraries(replay_${h} PRIVATE nn_lua nn_mesh_in)
  target_compile_definitions(replay_${h} PRIVATE NN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME fuzz/fuzz_${h} COMMAND replay_${h} --min ${NN_FUZZ_MIN_${h}} ${NN_FUZZ_INPUTS_${h}})
  set_tests_properties(fuzz/fuzz_${h} PROPERTIES LABELS fuzz TIMEOUT ${NN_SCRIPT_TIMEOUT})
endforeach()

# The longest tests start first (ctest runs higher COST first; a clean checkout
# has no timings of its own to go by), so that the suite does not end with one
# core busy on a long test and the other idle. Their seconds in a full run of
# this build, roughly.
set(NN_LONG_TESTS cli/test_formats 80 cli/test_lod 60 cli/test_mirror 60 cli/test_layout 60 cli/test_pattern 50
  cli/test_golden 50 cli/test_preview_memory 50 cli/test_hulls 40 cli/test_styles 40 cli/test_frame_scripts 40
  cli/test_serve 35 cli/test_watch 35 cli/test_threads 30 cli/test_outlines 30)
if(NOT NN_SANITIZE)
  list(APPEND NN_LONG_TESTS cli/test_blender 90)
endif()
while(NN_LONG_TESTS)
  list(POP_FRONT NN_LONG_TESTS test cost)
  if(TEST ${test})
    set_tests_properties(${test} PROPERTIES COST ${cost})
  endif()
endwhile()
