# flutterlab: the GUI without arguments, subcommands otherwise. Each subcommand lives in
# app/commands/*.cpp and registers itself (CommandRegistry), so adding one needs no edit here.
set(CMAKE_AUTOMOC ON)
file(GLOB FLUTTERLAB_APP_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.h)
add_executable(flutterlab ${FLUTTERLAB_APP_SOURCES})
target_include_directories(flutterlab PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(flutterlab PRIVATE flutter_ui flutter_db flutter_core Qt5::Widgets)
set_target_properties(flutterlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# Live acquisition (`flutterlab acquire`, --version) when libsigrok was found.
if(TARGET flutter_daq)
  target_link_libraries(flutterlab PRIVATE flutter_daq)
endif()
