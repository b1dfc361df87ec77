# Check suites, one per core module: tests/core/check_<module>.c
if(CHECK_FOUND)
  file(GLOB NN_CHECK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/check_*.c)
  foreach(src ${NN_CHECK_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE nn_core PkgConfig::CHECK)
    # The one suite of an engine/lua module (it needs the sandbox and Lua).
    if(name STREQUAL "check_chunks")
      target_link_libraries(${name} PRIVATE nn_lua)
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
    set_tests_properties(core/${name} PROPERTIES LABELS core TIMEOUT 1800 ENVIRONMENT "${ck_env}")
  endforeach()
else()
  message(WARNING "check not found: the C suites are not built (run `make deps`)")
endif()

# CLI tests: tests/cli/<name>.sh, run against the built program. ctest's
# limit only stops a test that hangs; the sanitizer build runs three to five
# times slower, and slower still on a machine shared with other work.
set(NN_SCRIPT_TIMEOUT 300)
if(NN_SANITIZE)
  set(NN_SCRIPT_TIMEOUT 1200)
endif()
file(GLOB NN_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(script ${NN_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  # Peak RSS under ASan is its quarantine and shadow memory, not the engine's:
  # test_memory would measure the sanitizer, so only the plain build runs it.
  if(NN_SANITIZE AND name STREQUAL "test_memory")
    continue()
  endif()
  add_test(NAME cli/${name} COMMAND sh ${script})
  set_tests_properties(cli/${name} PROPERTIES LABELS cli TIMEOUT ${NN_SCRIPT_TIMEOUT} SKIP_RETURN_CODE 77
    ENVIRONMENT "NURNIE=$<TARGET_FILE:nurnie>;OBJCHECK=$<TARGET_FILE:nn_objcheck>;LAYOUTCHECK=$<TARGET_FILE:nn_layoutcheck>;READBACK=$<TARGET_FILE:nn_readback>;NN_SRC=${CMAKE_SOURCE_DIR};NN_TESTS=${CMAKE_CURRENT_SOURCE_DIR};NN_SANITIZED=${NN_SANITIZE}")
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
target_link_libraries(nn_readback PRIVATE PkgConfig::CJSON m)

# nn_layoutcheck: checks a --dump-layout file against its frame (tiling, sizes,
# n-ominoes, symmetry, blocked panels along concave seams).
add_executable(nn_layoutcheck ${CMAKE_CURRENT_SOURCE_DIR}/tools/layoutcheck.c)
target_link_libraries(nn_layoutcheck PRIVATE nn_core)
