# Tests are found by their names: every tests/<folder>/*_test.cpp joins that folder's test program.
# Each program is one ctest entry, so that an expensive fixture (a whole scene run once for several
# checks) runs once; GoogleTest itself reports every test by name.

function(sfrdem_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target sfrdem_${folder}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main sfrdem_options)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)  # helpers shared by folders
  target_compile_definitions(${target} PRIVATE SFRDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               SFRDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               SFRDEM_BINARY="$<TARGET_FILE:sfrdem>")
  # The ThreadSanitizer pass builds only the programs it runs, and none of its tests starts the
  # program (tools/run-tests.sh); `cmake --build build-tsan` builds the program too, for the rest.
  if(NOT SFRDEM_TSAN)
    add_dependencies(${target} sfrdem)
  endif()
  add_test(NAME ${folder} COMMAND ${target} --gtest_color=no)
  set_tests_properties(${folder} PROPERTIES LABELS ${folder} TIMEOUT 1500)
endfunction()

find_package(ZLIB REQUIRED)  # the io tests decode compressed files themselves
sfrdem_test_folder(engine sfrdem_engine)
sfrdem_test_folder(sfr sfrdem_sfr)
sfrdem_test_folder(measure sfrdem_measure)
sfrdem_test_folder(io sfrdem_io sfrdem_engine ZLIB::ZLIB)
sfrdem_test_folder(scenarios sfrdem_scenarios)
sfrdem_test_folder(workflow sfrdem_workflow sfrdem_scenarios)
sfrdem_test_folder(crosscheck sfrdem_io sfrdem_engine)
sfrdem_test_folder(cluster sfrdem_scenarios)  # a real single-node Slurm (needs root)
sfrdem_test_folder(docs)

# The Python package (python/sfrdem) on synthetic files and on what this build's program writes.
# Debian's interpreter, where apt puts numpy. Not under the sanitizers: it tests the readers.
if(NOT SFRDEM_ANY_SANITIZER)
  add_test(NAME python COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_SOURCE_DIR}/python/tests
                               -t ${CMAKE_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES LABELS python TIMEOUT 600
                                         ENVIRONMENT "SFRDEM_BINARY=$<TARGET_FILE:sfrdem>;PYTHONDONTWRITEBYTECODE=1")
endif()

# The installed package, used from outside (tests/install/check_install.sh). Not from the sanitizer
# build: its instrumented libraries would need the sanitizers' run time to link a consumer.
if(NOT SFRDEM_ANY_SANITIZER)
  add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${CMAKE_BINARY_DIR}
                                ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install-check)
  set_tests_properties(install PROPERTIES LABELS install TIMEOUT 600)
endif()
