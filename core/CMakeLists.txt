# flutter_core: plain C++ + Eigen. No Qt, no SQLite, anywhere under core/.
file(GLOB_RECURSE FLUTTER_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

# The bundled reference data (resources/*.csv) are compiled into the library so that the
# program runs without ../shared or an installed resources folder.
set(_bundled_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/BundledResources.cpp)
add_custom_command(
  OUTPUT ${_bundled_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_bundled_cpp} -DRES=${PROJECT_SOURCE_DIR}/resources
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedResources.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/EmbedResources.cmake
          ${PROJECT_SOURCE_DIR}/resources/materials.csv
          ${PROJECT_SOURCE_DIR}/resources/specimens.csv
  COMMENT "Embedding resources/*.csv")

add_library(flutter_core STATIC ${FLUTTER_CORE_SOURCES} ${_bundled_cpp})
target_include_directories(flutter_core PUBLIC ${PROJECT_SOURCE_DIR}
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(flutter_core PUBLIC Eigen3::Eigen)
# JSON reading (core/io/Json.cpp) by Debian's nlohmann-json3-dev (header only, not in Json.h).
target_link_libraries(flutter_core PRIVATE nlohmann_json::nlohmann_json)
