find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

set(FLUTTERLAB_TEST_DEFS
    FLUTTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLUTTERLAB_SHARED_DIR="${FLUTTERLAB_SHARED_DIR}")

# One GoogleTest executable per library; test files are globbed per folder.
function(flutterlab_test target folder)
  file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h)
  add_executable(${target} ${_src})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE ${FLUTTERLAB_TEST_DEFS})
endfunction()

if(FLUTTERLAB_BUILD_TESTS)
  flutterlab_test(flutter_core_tests core)
  target_link_libraries(flutter_core_tests PRIVATE flutter_core GTest::gtest GTest::gtest_main)
  gtest_discover_tests(flutter_core_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)

  flutterlab_test(flutter_db_tests db)
  target_link_libraries(flutter_db_tests PRIVATE flutter_db GTest::gtest GTest::gtest_main)
  gtest_discover_tests(flutter_db_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)

  if(TARGET flutter_daq)
    # Against libsigrok's demo device (a real device of the real library; no hardware).
    flutterlab_test(flutter_daq_tests daq)
    target_link_libraries(flutter_daq_tests PRIVATE flutter_daq PkgConfig::LIBSIGROK
                          GTest::gtest GTest::gtest_main)
    gtest_discover_tests(flutter_daq_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
  endif()

  if(FLUTTERLAB_BUILD_UI)
    set(CMAKE_AUTOMOC ON)
    flutterlab_test(flutter_ui_tests ui)
    target_link_libraries(flutter_ui_tests PRIVATE flutter_ui GTest::gtest Qt5::Test)
    # Opening from the command line is tested on the built executable (QProcess).
    set_source_files_properties(ui/LabOpeningTest.cpp PROPERTIES
                                COMPILE_DEFINITIONS FLUTTERLAB_BINARY="$<TARGET_FILE:flutterlab>")
    add_dependencies(flutter_ui_tests flutterlab)
    gtest_discover_tests(flutter_ui_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    # Screenshots under a virtual X server (the discovered Screenshot.* entries skip offscreen).
    find_program(XVFB_RUN xvfb-run)
    if(XVFB_RUN)
      add_test(NAME ui_screenshots_xvfb
               COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24"
                       $<TARGET_FILE:flutter_ui_tests> --gtest_filter=Screenshot.*)
      set_tests_properties(ui_screenshots_xvfb PROPERTIES TIMEOUT 120 ENVIRONMENT
          "QT_QPA_PLATFORM=xcb;FLUTTERLAB_REQUIRE_DISPLAY=1;FLUTTERLAB_SCREENSHOT_DIR=${PROJECT_BINARY_DIR}/screenshots")
      # The Live panel under a real X server: the end-to-end recording and its screenshot.
      add_test(NAME ui_live_panel_xvfb
               COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24"
                       $<TARGET_FILE:flutter_ui_tests> --gtest_filter=LivePanel.*)
      set_tests_properties(ui_live_panel_xvfb PROPERTIES TIMEOUT 300 ENVIRONMENT
          "QT_QPA_PLATFORM=xcb;FLUTTERLAB_SCREENSHOT_DIR=${PROJECT_BINARY_DIR}/screenshots")
    endif()

    flutterlab_test(flutterlab_cli_tests app)
    target_link_libraries(flutterlab_cli_tests PRIVATE flutter_core Qt5::Core GTest::gtest GTest::gtest_main)
    target_compile_definitions(flutterlab_cli_tests PRIVATE FLUTTERLAB_BINARY="$<TARGET_FILE:flutterlab>")
    add_dependencies(flutterlab_cli_tests flutterlab)
    # CLI tests never touch the user's demo database: they get one of their own in the build
    # tree, built once (fixture) before any of them runs.
    set(_test_demo_db ${CMAKE_BINARY_DIR}/test-demo/demo.flab)
    add_test(NAME cli_build_test_demo_database
             COMMAND $<TARGET_FILE:flutterlab> db demo --db ${_test_demo_db}
                     --frames-dir ${FLUTTERLAB_SHARED_DIR}/data/mcalister)
    set_tests_properties(cli_build_test_demo_database PROPERTIES FIXTURES_SETUP test_demo_db
                         ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    target_compile_definitions(flutterlab_cli_tests PRIVATE FLUTTERLAB_TEST_DEMO_DB="${_test_demo_db}")
    gtest_discover_tests(flutterlab_cli_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                         PROPERTIES FIXTURES_REQUIRED test_demo_db
                         ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
endif()

if(FLUTTERLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
