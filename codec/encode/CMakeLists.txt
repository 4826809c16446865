# The encoder: remeshing (Eck et al. §3-7) and, later, wavelet analysis (App. A). May use Eigen and CGAL.
file(GLOB_RECURSE MRMESH_ENCODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mrmesh_encode STATIC ${MRMESH_ENCODE_SOURCES})
target_include_directories(mrmesh_encode PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(mrmesh_encode PUBLIC mrmesh_decode mrmesh_mesh Eigen3::Eigen CGAL::CGAL)
