# COLMAP I/O: the program run stage by stage, its SQLite database, its binary and text models.
find_package(Eigen3 CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
add_library(scanhost_colmap STATIC runner.cpp database.cpp model.cpp)
target_include_directories(scanhost_colmap PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_colmap PUBLIC scanhost_util Eigen3::Eigen PRIVATE SQLite::SQLite3)
