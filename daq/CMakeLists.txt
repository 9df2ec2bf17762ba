# flutter_daq: live acquisition. libsigrok's C API (devices: scopes, DAQs, the demo pattern
# generator) and the simulated rig paced in real time, both as core's signal::SampleSource.
# No Qt, no SQLite; libsigrok and GLib stay private (no public header includes them).
find_package(Threads REQUIRED)
file(GLOB_RECURSE FLUTTER_DAQ_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(flutter_daq STATIC ${FLUTTER_DAQ_SOURCES})
target_link_libraries(flutter_daq PUBLIC flutter_core Threads::Threads
                      PRIVATE PkgConfig::LIBSIGROK)
# For app/ and ui/ code that also builds without libsigrok (e.g. --version says whether it is in).
target_compile_definitions(flutter_daq PUBLIC FLUTTERLAB_HAVE_DAQ=1)
