# flutter_db: SQLite3 C API, libpq (a PostgreSQL server: db/PgBackend.cpp) + core types. No Qt.
find_package(PostgreSQL REQUIRED)
file(GLOB_RECURSE FLUTTER_DB_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(flutter_db STATIC ${FLUTTER_DB_SOURCES})
target_link_libraries(flutter_db PUBLIC flutter_core flutter_version SQLite::SQLite3
                      PostgreSQL::PostgreSQL)
