# flutter_ui: Qt 5.15 Widgets + Qwt 6.1: views, editors, plot builders, report renderer.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE FLUTTER_UI_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(flutter_ui STATIC ${FLUTTER_UI_SOURCES})
set_target_properties(flutter_ui PROPERTIES AUTOMOC ON)
target_link_libraries(flutter_ui PUBLIC flutter_db flutter_core Qt5::Widgets Qt5::Svg
                      Qt5::PrintSupport Qt5::Concurrent Qwt::Qwt)
# The Live panel (ui/live) records through flutter_daq when libsigrok was found.
if(TARGET flutter_daq)
  target_link_libraries(flutter_ui PUBLIC flutter_daq)
endif()
