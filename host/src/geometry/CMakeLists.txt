# Poses, similarity alignment, the camera ring fit, triangulation.
find_package(Eigen3 CONFIG REQUIRED)
add_library(scanhost_geometry STATIC alignment.cpp ring_fit.cpp triangulation.cpp)
target_include_directories(scanhost_geometry PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_geometry PUBLIC Eigen3::Eigen)
