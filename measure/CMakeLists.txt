# Independent surface-distance measurement (`mrmesh compare`). It shares no code with the
# encoder's error bounds, which it exists to check.
file(GLOB MRMESH_MEASURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mrmesh_measure STATIC ${MRMESH_MEASURE_SOURCES})
target_include_directories(mrmesh_measure PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrmesh_measure PUBLIC mrmesh_mesh CGAL::CGAL Threads::Threads)
